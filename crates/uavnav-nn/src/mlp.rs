//! A stack of Linear layers with an activation after each hidden layer and,
//! optionally, after the last one (SB3's `create_mlp` and the actor latent).

use super::activation::Activation;
use super::linear::Linear;
use super::params::{Access, Name, Params, Visitor};
use super::scalar::Scalar;
use super::tape::{NetId, Stamp};
use rand::Rng;
use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Mlp<T: Scalar> {
    layers: Vec<Linear<T>>,
    activation: Activation,
    /// Whether the last layer is followed by the activation too.
    activate_last: bool,
    id: NetId,
}

/// One pass of an [`Mlp`]: every layer's output (post-activation) for the
/// backward — the input is not copied, backward is given it again — and
/// the backward's two gradient buffers.
#[derive(Clone, Debug, Default)]
pub struct MlpTape<T: Scalar> {
    outs: Vec<Vec<T>>,
    grads: [Vec<T>; 2],
    stamp: Stamp,
}

impl<T: Scalar> MlpTape<T> {
    /// The output of the forward pass this tape holds.
    pub fn output(&self) -> &[T] {
        self.outs.last().map_or(&[], |o| &o[..])
    }
}

impl<T: Scalar> Mlp<T> {
    /// `sizes = [in, h1, ..., out]`.
    pub fn new(sizes: &[usize], activation: Activation, activate_last: bool, rng: &mut impl Rng) -> Self {
        let layers = sizes.windows(2).map(|w| Linear::new(w[0], w[1], true, rng)).collect::<Vec<_>>();
        Mlp { layers, activation, activate_last, id: NetId::new() }
    }

    pub fn n_in(&self) -> usize {
        self.layers[0].n_in()
    }
    pub fn n_out(&self) -> usize {
        self.layers.last().map_or(0, |l| l.n_out())
    }
    pub fn layers(&self) -> &[Linear<T>] {
        &self.layers
    }

    pub fn activation(&self) -> Activation {
        self.activation
    }

    /// Whether layer `i`'s output goes through the activation.
    pub fn activated(&self, i: usize) -> bool {
        i + 1 < self.layers.len() || self.activate_last
    }

    /// Forward pass into `tape`; returns the output `[batch × out]`.
    pub fn forward<'t>(&self, tape: &'t mut MlpTape<T>, batch: usize, x: &[T]) -> &'t [T] {
        let n = self.layers.len();
        tape.outs.resize_with(n, Vec::new);
        for i in 0..n {
            let (prev, rest) = tape.outs.split_at_mut(i);
            let src: &[T] = if i == 0 { x } else { &prev[i - 1] };
            let f = self.activated(i).then_some(self.activation);
            self.layers[i].forward_then(batch, src, f, &mut rest[0]);
        }
        tape.stamp.record(&self.id, batch);
        &tape.outs[n - 1]
    }

    /// Forward without a tape (inference, targets): two ping-pong buffers.
    pub fn infer(&self, batch: usize, x: &[T], tmp: &mut [Vec<T>; 2]) -> Vec<T> {
        let [a, b] = tmp;
        a.clear();
        a.extend_from_slice(x);
        for (i, l) in self.layers.iter().enumerate() {
            l.forward_then(batch, a, self.activated(i).then_some(self.activation), b);
            std::mem::swap(a, b);
        }
        a.clone()
    }

    /// Backward of the pass `tape` holds, from `dy` (the gradient w.r.t.
    /// the output), given that pass's input `x`. Accumulates parameter
    /// gradients when `params` is true; returns the input gradient if asked.
    pub fn backward<'t>(
        &mut self,
        tape: &'t mut MlpTape<T>,
        x: &[T],
        dy: &[T],
        params: bool,
        want_dx: bool,
    ) -> Option<&'t [T]> {
        let n_in = self.n_in();
        self.backward_to(tape, x, dy, params, want_dx.then_some(0..n_in))
    }

    /// The gradient w.r.t. the input columns `cols` only (`[batch × |cols|]`),
    /// without touching parameter gradients.
    pub fn input_gradient<'t>(&mut self, tape: &'t mut MlpTape<T>, dy: &[T], cols: Range<usize>) -> &'t [T] {
        match self.backward_to(tape, &[], dy, false, Some(cols)) {
            Some(dx) => dx,
            None => unreachable!("backward_to returns the input gradient when columns are given"),
        }
    }

    /// `input_gradient` for some rows of the tape's batch only: `dy` holds
    /// their gradients in the order of `rows`, and so does the result, which
    /// `sub` keeps. Rows do not mix in a backward pass, so each row comes out
    /// as it would in the whole batch, and rows whose gradient is zero can be
    /// left out (in Eq. 52 only the smaller critic of each row has one).
    pub fn input_gradient_of_rows<'t>(
        &mut self,
        tape: &mut MlpTape<T>,
        rows: &[usize],
        sub: &'t mut MlpTape<T>,
        dy: &[T],
        cols: Range<usize>,
    ) -> &'t [T] {
        let batch = tape.stamp.take(&self.id, "Mlp::input_gradient_of_rows");
        sub.outs.resize_with(tape.outs.len(), Vec::new);
        for (part, whole) in sub.outs.iter_mut().zip(&tape.outs) {
            let w = whole.len() / batch;
            part.clear();
            for &r in rows {
                part.extend_from_slice(&whole[r * w..(r + 1) * w]);
            }
        }
        sub.stamp.record(&self.id, rows.len());
        self.input_gradient(sub, dy, cols)
    }

    fn backward_to<'t>(
        &mut self,
        tape: &'t mut MlpTape<T>,
        x: &[T],
        dy: &[T],
        params: bool,
        dx_cols: Option<Range<usize>>,
    ) -> Option<&'t [T]> {
        let batch = tape.stamp.take(&self.id, "Mlp::backward");
        let MlpTape { outs, grads: [d, next], .. } = tape;
        let n = self.layers.len();
        d.clear();
        d.extend_from_slice(dy);
        for i in (0..n).rev() {
            if self.activated(i) {
                self.activation.backward(&outs[i], d, next);
                std::mem::swap(d, next);
            }
            let xi: &[T] = if i == 0 { x } else { &outs[i - 1] };
            let need_dx = i > 0 || dx_cols.is_some();
            if params {
                self.layers[i].backward(batch, xi, d, None);
            }
            if need_dx {
                match (i, &dx_cols) {
                    (0, Some(cols)) => self.layers[0].backward_input_cols(batch, d, cols.clone(), next),
                    _ => self.layers[i].backward_input(batch, d, next),
                }
                std::mem::swap(d, next);
            }
        }
        dx_cols.is_some().then_some(&d[..])
    }
}

impl<T: Scalar> Params<T> for Mlp<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        for (i, l) in self.layers.iter_mut().enumerate() {
            l.visit_with(&prefix.item("", i), access, f);
        }
    }
}
