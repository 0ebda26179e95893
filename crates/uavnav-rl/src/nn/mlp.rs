//! A stack of Linear layers with an activation after each hidden layer and,
//! optionally, after the last one (SB3's `create_mlp` and the actor latent).

use super::{Activation, Linear, Name, Params, Scalar, Visitor};
use rand::Rng;
use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Mlp<T: Scalar> {
    pub layers: Vec<Linear<T>>,
    pub activation: Activation,
    /// Whether the last layer is followed by the activation too.
    pub activate_last: bool,
    /// Per-layer outputs of the last forward pass (post-activation), kept for
    /// backward. The input is not copied: `backward` is given it again.
    outs: Vec<Vec<T>>,
    batch: usize,
    /// The gradient flowing back and the next one (reused across calls).
    grads: [Vec<T>; 2],
}

impl<T: Scalar> Mlp<T> {
    /// `sizes = [in, h1, ..., out]`.
    pub fn new(sizes: &[usize], activation: Activation, activate_last: bool, rng: &mut impl Rng) -> Self {
        let layers = sizes.windows(2).map(|w| Linear::new(w[0], w[1], true, rng)).collect::<Vec<_>>();
        let n = layers.len();
        Mlp { layers, activation, activate_last, outs: vec![Vec::new(); n], batch: 0, grads: Default::default() }
    }

    pub fn n_in(&self) -> usize {
        self.layers[0].n_in
    }
    pub fn n_out(&self) -> usize {
        self.layers.last().map_or(0, |l| l.n_out)
    }

    /// Forward pass; the result is `self.output()`.
    pub fn forward(&mut self, batch: usize, x: &[T]) -> &[T] {
        self.batch = batch;
        let n = self.layers.len();
        for i in 0..n {
            let (prev, rest) = self.outs.split_at_mut(i);
            let src: &[T] = if i == 0 { x } else { &prev[i - 1] };
            self.layers[i].forward(batch, src, &mut rest[0]);
            if i + 1 < n || self.activate_last {
                self.activation.forward(&mut rest[0]);
            }
        }
        &self.outs[n - 1]
    }

    pub fn output(&self) -> &[T] {
        &self.outs[self.layers.len() - 1]
    }

    /// Forward without keeping anything for backward (inference, targets).
    pub fn infer(&self, batch: usize, x: &[T], tmp: &mut [Vec<T>; 2]) -> Vec<T> {
        let n = self.layers.len();
        let [a, b] = tmp;
        a.clear();
        a.extend_from_slice(x);
        for (i, l) in self.layers.iter().enumerate() {
            l.forward(batch, a, b);
            if i + 1 < n || self.activate_last {
                self.activation.forward(b);
            }
            std::mem::swap(a, b);
        }
        a.clone()
    }

    /// Backward from `dy` (gradient w.r.t. the output), given the input `x`
    /// of the last forward pass. Accumulates parameter gradients when
    /// `params` is true; returns the input gradient if asked.
    pub fn backward(&mut self, x: &[T], dy: &[T], params: bool, want_dx: bool) -> Option<&[T]> {
        let n_in = self.n_in();
        self.backward_to(x, dy, params, want_dx.then_some(0..n_in))
    }

    /// The gradient w.r.t. the input columns `cols` only (`[batch × |cols|]`),
    /// without touching parameter gradients.
    pub fn input_gradient(&mut self, dy: &[T], cols: Range<usize>) -> &[T] {
        self.backward_to(&[], dy, false, Some(cols)).expect("input gradient requested")
    }

    fn backward_to(&mut self, x: &[T], dy: &[T], params: bool, dx_cols: Option<Range<usize>>) -> Option<&[T]> {
        let Mlp { layers, activation, activate_last, outs, batch, grads: [d, next] } = self;
        let n = layers.len();
        d.clear();
        d.extend_from_slice(dy);
        for i in (0..n).rev() {
            if i + 1 < n || *activate_last {
                activation.backward(&outs[i], d);
            }
            let xi: &[T] = if i == 0 { x } else { &outs[i - 1] };
            let need_dx = i > 0 || dx_cols.is_some();
            if params {
                layers[i].backward(*batch, xi, d, None);
            }
            if need_dx {
                match (i, &dx_cols) {
                    (0, Some(cols)) => layers[0].backward_input_cols(*batch, d, cols.clone(), next),
                    _ => layers[i].backward_input(*batch, d, next),
                }
                std::mem::swap(d, next);
            }
        }
        dx_cols.is_some().then_some(&d[..])
    }
}

impl<T: Scalar> Params<T> for Mlp<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        for (i, l) in self.layers.iter_mut().enumerate() {
            l.visit(&prefix.item("", i), f);
        }
    }
}
