//! `y = x Wᵀ + b`, PyTorch's `nn.Linear`, with its default initialisation
//! U(−1/√in, 1/√in) for both weights and bias.

use super::{matmul_nn, matmul_nt, matmul_tn_acc, Params, Scalar, Visitor};
use rand::{Rng, RngExt};

#[derive(Clone, Debug)]
pub struct Linear<T: Scalar> {
    pub n_in: usize,
    pub n_out: usize,
    /// `[n_out, n_in]`, row-major.
    pub w: Vec<T>,
    pub b: Vec<T>,
    pub gw: Vec<T>,
    pub gb: Vec<T>,
    pub bias: bool,
}

impl<T: Scalar> Linear<T> {
    pub fn new(n_in: usize, n_out: usize, bias: bool, rng: &mut impl Rng) -> Self {
        let bound = 1.0 / (n_in as f64).sqrt();
        let mut u = || T::of(rng.random_range(-bound..bound));
        let w = (0..n_in * n_out).map(|_| u()).collect();
        let b = if bias { (0..n_out).map(|_| u()).collect() } else { Vec::new() };
        Linear { n_in, n_out, w, gw: vec![T::zero(); n_in * n_out], gb: vec![T::zero(); b.len()], b, bias }
    }

    /// `y[batch × out] = x[batch × in] Wᵀ + b`.
    pub fn forward(&self, batch: usize, x: &[T], y: &mut Vec<T>) {
        y.clear();
        if self.bias {
            for _ in 0..batch {
                y.extend_from_slice(&self.b);
            }
            matmul_nt(batch, self.n_in, self.n_out, x, &self.w, T::one(), y);
        } else {
            y.resize(batch * self.n_out, T::zero());
            matmul_nt(batch, self.n_in, self.n_out, x, &self.w, T::zero(), y);
        }
    }

    /// Accumulates `dW += dyᵀ x`, `db += Σ dy`; writes `dx = dy W` if asked.
    pub fn backward(&mut self, batch: usize, x: &[T], dy: &[T], dx: Option<&mut Vec<T>>) {
        matmul_tn_acc(batch, self.n_out, self.n_in, dy, x, &mut self.gw);
        if self.bias {
            for row in dy.chunks_exact(self.n_out) {
                for (g, d) in self.gb.iter_mut().zip(row) {
                    *g += *d;
                }
            }
        }
        if let Some(dx) = dx {
            dx.clear();
            dx.resize(batch * self.n_in, T::zero());
            matmul_nn(batch, self.n_out, self.n_in, dy, &self.w, T::zero(), dx);
        }
    }

    /// Only the input gradient: no parameter gradient is touched.
    pub fn backward_input(&self, batch: usize, dy: &[T], dx: &mut Vec<T>) {
        dx.clear();
        dx.resize(batch * self.n_in, T::zero());
        matmul_nn(batch, self.n_out, self.n_in, dy, &self.w, T::zero(), dx);
    }
}

impl<T: Scalar> Params<T> for Linear<T> {
    fn visit(&mut self, prefix: &str, f: &mut Visitor<T>) {
        f(&format!("{prefix}weight"), &mut self.w, &mut self.gw);
        if self.bias {
            f(&format!("{prefix}bias"), &mut self.b, &mut self.gb);
        }
    }
}
