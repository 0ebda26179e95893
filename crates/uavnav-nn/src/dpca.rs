//! The dual-path channel-attention gate of Eq. 26–30:
//! `m = max_j f_j` (27), `f̂ = m·1` (28), `g = σ(Φ(f) + Φ(f̂))` (29) with one
//! shared `Φ = Linear(d, h) → ReLU → Linear(h, d)` (CBAM's shared MLP), and
//! `f̃ = f ⊙ g` (30). The gate `g` of a pass stays on its tape, so that it
//! can be logged per feature.

use super::activation::Activation;
use super::mlp::Mlp;
use super::mlp::MlpTape;
use super::params::{Access, Name, Params, Visitor};
use super::scalar::Scalar;
use super::tape::{NetId, Stamp};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct Dpca<T: Scalar> {
    /// The shared mapping Φ.
    phi: Mlp<T>,
    dim: usize,
    id: NetId,
}

/// One pass of the gate: Φ's stacked input (which holds the input f) and
/// tape, the argmax of each row, the gate g and the output f̃; and the
/// backward's buffers.
#[derive(Clone, Debug, Default)]
pub struct DpcaTape<T: Scalar> {
    /// Φ's input: rows 0..B are f, rows B..2B are m·1.
    stacked: Vec<T>,
    phi: MlpTape<T>,
    argmax: Vec<usize>,
    gate: Vec<T>,
    out: Vec<T>,
    df: Vec<T>,
    dz2: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> DpcaTape<T> {
    /// g of the pass this tape holds, `[batch × dim]`.
    pub fn gate(&self) -> &[T] {
        &self.gate
    }
}

impl<T: Scalar> Dpca<T> {
    /// `hidden` defaults to `max(4, d/2)` (docs/architecture.md, "Methods").
    pub fn new(dim: usize, hidden: usize, rng: &mut impl Rng) -> Self {
        Dpca { phi: Mlp::new(&[dim, hidden, dim], Activation::Relu, false, rng), dim, id: NetId::new() }
    }

    pub fn phi(&self) -> &Mlp<T> {
        &self.phi
    }

    /// f̃ = f ⊙ g (Eq. 30) for `batch` rows of `f`.
    pub fn forward<'t>(&self, tape: &'t mut DpcaTape<T>, batch: usize, f: &[T]) -> &'t [T] {
        let d = self.dim;
        let DpcaTape { stacked, phi, argmax, gate, out, .. } = tape;
        // Both paths through Φ in one pass: rows 0..B are f, rows B..2B are m·1.
        stacked.clear();
        stacked.extend_from_slice(f);
        argmax.clear();
        for row in f.chunks_exact(d) {
            let (j, m) = row
                .iter()
                .enumerate()
                .fold((0, T::neg_infinity()), |(bj, bm), (j, &v)| if v > bm { (j, v) } else { (bj, bm) });
            argmax.push(j);
            stacked.extend(std::iter::repeat_n(m, d));
        }
        let z = self.phi.forward(phi, 2 * batch, stacked);
        let (direct, maxpath) = z.split_at(batch * d);
        gate.clear();
        gate.extend(direct.iter().zip(maxpath).map(|(a, b)| *a + *b));
        T::sigmoid_slice(gate);
        out.clear();
        out.extend(f.iter().zip(gate.iter()).map(|(x, g)| *x * *g));
        tape.stamp.record(&self.id, batch);
        &tape.out
    }

    /// Accumulates Φ's gradients; returns `∂L/∂f` if `want_df`. The actor's
    /// extractor is the identity over the state, so training never asks:
    /// skipping it saves Φ's first input gradient and the argmax pass.
    pub fn backward<'t>(&mut self, tape: &'t mut DpcaTape<T>, d_out: &[T], want_df: bool) -> Option<&'t [T]> {
        let b = tape.stamp.take(&self.id, "Dpca::backward");
        let d = self.dim;
        let DpcaTape { stacked, phi, argmax, gate, df, dz2, .. } = tape;
        let f = &stacked[..b * d];
        // z = Φ(f) + Φ(m·1), f̃ = f ⊙ g: the same dz = ∂L/∂f̃ ⊙ f ⊙ g(1 − g)
        // flows into both stacked halves.
        dz2.clear();
        dz2.extend(d_out.iter().zip(f).zip(gate.iter()).map(|((dy, f), g)| *dy * *f * *g * (T::one() - *g)));
        dz2.extend_from_within(..);
        let dx = self.phi.backward(phi, stacked, dz2, true, want_df)?;
        let (d_direct, d_max) = dx.split_at(b * d);
        // The direct gradient of f̃ = f ⊙ g, then the gate's.
        df.clear();
        df.extend(d_out.iter().zip(gate.iter()).map(|(x, g)| *x * *g));
        for (i, (dfr, (ddr, dmr))) in
            df.chunks_exact_mut(d).zip(d_direct.chunks_exact(d).zip(d_max.chunks_exact(d))).enumerate()
        {
            for (x, y) in dfr.iter_mut().zip(ddr) {
                *x += *y;
            }
            // m = max_j f_j sends its gradient (summed over the broadcast) to the argmax.
            dfr[argmax[i]] += dmr.iter().copied().sum::<T>();
        }
        Some(&tape.df)
    }
}

impl<T: Scalar> Params<T> for Dpca<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        self.phi.visit_with(&prefix.join("phi."), access, f);
    }
}
