//! The transition store: a ring buffer of `(s, a, r, s', d)` (Section 4.5),
//! sampled uniformly with replacement as Stable-Baselines3 does.

use super::Batch;
use crate::nn::Scalar;
use rand::{Rng, RngExt};

#[derive(Clone, Debug, PartialEq)]
pub struct Transitions<T: Scalar> {
    pub obs_dim: usize,
    pub act_dim: usize,
    pub capacity: usize,
    pub len: usize,
    /// Next slot to write.
    pub pos: usize,
    pub obs: Vec<T>,
    pub actions: Vec<T>,
    pub rewards: Vec<T>,
    pub next_obs: Vec<T>,
    pub dones: Vec<T>,
    pub generation: Vec<u64>,
}

impl<T: Scalar> Transitions<T> {
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        Transitions {
            obs_dim,
            act_dim,
            capacity,
            len: 0,
            pos: 0,
            obs: vec![T::zero(); capacity * obs_dim],
            actions: vec![T::zero(); capacity * act_dim],
            rewards: vec![T::zero(); capacity],
            next_obs: vec![T::zero(); capacity * obs_dim],
            dones: vec![T::zero(); capacity],
            generation: vec![0; capacity],
        }
    }

    /// Stores a transition, overwriting the oldest when full; returns its slot.
    pub fn push(&mut self, obs: &[T], action: &[T], reward: T, next_obs: &[T], terminated: bool) -> usize {
        let (d, k, i) = (self.obs_dim, self.act_dim, self.pos);
        self.obs[i * d..(i + 1) * d].copy_from_slice(obs);
        self.actions[i * k..(i + 1) * k].copy_from_slice(action);
        self.rewards[i] = reward;
        self.next_obs[i * d..(i + 1) * d].copy_from_slice(next_obs);
        self.dones[i] = if terminated { T::one() } else { T::zero() };
        self.generation[i] += 1;
        self.pos = (self.pos + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
        i
    }

    /// Gathers the rows `index` into a batch with unit weights.
    pub fn gather(&self, index: Vec<usize>) -> Batch<T> {
        let (d, k) = (self.obs_dim, self.act_dim);
        let mut b = Batch { len: index.len(), ..Default::default() };
        for &i in &index {
            b.obs.extend_from_slice(&self.obs[i * d..(i + 1) * d]);
            b.actions.extend_from_slice(&self.actions[i * k..(i + 1) * k]);
            b.rewards.push(self.rewards[i]);
            b.next_obs.extend_from_slice(&self.next_obs[i * d..(i + 1) * d]);
            b.dones.push(self.dones[i]);
            b.generation.push(self.generation[i]);
        }
        b.weights = vec![T::one(); index.len()];
        b.index = index;
        b
    }

    pub fn sample_uniform(&self, batch: usize, rng: &mut impl Rng) -> Batch<T> {
        let index = (0..batch).map(|_| rng.random_range(0..self.len)).collect();
        self.gather(index)
    }
}
