//! The dual-path channel-attention gate of Eq. 26–30:
//! `m = max_j f_j` (27), `f̂ = m·1` (28), `g = σ(Φ(f) + Φ(f̂))` (29) with one
//! shared `Φ = Linear(d, h) → ReLU → Linear(h, d)` (CBAM's shared MLP), and
//! `f̃ = f ⊙ g` (30). The gate `g` of the last forward pass is kept so that
//! it can be logged per feature.

use super::activation::sigmoid;
use super::{Activation, Mlp, Name, Params, Scalar, Visitor};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct Dpca<T: Scalar> {
    /// The shared mapping Φ.
    pub phi: Mlp<T>,
    pub dim: usize,
    f: Vec<T>,
    /// Φ's input of the last forward: rows 0..B are f, rows B..2B are m·1.
    stacked: Vec<T>,
    argmax: Vec<usize>,
    /// g of the last forward pass, `[batch × dim]`.
    pub gate: Vec<T>,
    batch: usize,
}

impl<T: Scalar> Dpca<T> {
    /// `hidden` defaults to `max(4, d/2)` (docs/architecture.md, "Methods").
    pub fn new(dim: usize, hidden: usize, rng: &mut impl Rng) -> Self {
        Dpca {
            phi: Mlp::new(&[dim, hidden, dim], Activation::Relu, false, rng),
            dim,
            f: Vec::new(),
            stacked: Vec::new(),
            argmax: Vec::new(),
            gate: Vec::new(),
            batch: 0,
        }
    }

    pub fn forward(&mut self, batch: usize, f: &[T]) -> Vec<T> {
        let d = self.dim;
        self.batch = batch;
        self.f.clear();
        self.f.extend_from_slice(f);
        // Both paths through Φ in one pass: rows 0..B are f, rows B..2B are m·1.
        let mut stacked = std::mem::take(&mut self.stacked);
        stacked.clear();
        stacked.extend_from_slice(f);
        self.argmax.clear();
        for row in f.chunks_exact(d) {
            let (j, m) = row
                .iter()
                .enumerate()
                .fold((0, T::neg_infinity()), |(bj, bm), (j, &v)| if v > bm { (j, v) } else { (bj, bm) });
            self.argmax.push(j);
            stacked.extend(std::iter::repeat_n(m, d));
        }
        let z = self.phi.forward(2 * batch, &stacked);
        let (direct, maxpath) = z.split_at(batch * d);
        self.gate.clear();
        self.gate.extend(direct.iter().zip(maxpath).map(|(a, b)| sigmoid(*a + *b)));
        self.stacked = stacked;
        f.iter().zip(&self.gate).map(|(x, g)| *x * *g).collect()
    }

    /// Accumulates Φ's gradients and returns `∂L/∂f`.
    pub fn backward(&mut self, d_out: &[T]) -> Vec<T> {
        let (b, d) = (self.batch, self.dim);
        // f̃ = f ⊙ g: the direct gradient, and the gate's.
        let mut df: Vec<T> = d_out.iter().zip(&self.gate).map(|(x, g)| *x * *g).collect();
        let dz: Vec<T> =
            d_out.iter().zip(&self.f).zip(&self.gate).map(|((dy, f), g)| *dy * *f * *g * (T::one() - *g)).collect();
        // z = Φ(f) + Φ(m·1): the same dz flows into both stacked halves.
        let mut dz2 = dz.clone();
        dz2.extend_from_slice(&dz);
        let dx = self.phi.backward(&self.stacked, &dz2, true, true).expect("input gradient requested");
        let (d_direct, d_max) = dx.split_at(b * d);
        for (i, (dfr, (ddr, dmr))) in
            df.chunks_exact_mut(d).zip(d_direct.chunks_exact(d).zip(d_max.chunks_exact(d))).enumerate()
        {
            for (x, y) in dfr.iter_mut().zip(ddr) {
                *x += *y;
            }
            // m = max_j f_j sends its gradient (summed over the broadcast) to the argmax.
            dfr[self.argmax[i]] += dmr.iter().copied().sum::<T>();
        }
        df
    }
}

impl<T: Scalar> Params<T> for Dpca<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        self.phi.visit(&prefix.join("phi."), f);
    }
}
