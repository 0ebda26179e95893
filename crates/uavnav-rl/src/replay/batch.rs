//! A sampled mini-batch of transitions.

use uavnav_nn::Scalar;

/// A sampled mini-batch, row-major.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Batch<T: Scalar> {
    pub len: usize,
    pub index: Vec<usize>,
    /// How many times each slot had been written when it was sampled, so that
    /// a priority computed for an overwritten slot is dropped.
    pub generation: Vec<u64>,
    pub obs: Vec<T>,
    pub actions: Vec<T>,
    pub rewards: Vec<T>,
    pub next_obs: Vec<T>,
    /// 1 where the episode terminated (no bootstrap), else 0; truncation is 0.
    pub dones: Vec<T>,
    /// Importance-sampling weights (Eq. 43); all 1 for uniform replay.
    pub weights: Vec<T>,
}
