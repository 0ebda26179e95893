//! The deterministic actor of TD3 and DDPG: `a = tanh(F(body(s)))`, as SB3's
//! TD3 actor (an MLP whose output is squashed).

use super::{Body, NetSpec};
use crate::nn::{Activation, Mlp, Name, Params, Scalar, Visitor};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct DeterministicActor<T: Scalar> {
    pub body: Body<T>,
    /// Hidden layers use the configured activation, the output tanh.
    pub net: Mlp<T>,
    pub act_dim: usize,
    out_layer_tanh: bool,
    /// The body's output (the MLP's input) of the last forward.
    f: Vec<T>,
}

impl<T: Scalar> DeterministicActor<T> {
    pub fn new(spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (obs_dim, act_dim, activation) = (spec.obs_dim, spec.act_dim, spec.activation);
        let body = Body::new(spec.body, obs_dim, spec.dpca_hidden, rng);
        let mut sizes = vec![obs_dim];
        sizes.extend_from_slice(&spec.hidden);
        sizes.push(act_dim);
        // With tanh hidden layers the MLP's own "activate last" is the squash.
        let same = activation == Activation::Tanh;
        DeterministicActor {
            body,
            net: Mlp::new(&sizes, activation, same, rng),
            act_dim,
            out_layer_tanh: !same,
            f: Vec::new(),
        }
    }

    /// `a = μ(s)` `[batch × k]`, kept for backward.
    pub fn forward(&mut self, batch: usize, obs: &[T]) -> Vec<T> {
        self.f = self.body.forward(batch, obs);
        let mut a = self.net.forward(batch, &self.f).to_vec();
        if self.out_layer_tanh {
            a.iter_mut().for_each(|x| *x = x.tanh());
        }
        a
    }

    pub fn backward(&mut self, d_actions: &[T], actions: &[T]) {
        let mut d = d_actions.to_vec();
        if self.out_layer_tanh {
            d.iter_mut().zip(actions).for_each(|(d, a)| *d *= T::one() - *a * *a);
        }
        let want = !matches!(self.body, Body::Identity);
        if let Some(df) = self.net.backward(&self.f, &d, true, want) {
            self.body.backward(df);
        }
    }
}

impl<T: Scalar> Params<T> for DeterministicActor<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        self.body.visit(prefix, f);
        self.net.visit(&prefix.join("mu."), f);
    }
}
