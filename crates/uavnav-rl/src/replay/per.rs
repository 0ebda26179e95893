//! Prioritized experience replay (Eq. 40–44, 48–50): `P(j) = p_j^κ / Σ_l p_l^κ`,
//! stratified sampling of the batch (one draw per equal slice of the total),
//! importance weights `w_j = (N P(j))^−β / max_l (N P(l))^−β` (the max over the
//! whole buffer, from the min-tree), priorities `p = |δ| + ε` after each
//! update, and new transitions at the largest priority seen so far.

use super::batch::Batch;
use super::sum_tree::SumTree;
use super::uniform::Transitions;
use crate::file_error::FileError;
use crate::tensor_file::{Loaded, TensorFile};
use rand::{Rng, RngExt};
use uavnav_nn::Scalar;

#[derive(Clone, Debug, PartialEq)]
pub struct Per {
    /// Holds `p_j^κ` per slot.
    tree: SumTree,
    kappa: f64,
    epsilon: f64,
    /// The largest `p` (not raised to κ) seen; new transitions get it.
    max_priority: f64,
}

/// β at progress ρ: annealed linearly from β₀ to 1 over training.
pub fn beta(beta0: f64, rho: f64) -> f64 {
    beta0 + (1.0 - beta0) * rho
}

impl Per {
    pub fn new(capacity: usize, kappa: f64, epsilon: f64) -> Self {
        Per { tree: SumTree::new(capacity), kappa, epsilon, max_priority: 1.0 }
    }

    /// `p_j^κ` of a slot (0 where nothing was stored).
    pub fn priority(&self, slot: usize) -> f64 {
        self.tree.get(slot)
    }
    /// `Σ_j p_j^κ`.
    pub fn total(&self) -> f64 {
        self.tree.total()
    }
    pub fn max_priority(&self) -> f64 {
        self.max_priority
    }

    /// Adds every slot's `p_j^κ` to a tensor file (`capacity` values).
    pub fn save(&self, capacity: usize, f: &mut TensorFile) {
        let leaves: Vec<f64> = (0..capacity).map(|i| self.tree.get(i)).collect();
        f.put_f64("priorities", &leaves);
    }

    /// Priorities saved by [`Per::save`], with the max priority seen then.
    pub fn load(f: &Loaded, capacity: usize, kappa: f64, epsilon: f64, max_priority: f64) -> Result<Self, FileError> {
        let mut p = Per::new(capacity, kappa, epsilon);
        for (i, v) in f.get::<f64>("priorities", capacity)?.into_iter().enumerate() {
            if v != 0.0 {
                p.tree.set(i, v);
            }
        }
        p.max_priority = max_priority;
        Ok(p)
    }

    /// A new transition in `slot` enters at the current max priority.
    pub fn on_push(&mut self, slot: usize) {
        self.tree.set(slot, self.max_priority.powf(self.kappa));
    }

    pub fn sample<T: Scalar>(&self, store: &Transitions<T>, batch: usize, beta: f64, rng: &mut impl Rng) -> Batch<T> {
        let total = self.tree.total();
        let seg = total / batch as f64;
        let us: Vec<f64> =
            (0..batch).map(|i| ((i as f64 + rng.random::<f64>()) * seg).min(total * (1.0 - 1e-12))).collect();
        let index = self.tree.find_all(&us).into_iter().map(|j| j.min(store.len() - 1)).collect();
        let mut b = store.gather(index);
        // w_j = (P_j / P_min)^−β: the normalisation by the max weight.
        let n = store.len() as f64;
        let p_min = self.tree.min() / total;
        let w_max = (n * p_min).powf(-beta);
        for (w, &j) in b.weights.iter_mut().zip(&b.index) {
            let p = self.tree.get(j) / total;
            *w = T::of((n * p).powf(-beta) / w_max);
        }
        b
    }

    /// Eq. 44/50: `p_j ← |δ_j| + ε`, skipping slots overwritten since sampling.
    pub fn update<T: Scalar>(&mut self, store: &Transitions<T>, batch: &Batch<T>, td: &[f64]) {
        let mut fresh = Vec::with_capacity(td.len());
        for ((&j, &gen), &d) in batch.index.iter().zip(&batch.generation).zip(td) {
            if store.generation(j) != gen {
                continue;
            }
            let p = d.abs() + self.epsilon;
            self.max_priority = self.max_priority.max(p);
            fresh.push((j, p.powf(self.kappa)));
        }
        self.tree.set_all(&fresh);
    }
}
