//! The depth images of a replay with an image observation, 8 bits a pixel
//! and each stored once. The env quantises the image to levels k/255
//! (`DepthCamera::grid_features`), so a byte holds a pixel exactly; and an
//! env's next state s' is the state s of its next transition, so a
//! transition's s takes the frame of the s' pushed before it when the two
//! are equal (compared byte for byte: sharing equal frames is always
//! right). A frame counts the observations that use it and is reused once
//! none does; at most 2·capacity + 1 frames are alive at once (each of the
//! `capacity` transitions holds two, and the s' before the oldest may be
//! its s), about capacity·(1 + 1/episode length) in practice.

use crate::file_error::{err, FileError};
use crate::tensor_file::{Loaded, TensorFile};
use uavnav_nn::Scalar;

#[derive(Clone, Debug, PartialEq)]
pub struct Frames {
    pixels: usize,
    /// `[frames × pixels]`: the level k of each pixel, its value k/255.
    data: Vec<u8>,
    /// How many stored observations use each frame.
    refs: Vec<u8>,
    /// Frames no observation uses, to be written again.
    free: Vec<u32>,
    /// The frame of the last s' stored.
    last_next: Option<u32>,
}

/// The value of level `k`, as the env computes it (`k/255` in f64, then
/// rounded once to `T`).
pub fn level<T: Scalar>(k: u8) -> T {
    T::of(f64::from(k) / 255.0)
}

/// The level of a value `k/255`.
fn quantise<T: Scalar>(v: T) -> u8 {
    (v.f64() * 255.0).round().clamp(0.0, 255.0) as u8
}

impl Frames {
    pub fn new(pixels: usize) -> Self {
        Frames { pixels, data: Vec::new(), refs: Vec::new(), free: Vec::new(), last_next: None }
    }

    /// The most bytes the frames of a full replay of `capacity` take.
    pub fn max_bytes(capacity: usize, pixels: usize) -> u64 {
        (2 * capacity as u64 + 1).saturating_mul(pixels as u64 + 1 + 4)
    }

    /// Frames held now (alive or free).
    pub fn len(&self) -> usize {
        self.refs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.refs.is_empty()
    }

    fn frame(&self, f: u32) -> &[u8] {
        &self.data[f as usize * self.pixels..][..self.pixels]
    }

    /// Stores the image of an s (the frame of the last s' if it is equal).
    pub fn store_obs<T: Scalar>(&mut self, image: &[T]) -> u32 {
        if let Some(f) = self.last_next {
            let same = self.refs[f as usize] > 0 && self.frame(f).iter().zip(image).all(|(&k, &v)| k == quantise(v));
            if same {
                self.refs[f as usize] += 1;
                return f;
            }
        }
        self.store(image)
    }

    /// Stores the image of an s'.
    pub fn store_next<T: Scalar>(&mut self, image: &[T]) -> u32 {
        let f = self.store(image);
        self.last_next = Some(f);
        f
    }

    fn store<T: Scalar>(&mut self, image: &[T]) -> u32 {
        debug_assert!(image.iter().all(|&v| level::<T>(quantise(v)) == v), "an image of levels k/255");
        let f = match self.free.pop() {
            Some(f) => f,
            None => {
                self.data.resize(self.data.len() + self.pixels, 0);
                self.refs.push(0);
                (self.refs.len() - 1) as u32
            }
        };
        self.refs[f as usize] = 1;
        let at = f as usize * self.pixels;
        for (k, &v) in self.data[at..at + self.pixels].iter_mut().zip(image) {
            *k = quantise(v);
        }
        f
    }

    /// One observation no longer uses frame `f`.
    pub fn release(&mut self, f: u32) {
        let r = &mut self.refs[f as usize];
        *r -= 1;
        if *r == 0 {
            self.free.push(f);
        }
    }

    /// Appends frame `f`'s values to `out`, through the 256 levels `lut`.
    pub fn decode_into<T: Scalar>(&self, f: u32, lut: &[T; 256], out: &mut Vec<T>) {
        out.extend(self.frame(f).iter().map(|&k| lut[k as usize]));
    }

    /// Adds the frames to a tensor file (the counts follow from the slots).
    pub fn save(&self, f: &mut TensorFile) {
        f.put_u8("frames", vec![self.len(), self.pixels], &self.data);
        f.put_u64("free_frames", &self.free.iter().map(|&x| u64::from(x)).collect::<Vec<_>>());
        f.put_u64("last_next_frame", &self.last_next.map(u64::from).into_iter().collect::<Vec<_>>());
    }

    /// Frames saved by `save`, used by the stored observations `used`.
    pub fn load(f: &Loaded, pixels: usize, used: &[u32]) -> Result<Self, FileError> {
        let data = f.get_u8_rows("frames", pixels)?;
        let n = data.len() / pixels.max(1);
        let mut refs = vec![0u8; n];
        for &u in used {
            let r = refs.get_mut(u as usize).ok_or_else(|| err(f.path(), format!("frame {u} of {n} is missing")))?;
            *r =
                r.checked_add(1).filter(|&r| r <= 2).ok_or_else(|| err(f.path(), format!("frame {u} is over-used")))?;
        }
        // The free list in its order (the next frames written are the same
        // as without the checkpoint), which must be the unused frames.
        let free: Vec<u32> = f.get_u64_any("free_frames")?.into_iter().map(|x| x as u32).collect();
        let mut unused: Vec<u32> = (0..n as u32).filter(|&i| refs[i as usize] == 0).collect();
        let mut listed = free.clone();
        listed.sort_unstable();
        unused.sort_unstable();
        if listed != unused {
            return Err(err(f.path(), "free_frames is not the set of unused frames"));
        }
        let last = f.get_u64_any("last_next_frame")?;
        let last_next = match last.as_slice() {
            [] => None,
            [x] if (*x as usize) < n => Some(*x as u32),
            _ => return Err(err(f.path(), "last_next_frame does not name a frame")),
        };
        Ok(Frames { pixels, data, refs, free, last_next })
    }
}
