//! Pooling on channels-last maps (`map.rs`): `nn.MaxPool2d(k)` (stride k,
//! no padding, the last rows and columns that do not fill a window
//! dropped, as PyTorch's floor mode) and global average pooling
//! (`nn.AdaptiveAvgPool2d(1)` then flatten: one mean per channel).

use super::map::MapShape;
use super::scalar::Scalar;

/// `nn.MaxPool2d(k)`: each output the largest of its k×k window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaxPool {
    input: MapShape,
    k: usize,
}

impl MaxPool {
    /// `None` if the window is empty or larger than the map.
    pub fn new(input: MapShape, k: usize) -> Option<Self> {
        (k > 0 && input.h >= k && input.w >= k && input.c > 0).then_some(MaxPool { input, k })
    }

    pub fn input(&self) -> MapShape {
        self.input
    }
    pub fn k(&self) -> usize {
        self.k
    }
    pub fn output(&self) -> MapShape {
        MapShape::new(self.input.h / self.k, self.input.w / self.k, self.input.c)
    }

    /// `y` and, for the backward, the input index each output came from
    /// (the first of equal values, as PyTorch's CPU kernel picks).
    pub fn forward<T: Scalar>(&self, batch: usize, x: &[T], y: &mut Vec<T>, argmax: &mut Vec<u32>) {
        let (inp, out, k) = (self.input, self.output(), self.k);
        let c = inp.c;
        y.clear();
        argmax.clear();
        for n in 0..batch {
            let base = n * inp.len();
            for oh in 0..out.h {
                for ow in 0..out.w {
                    for ch in 0..c {
                        let mut best = (base + ((oh * k) * inp.w + ow * k) * c + ch, T::neg_infinity());
                        for i in 0..k {
                            for j in 0..k {
                                let at = base + ((oh * k + i) * inp.w + ow * k + j) * c + ch;
                                // `>` keeps the first of equal values; a NaN wins, as in PyTorch.
                                if x[at] > best.1 || x[at].is_nan() && !best.1.is_nan() {
                                    best = (at, x[at]);
                                }
                            }
                        }
                        y.push(best.1);
                        argmax.push(best.0 as u32);
                    }
                }
            }
        }
    }

    /// `dx` (overwritten): each output's gradient to the input it came from.
    pub fn backward<T: Scalar>(&self, batch: usize, argmax: &[u32], dy: &[T], dx: &mut Vec<T>) {
        dx.clear();
        dx.resize(batch * self.input.len(), T::zero());
        for (&at, &g) in argmax.iter().zip(dy) {
            dx[at as usize] += g;
        }
    }
}

/// Global average pooling: `y[n, c] = mean over the pixels of x[n, ·, ·, c]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GlobalAvgPool {
    input: MapShape,
}

impl GlobalAvgPool {
    pub fn new(input: MapShape) -> Self {
        GlobalAvgPool { input }
    }

    pub fn input(&self) -> MapShape {
        self.input
    }

    /// Features per sample: one per channel.
    pub fn output(&self) -> usize {
        self.input.c
    }

    pub fn forward<T: Scalar>(&self, batch: usize, x: &[T], y: &mut Vec<T>) {
        let (c, scale) = (self.input.c, T::one() / T::of(self.input.pixels() as f64));
        y.clear();
        y.resize(batch * c, T::zero());
        for (image, out) in x[..batch * self.input.len()].chunks_exact(self.input.len()).zip(y.chunks_exact_mut(c)) {
            for pixel in image.chunks_exact(c) {
                for (o, v) in out.iter_mut().zip(pixel) {
                    *o += *v;
                }
            }
            out.iter_mut().for_each(|o| *o *= scale);
        }
    }

    /// `dx` (overwritten): `dy / pixels` to every pixel of its channel.
    pub fn backward<T: Scalar>(&self, batch: usize, dy: &[T], dx: &mut Vec<T>) {
        let (c, scale) = (self.input.c, T::one() / T::of(self.input.pixels() as f64));
        dx.clear();
        for g in dy[..batch * c].chunks_exact(c) {
            for _ in 0..self.input.pixels() {
                dx.extend(g.iter().map(|v| *v * scale));
            }
        }
    }
}
