//! `y = x Wᵀ + b`, PyTorch's `nn.Linear`, with its default initialisation
//! U(−1/√in, 1/√in) for both weights and bias.
//!
//! The three products of a layer are one shape of kernel (`kernel/`,
//! `C = init + A·B` with `B` read in rows): the forward takes `B = Wᵀ`, the
//! input gradient `B = W`, the weight gradient `A = dyᵀ`, `B = x`. So the
//! layer keeps `Wᵀ` packed beside `W`, rebuilt by every visit that may
//! write the weights (`Access::Write`: the optimizer, Polyak, loading) —
//! the weights are private, so no other path changes them.

use super::activation::Activation;
use super::params::{Access, Name, Params, Visitor};
use super::scalar::{product, Epilogue, Init, Product, Scalar};
use super::simd::wide;
use rand::{Rng, RngExt};
use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Linear<T: Scalar> {
    n_in: usize,
    n_out: usize,
    /// `[n_out, n_in]`, row-major.
    w: Vec<T>,
    /// `Wᵀ`, `[n_in, n_out]` row-major: always equal to `w` transposed.
    wt: Vec<T>,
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
        let mut l = Linear {
            n_in,
            n_out,
            wt: Vec::new(),
            w,
            gw: vec![T::zero(); n_in * n_out],
            gb: vec![T::zero(); b.len()],
            b,
            bias,
        };
        l.pack();
        l
    }

    /// `wt ← wᵀ` (the `transpose` crate, in cache tiles: our own indexed
    /// loop, bounds-checked per element, cost 6 % of a step).
    fn pack(&mut self) {
        let (n_in, n_out) = (self.n_in, self.n_out);
        self.wt.resize(n_in * n_out, T::zero());
        transpose::transpose(&self.w, &mut self.wt, n_in, n_out);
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
        self.forward_then(batch, x, None, y);
    }

    /// `y = f(x Wᵀ + b)`, the activation `f` fused into the product's store.
    pub fn forward_then(&self, batch: usize, x: &[T], f: Option<Activation>, y: &mut Vec<T>) {
        // Every element is overwritten (β = 0 never reads `y`), so a buffer
        // reused at the same size is not cleared first.
        y.resize(batch * self.n_out, T::zero());
        let init = if self.bias { Init::Bias(&self.b) } else { Init::Zero };
        let then = f.map_or(Epilogue::None, Activation::epilogue);
        let (k, n) = (self.n_in, self.n_out);
        // y = x·Wᵀ: A = x, B = the packed Wᵀ.
        product(Product { m: batch, k, n, a: x, rsa: k, csa: 1, b: &self.wt, rsb: n, init, then, c: y, rsc: n });
    }

    /// Accumulates `dW += dyᵀ x`, `db += Σ dy`; writes `dx = dy W` if asked.
    pub fn backward(&mut self, batch: usize, x: &[T], dy: &[T], dx: Option<&mut Vec<T>>) {
        // dW[j, i] += Σ_r dy[r, j]·x[r, i]: A = dyᵀ (a strided view), B = x.
        let (k, n) = (self.n_in, self.n_out);
        let (init, then, c) = (Init::Accumulate, Epilogue::None, &mut self.gw[..]);
        product(Product { m: n, k: batch, n: k, a: dy, rsa: 1, csa: n, b: x, rsb: k, init, then, c, rsc: k });
        if self.bias {
            add_column_sums(&mut self.gb, dy);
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
        // dx = dy·W[:, cols]: A = dy, B = W from column `cols.start`.
        let (w, k, init, then) = (&self.w[cols.start..], self.n_out, Init::Zero, Epilogue::None);
        product(Product { m: batch, k, n, a: dy, rsa: k, csa: 1, b: w, rsb: self.n_in, init, then, c: dx, rsc: n });
    }
}

/// `db += Σ_r dy[r, ·]`: each column's sum one chain of additions in row
/// order, as the plain loop adds them, but kept in registers across the
/// rows in blocks of up to 64 columns (the plain loop stored and reloaded
/// `db` for every row, a store-to-load round trip per addition).
pub(crate) fn add_column_sums<T: Scalar>(db: &mut [T], dy: &[T]) {
    #[inline(always)]
    fn block<T: Scalar, const W: usize>(db: &mut [T], dy: &[T], j0: &mut usize) {
        let n = db.len();
        while *j0 + W <= n {
            let cols = *j0..*j0 + W;
            let mut acc = [T::zero(); W];
            acc.copy_from_slice(&db[cols.clone()]);
            for row in dy.chunks_exact(n) {
                for (a, &d) in acc.iter_mut().zip(&row[cols.clone()]) {
                    *a += d;
                }
            }
            db[cols].copy_from_slice(&acc);
            *j0 += W;
        }
    }
    wide(
        #[inline(always)]
        || {
            let mut j0 = 0;
            block::<T, 64>(db, dy, &mut j0);
            block::<T, 32>(db, dy, &mut j0);
            block::<T, 16>(db, dy, &mut j0);
            block::<T, 8>(db, dy, &mut j0);
            block::<T, 4>(db, dy, &mut j0);
            block::<T, 2>(db, dy, &mut j0);
            block::<T, 1>(db, dy, &mut j0);
        },
    );
}

impl<T: Scalar> Params<T> for Linear<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        f(&prefix.join("weight"), &mut self.w, &mut self.gw);
        if self.bias {
            f(&prefix.join("bias"), &mut self.b, &mut self.gb);
        }
        if access == Access::Write {
            self.pack();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::add_column_sums;

    /// Every width through each block size and their remainders: the same
    /// f32 bits as adding the rows one by one into `db`.
    #[test]
    fn column_sums_round_as_the_row_loop() {
        for n in 1..=140 {
            let rows = 37;
            let dy: Vec<f32> = (0..rows * n).map(|i| ((i * 7919 % 1000) as f32 - 500.0) * 1.37e-3).collect();
            let start: Vec<f32> = (0..n).map(|j| (j as f32).sin()).collect();
            let mut want = start.clone();
            for row in dy.chunks_exact(n) {
                for (g, d) in want.iter_mut().zip(row) {
                    *g += *d;
                }
            }
            let mut got = start;
            add_column_sums(&mut got, &dy);
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(&want), "width {n}");
        }
    }
}
