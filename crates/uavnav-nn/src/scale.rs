//! A learned per-feature input scale, `f̃ = σ(w) ⊙ f`: the simplest gate,
//! with no dependence on the state. It is the control `scale-sac` of the 3D
//! ablation (docs/architecture.md, "Methods"): what DPCA's state-dependent
//! gate `g = σ(Φ(f) + Φ(f̂))` (Eq. 29) adds over scaling each feature by a
//! learned constant. `w` starts at 0, so every feature starts at half, as
//! DPCA's gate does on average.

use super::params::{Access, Name, Params, Visitor};
use super::scalar::Scalar;
use super::tape::{NetId, Stamp};

#[derive(Clone, Debug)]
pub struct Scale<T: Scalar> {
    /// The logits w, one per feature.
    w: Vec<T>,
    gw: Vec<T>,
    id: NetId,
}

/// One pass: its input f, the gate σ(w) repeated per row, the output f̃.
#[derive(Clone, Debug, Default)]
pub struct ScaleTape<T: Scalar> {
    f: Vec<T>,
    gate: Vec<T>,
    out: Vec<T>,
    df: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> ScaleTape<T> {
    /// σ(w) of the pass this tape holds, `[batch × dim]` like DPCA's gate.
    pub fn gate(&self) -> &[T] {
        &self.gate
    }
}

impl<T: Scalar> Scale<T> {
    pub fn new(dim: usize) -> Self {
        Scale { w: vec![T::zero(); dim], gw: vec![T::zero(); dim], id: NetId::new() }
    }

    /// The logits w.
    pub fn logits(&self) -> &[T] {
        &self.w
    }

    /// f̃ = σ(w) ⊙ f for `batch` rows of `f`.
    pub fn forward<'t>(&self, tape: &'t mut ScaleTape<T>, batch: usize, f: &[T]) -> &'t [T] {
        let ScaleTape { f: tf, gate, out, .. } = tape;
        tf.clear();
        tf.extend_from_slice(f);
        gate.clear();
        gate.extend_from_slice(&self.w);
        T::sigmoid_slice(gate);
        for _ in 1..batch {
            gate.extend_from_within(..self.w.len());
        }
        out.clear();
        out.extend(f.iter().zip(gate.iter()).map(|(x, g)| *x * *g));
        tape.stamp.record(&self.id, batch);
        &tape.out
    }

    /// Accumulates `∂L/∂w_j = Σ_b ∂L/∂f̃_bj · f_bj · σ(w_j)(1 − σ(w_j))`;
    /// returns `∂L/∂f = ∂L/∂f̃ ⊙ σ(w)` if `want_df` (as `Dpca::backward`).
    pub fn backward<'t>(&mut self, tape: &'t mut ScaleTape<T>, d_out: &[T], want_df: bool) -> Option<&'t [T]> {
        tape.stamp.take(&self.id, "Scale::backward");
        let d = self.w.len();
        let ScaleTape { f, gate, df, .. } = tape;
        for ((dy, x), g) in d_out.chunks_exact(d).zip(f.chunks_exact(d)).zip(gate.chunks_exact(d)) {
            for j in 0..d {
                self.gw[j] += dy[j] * x[j] * g[j] * (T::one() - g[j]);
            }
        }
        if !want_df {
            return None;
        }
        df.clear();
        df.extend(d_out.iter().zip(gate.iter()).map(|(dy, g)| *dy * *g));
        Some(&tape.df)
    }
}

impl<T: Scalar> Params<T> for Scale<T> {
    fn visit_with(&mut self, prefix: &Name, _access: Access, f: &mut Visitor<T>) {
        f(&prefix.join("weight"), &mut self.w, &mut self.gw);
    }
}
