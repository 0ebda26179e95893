//! The transition store: a ring buffer of `(s, a, r, s', d)` (Section 4.5),
//! sampled uniformly with replacement as Stable-Baselines3 does.

use super::batch::Batch;
use crate::file_error::{err, FileError};
use crate::tensor_file::{Loaded, TensorFile};
use rand::{Rng, RngExt};
use uavnav_nn::simd::prefetch;
use uavnav_nn::Scalar;

#[derive(Clone, Debug, PartialEq)]
pub struct Transitions<T: Scalar> {
    obs_dim: usize,
    act_dim: usize,
    capacity: usize,
    len: usize,
    /// Next slot to write.
    pos: usize,
    obs: Vec<T>,
    actions: Vec<T>,
    rewards: Vec<T>,
    next_obs: Vec<T>,
    dones: Vec<T>,
    /// How many times each slot has been written.
    generation: Vec<u64>,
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

    pub fn capacity(&self) -> usize {
        self.capacity
    }
    /// Transitions stored (at most the capacity).
    pub fn len(&self) -> usize {
        self.len
    }
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// The slot the next transition goes to.
    pub fn pos(&self) -> usize {
        self.pos
    }
    /// How many times `slot` has been written.
    pub fn generation(&self, slot: usize) -> u64 {
        self.generation[slot]
    }
    pub fn rewards(&self) -> &[T] {
        &self.rewards
    }
    pub fn dones(&self) -> &[T] {
        &self.dones
    }

    /// Adds the whole buffer (all slots, filled or not) to a tensor file.
    pub fn save(&self, f: &mut TensorFile) {
        f.put::<T>("obs", vec![self.capacity, self.obs_dim], &self.obs);
        f.put::<T>("actions", vec![self.capacity, self.act_dim], &self.actions);
        f.put::<T>("rewards", vec![self.capacity], &self.rewards);
        f.put::<T>("next_obs", vec![self.capacity, self.obs_dim], &self.next_obs);
        f.put::<T>("dones", vec![self.capacity], &self.dones);
        f.put_u64("generation", &self.generation);
    }

    /// A buffer saved by [`Transitions::save`], with its cursor `pos`, `len`.
    pub fn load(
        f: &Loaded,
        capacity: usize,
        obs_dim: usize,
        act_dim: usize,
        pos: usize,
        len: usize,
    ) -> Result<Self, FileError> {
        if pos >= capacity || len > capacity {
            return Err(err(f.path(), format!("buffer position {pos} / length {len} do not fit capacity {capacity}")));
        }
        Ok(Transitions {
            obs_dim,
            act_dim,
            capacity,
            len,
            pos,
            obs: f.get("obs", capacity * obs_dim)?,
            actions: f.get("actions", capacity * act_dim)?,
            rewards: f.get("rewards", capacity)?,
            next_obs: f.get("next_obs", capacity * obs_dim)?,
            dones: f.get("dones", capacity)?,
            generation: f.get_u64("generation", capacity)?,
        })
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
        let (d, k, n) = (self.obs_dim, self.act_dim, index.len());
        // Sized once: growing six vectors row by row was a tenth of a step.
        let mut b = Batch {
            len: n,
            obs: Vec::with_capacity(n * d),
            actions: Vec::with_capacity(n * k),
            rewards: Vec::with_capacity(n),
            next_obs: Vec::with_capacity(n * d),
            dones: Vec::with_capacity(n),
            generation: Vec::with_capacity(n),
            ..Default::default()
        };
        // The store is larger than the cache, so each sampled row is a few
        // cache misses; asking for all of them first lets them overlap
        // instead of stalling one copy at a time (a twentieth of a step).
        for &i in &index {
            prefetch(&self.obs[i * d..]);
            prefetch(&self.next_obs[i * d..]);
            prefetch(&self.actions[i * k..]);
        }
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
