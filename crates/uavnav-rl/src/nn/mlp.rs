//! A stack of Linear layers with an activation after each hidden layer and,
//! optionally, after the last one (SB3's `create_mlp` and the actor latent).

use super::{Activation, Linear, Params, Scalar, Visitor};
use rand::Rng;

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
}

impl<T: Scalar> Mlp<T> {
    /// `sizes = [in, h1, ..., out]`.
    pub fn new(sizes: &[usize], activation: Activation, activate_last: bool, rng: &mut impl Rng) -> Self {
        let layers = sizes.windows(2).map(|w| Linear::new(w[0], w[1], true, rng)).collect::<Vec<_>>();
        let n = layers.len();
        Mlp { layers, activation, activate_last, outs: vec![Vec::new(); n], batch: 0 }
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
    pub fn backward(&mut self, x: &[T], dy: &[T], params: bool, want_dx: bool) -> Option<Vec<T>> {
        let Mlp { layers, activation, activate_last, outs, batch } = self;
        let n = layers.len();
        let mut d = dy.to_vec();
        let mut next = Vec::new();
        for i in (0..n).rev() {
            if i + 1 < n || *activate_last {
                activation.backward(&outs[i], &mut d);
            }
            let xi: &[T] = if i == 0 { x } else { &outs[i - 1] };
            let need_dx = i > 0 || want_dx;
            if params {
                layers[i].backward(*batch, xi, &d, if need_dx { Some(&mut next) } else { None });
            } else if need_dx {
                layers[i].backward_input(*batch, &d, &mut next);
            }
            if need_dx {
                std::mem::swap(&mut d, &mut next);
            }
        }
        want_dx.then_some(d)
    }
}

impl<T: Scalar> Params<T> for Mlp<T> {
    fn visit(&mut self, prefix: &str, f: &mut Visitor<T>) {
        for (i, l) in self.layers.iter_mut().enumerate() {
            l.visit(&format!("{prefix}{i}."), f);
        }
    }
}
