//! `y = x Wᵀ + b`, PyTorch's `nn.Linear`, with its default initialisation
//! U(−1/√in, 1/√in) for both weights and bias.

use super::params::{Name, Params, Visitor};
use super::scalar::{matmul_nt, matmul_tn_acc, Scalar};
use super::simd::wide;
use rand::{Rng, RngExt};
use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Linear<T: Scalar> {
    n_in: usize,
    n_out: usize,
    /// `[n_out, n_in]`, row-major.
    w: Vec<T>,
    b: Vec<T>,
    gw: Vec<T>,
    gb: Vec<T>,
    bias: bool,
}

impl<T: Scalar> Linear<T> {
    pub fn new(n_in: usize, n_out: usize, bias: bool, rng: &mut impl Rng) -> Self {
        let bound = 1.0 / (n_in as f64).sqrt();
        let mut u = || T::of(rng.random_range(-bound..bound));
        let w = (0..n_in * n_out).map(|_| u()).collect();
        let b = if bias { (0..n_out).map(|_| u()).collect() } else { Vec::new() };
        Linear { n_in, n_out, w, gw: vec![T::zero(); n_in * n_out], gb: vec![T::zero(); b.len()], b, bias }
    }

    pub fn n_in(&self) -> usize {
        self.n_in
    }
    pub fn n_out(&self) -> usize {
        self.n_out
    }
    /// W, `[n_out, n_in]` row-major.
    pub fn weight(&self) -> &[T] {
        &self.w
    }
    /// b (empty without a bias).
    pub fn bias(&self) -> &[T] {
        &self.b
    }

    /// `y[batch × out] = x[batch × in] Wᵀ + b`.
    pub fn forward(&self, batch: usize, x: &[T], y: &mut Vec<T>) {
        // Every element is overwritten (β = 0 never reads `y`), so a buffer
        // reused at the same size is not cleared first.
        y.resize(batch * self.n_out, T::zero());
        matmul_nt(batch, self.n_in, self.n_out, x, &self.w, T::zero(), y);
        if self.bias {
            wide(|| {
                for row in y.chunks_exact_mut(self.n_out) {
                    for (v, b) in row.iter_mut().zip(&self.b) {
                        *v += *b;
                    }
                }
            });
        }
    }

    /// Accumulates `dW += dyᵀ x`, `db += Σ dy`; writes `dx = dy W` if asked.
    pub fn backward(&mut self, batch: usize, x: &[T], dy: &[T], dx: Option<&mut Vec<T>>) {
        matmul_tn_acc(batch, self.n_out, self.n_in, dy, x, &mut self.gw);
        if self.bias {
            wide(|| {
                for row in dy.chunks_exact(self.n_out) {
                    for (g, d) in self.gb.iter_mut().zip(row) {
                        *g += *d;
                    }
                }
            });
        }
        if let Some(dx) = dx {
            self.backward_input(batch, dy, dx);
        }
    }

    /// Only the input gradient: no parameter gradient is touched.
    pub fn backward_input(&self, batch: usize, dy: &[T], dx: &mut Vec<T>) {
        self.backward_input_cols(batch, dy, 0..self.n_in, dx);
    }

    /// The input gradient for the input columns `cols` only,
    /// `dx[batch × |cols|] = dy W[:, cols]` (a critic's `∂Q/∂a` needs the
    /// action columns, not the observation's).
    pub fn backward_input_cols(&self, batch: usize, dy: &[T], cols: Range<usize>, dx: &mut Vec<T>) {
        let n = cols.len();
        dx.resize(batch * n, T::zero());
        let (n_in, n_out) = (self.n_in as isize, self.n_out as isize);
        T::gemm(
            batch,
            self.n_out,
            n,
            T::one(),
            dy,
            n_out,
            1,
            &self.w[cols.start..],
            n_in,
            1,
            T::zero(),
            dx,
            n as isize,
            1,
        );
    }
}

impl<T: Scalar> Params<T> for Linear<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        f(&prefix.join("weight"), &mut self.w, &mut self.gw);
        if self.bias {
            f(&prefix.join("bias"), &mut self.b, &mut self.gb);
        }
    }
}
