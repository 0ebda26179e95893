//! Prioritized experience replay (Eq. 40–44, 48–50): `P(j) = p_j^κ / Σ_l p_l^κ`,
//! stratified sampling of the batch (one draw per equal slice of the total),
//! importance weights `w_j = (N P(j))^−β / max_l (N P(l))^−β` (the max over the
//! whole buffer, from the min-tree), priorities `p = |δ| + ε` after each
//! update, and new transitions at the largest priority seen so far.

use super::sum_tree::SumTree;
use super::{Batch, Transitions};
use crate::nn::Scalar;
use rand::{Rng, RngExt};

#[derive(Clone, Debug, PartialEq)]
pub struct Per {
    /// Holds `p_j^κ` per slot.
    pub tree: SumTree,
    pub kappa: f64,
    pub epsilon: f64,
    /// The largest `p` (not raised to κ) seen; new transitions get it.
    pub max_priority: f64,
}

impl Per {
    pub fn new(capacity: usize, kappa: f64, epsilon: f64) -> Self {
        Per { tree: SumTree::new(capacity), kappa, epsilon, max_priority: 1.0 }
    }

    /// A new transition in `slot` enters at the current max priority.
    pub fn on_push(&mut self, slot: usize) {
        self.tree.set(slot, self.max_priority.powf(self.kappa));
    }

    pub fn sample<T: Scalar>(&self, store: &Transitions<T>, batch: usize, beta: f64, rng: &mut impl Rng) -> Batch<T> {
        let total = self.tree.total();
        let seg = total / batch as f64;
        let index: Vec<usize> = (0..batch)
            .map(|i| {
                let u = (i as f64 + rng.random::<f64>()) * seg;
                self.tree.find(u.min(total * (1.0 - 1e-12))).min(store.len - 1)
            })
            .collect();
        let mut b = store.gather(index);
        // w_j = (P_j / P_min)^−β: the normalisation by the max weight.
        let n = store.len as f64;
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
        for ((&j, &gen), &d) in batch.index.iter().zip(&batch.generation).zip(td) {
            if store.generation[j] != gen {
                continue;
            }
            let p = d.abs() + self.epsilon;
            self.max_priority = self.max_priority.max(p);
            self.tree.set(j, p.powf(self.kappa));
        }
    }
}
