//! The transition store: a ring buffer of `(s, a, r, s', d)` (Section 4.5),
//! sampled uniformly with replacement as Stable-Baselines3 does. With an
//! image observation, the images of s and s' live in `frames.rs` (8 bits a
//! pixel, each once) and the rows here hold the rest of the state.

use super::batch::Batch;
use super::frames::{level, Frames};
use crate::file_error::{err, FileError};
use crate::tensor_file::{Loaded, TensorFile};
use rand::{Rng, RngExt};
use uavnav_nn::simd::prefetch;
use uavnav_nn::Scalar;

#[derive(Clone, Debug, PartialEq)]
pub struct Transitions<T: Scalar> {
    obs_dim: usize,
    act_dim: usize,
    /// The image's pixels at the start of each state (0 without one).
    pixels: usize,
    capacity: usize,
    len: usize,
    /// Next slot to write.
    pos: usize,
    /// `[capacity × (obs_dim − pixels)]`: the state after its image.
    obs: Vec<T>,
    actions: Vec<T>,
    rewards: Vec<T>,
    next_obs: Vec<T>,
    dones: Vec<T>,
    /// How many times each slot has been written.
    generation: Vec<u64>,
    /// With an image: the frames, and each slot's frames of s and s'.
    frames: Option<Frames>,
    obs_frame: Vec<u32>,
    next_frame: Vec<u32>,
}

impl<T: Scalar> Transitions<T> {
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        Self::with_image(capacity, obs_dim, act_dim, 0)
    }

    /// A store whose states begin with an image of `pixels` levels k/255
    /// (none for 0).
    pub fn with_image(capacity: usize, obs_dim: usize, act_dim: usize, pixels: usize) -> Self {
        let rest = obs_dim - pixels;
        let ids = if pixels > 0 { capacity } else { 0 };
        Transitions {
            obs_dim,
            act_dim,
            pixels,
            capacity,
            len: 0,
            pos: 0,
            obs: vec![T::zero(); capacity * rest],
            actions: vec![T::zero(); capacity * act_dim],
            rewards: vec![T::zero(); capacity],
            next_obs: vec![T::zero(); capacity * rest],
            dones: vec![T::zero(); capacity],
            generation: vec![0; capacity],
            frames: (pixels > 0).then(|| Frames::new(pixels)),
            obs_frame: vec![0; ids],
            next_frame: vec![0; ids],
        }
    }

    /// Bytes of a full store: the rows, and the frames at their most.
    pub fn max_bytes(capacity: usize, obs_dim: usize, act_dim: usize, pixels: usize) -> u64 {
        let rest = (obs_dim - pixels) as u64;
        let row = 4 * (2 * rest + act_dim as u64 + 2) + 8;
        let images = if pixels > 0 { Frames::max_bytes(capacity, pixels) + 8 * capacity as u64 } else { 0 };
        (capacity as u64).saturating_mul(row).saturating_add(images)
    }

    /// The frames, with an image.
    pub fn frames(&self) -> Option<&Frames> {
        self.frames.as_ref()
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
        let rest = self.obs_dim - self.pixels;
        f.put::<T>("obs", vec![self.capacity, rest], &self.obs);
        f.put::<T>("actions", vec![self.capacity, self.act_dim], &self.actions);
        f.put::<T>("rewards", vec![self.capacity], &self.rewards);
        f.put::<T>("next_obs", vec![self.capacity, rest], &self.next_obs);
        f.put::<T>("dones", vec![self.capacity], &self.dones);
        f.put_u64("generation", &self.generation);
        if let Some(frames) = &self.frames {
            frames.save(f);
            let wide = |v: &[u32]| v.iter().map(|&x| u64::from(x)).collect::<Vec<_>>();
            f.put_u64("obs_frame", &wide(&self.obs_frame));
            f.put_u64("next_frame", &wide(&self.next_frame));
        }
    }

    /// A buffer saved by [`Transitions::save`], with its cursor `pos`, `len`.
    #[allow(clippy::too_many_arguments)]
    pub fn load(
        f: &Loaded,
        capacity: usize,
        obs_dim: usize,
        act_dim: usize,
        pixels: usize,
        pos: usize,
        len: usize,
    ) -> Result<Self, FileError> {
        if pos >= capacity || len > capacity {
            return Err(err(f.path(), format!("buffer position {pos} / length {len} do not fit capacity {capacity}")));
        }
        let rest = obs_dim - pixels;
        let (mut frames, mut obs_frame, mut next_frame) = (None, Vec::new(), Vec::new());
        if pixels > 0 {
            let ids = |name: &str| -> Result<Vec<u32>, FileError> {
                let v = f.get_u64(name, capacity)?;
                v.into_iter()
                    .map(|x| u32::try_from(x).map_err(|_| err(f.path(), format!("{name}: {x} is no frame"))))
                    .collect()
            };
            obs_frame = ids("obs_frame")?;
            next_frame = ids("next_frame")?;
            let used: Vec<u32> = obs_frame[..len].iter().chain(&next_frame[..len]).copied().collect();
            frames = Some(Frames::load(f, pixels, &used)?);
        }
        Ok(Transitions {
            obs_dim,
            act_dim,
            pixels,
            capacity,
            len,
            pos,
            obs: f.get("obs", capacity * rest)?,
            actions: f.get("actions", capacity * act_dim)?,
            rewards: f.get("rewards", capacity)?,
            next_obs: f.get("next_obs", capacity * rest)?,
            dones: f.get("dones", capacity)?,
            generation: f.get_u64("generation", capacity)?,
            frames,
            obs_frame,
            next_frame,
        })
    }

    /// Stores a transition, overwriting the oldest when full; returns its slot.
    pub fn push(&mut self, obs: &[T], action: &[T], reward: T, next_obs: &[T], terminated: bool) -> usize {
        let (p, k, i) = (self.pixels, self.act_dim, self.pos);
        let d = self.obs_dim - p;
        if let Some(frames) = &mut self.frames {
            if self.len == self.capacity {
                frames.release(self.obs_frame[i]);
                frames.release(self.next_frame[i]);
            }
            self.obs_frame[i] = frames.store_obs(&obs[..p]);
            self.next_frame[i] = frames.store_next(&next_obs[..p]);
        }
        self.obs[i * d..(i + 1) * d].copy_from_slice(&obs[p..]);
        self.actions[i * k..(i + 1) * k].copy_from_slice(action);
        self.rewards[i] = reward;
        self.next_obs[i * d..(i + 1) * d].copy_from_slice(&next_obs[p..]);
        self.dones[i] = if terminated { T::one() } else { T::zero() };
        self.generation[i] += 1;
        self.pos = (self.pos + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
        i
    }

    /// Gathers the rows `index` into a batch with unit weights.
    pub fn gather(&self, index: Vec<usize>) -> Batch<T> {
        let (full, k, n) = (self.obs_dim, self.act_dim, index.len());
        let d = full - self.pixels;
        // Sized once: growing six vectors row by row was a tenth of a step.
        let mut b = Batch {
            len: n,
            obs: Vec::with_capacity(n * full),
            actions: Vec::with_capacity(n * k),
            rewards: Vec::with_capacity(n),
            next_obs: Vec::with_capacity(n * full),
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
        let lut: [T; 256] = std::array::from_fn(|k| level(k as u8));
        for &i in &index {
            if let Some(frames) = &self.frames {
                frames.decode_into(self.obs_frame[i], &lut, &mut b.obs);
            }
            b.obs.extend_from_slice(&self.obs[i * d..(i + 1) * d]);
            b.actions.extend_from_slice(&self.actions[i * k..(i + 1) * k]);
            b.rewards.push(self.rewards[i]);
            if let Some(frames) = &self.frames {
                frames.decode_into(self.next_frame[i], &lut, &mut b.next_obs);
            }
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
