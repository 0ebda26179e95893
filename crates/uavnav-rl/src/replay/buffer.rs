//! The trainer's replay: the transition store with uniform sampling, or
//! with PER's priorities and β schedule; it saves and loads itself.

use super::batch::Batch;
use super::per::{self, Per};
use super::uniform::Transitions;
use crate::config::PerSection;
use crate::file_error::{err, FileError};
use crate::tensor_file::{Loaded, TensorFile};
use rand::Rng;

/// The sizes of a transition: the state, the image at its start (0 for
/// none), the action.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dims {
    pub obs: usize,
    pub pixels: usize,
    pub act: usize,
}

impl Dims {
    pub fn of(spec: &uavnav_sim::EnvSpec) -> Self {
        Dims { obs: spec.obs_dim, pixels: spec.image.map_or(0, |[r, c]| r * c), act: spec.act_dim }
    }
}

/// The trainer's replay: the transition store and, with PER, the
/// priorities over its slots and the β schedule.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    store: Transitions<f32>,
    /// PER and its β₀.
    per: Option<(Per, f64)>,
}

impl Replay {
    /// An empty buffer; prioritized when `per` is given; its states begin
    /// with an image of `pixels` (0: none, `EnvSpec::image`).
    pub fn new(capacity: usize, dims: Dims, per: Option<&PerSection>) -> Self {
        Replay {
            store: Transitions::with_image(capacity, dims.obs, dims.act, dims.pixels),
            per: per.map(|c| (Per::new(capacity, c.kappa, c.epsilon), c.beta0)),
        }
    }

    /// The transition store.
    pub fn store(&self) -> &Transitions<f32> {
        &self.store
    }

    pub fn is_prioritized(&self) -> bool {
        self.per.is_some()
    }

    /// Stores a transition (with PER, at the largest priority seen).
    pub fn push(&mut self, obs: &[f32], action: &[f32], reward: f32, next_obs: &[f32], terminated: bool) {
        let slot = self.store.push(obs, action, reward, next_obs, terminated);
        if let Some((p, _)) = self.per.as_mut() {
            p.on_push(slot);
        }
    }

    /// A batch at training progress ρ: uniform, or by priority with the IS
    /// weights of Eq. 43 at β(ρ).
    pub fn sample(&self, batch: usize, rho: f64, rng: &mut impl Rng) -> Batch<f32> {
        match &self.per {
            Some((p, beta0)) => p.sample(&self.store, batch, per::beta(*beta0, rho), rng),
            None => self.store.sample_uniform(batch, rng),
        }
    }

    /// Eq. 44/50 after an update (nothing without PER).
    pub fn update_priorities(&mut self, batch: &Batch<f32>, td: &[f64]) {
        if let Some((p, _)) = self.per.as_mut() {
            p.update(&self.store, batch, td);
        }
    }

    /// `(pos, len)` of the ring buffer; with the tensors, its whole state.
    pub fn cursor(&self) -> (usize, usize) {
        (self.store.pos(), self.store.len())
    }

    /// The largest priority seen (PER only).
    pub fn max_priority(&self) -> Option<f64> {
        self.per.as_ref().map(|(p, _)| p.max_priority())
    }

    /// The transitions, their write counts and (PER) the priorities.
    pub fn save(&self, f: &mut TensorFile) {
        self.store.save(f);
        if let Some((p, _)) = &self.per {
            p.save(self.store.capacity(), f);
        }
    }

    /// A replay saved by [`Replay::save`], given what the run's state file kept.
    pub fn load(
        f: &Loaded,
        capacity: usize,
        dims: Dims,
        per: Option<&PerSection>,
        cursor: (usize, usize),
        max_priority: Option<f64>,
    ) -> Result<Self, FileError> {
        let store = Transitions::load(f, capacity, dims.obs, dims.act, dims.pixels, cursor.0, cursor.1)?;
        let per = match per {
            Some(c) => {
                let max = max_priority.ok_or_else(|| err(f.path(), "PER max priority is missing from the state"))?;
                Some((Per::load(f, capacity, c.kappa, c.epsilon, max)?, c.beta0))
            }
            None => None,
        };
        Ok(Replay { store, per })
    }
}
