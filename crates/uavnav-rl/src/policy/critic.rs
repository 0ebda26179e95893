//! Q critics `Q(s, a) = MLP([s, a])` (SB3's `ContinuousCritic`): `n` of them
//! side by side (twin for SAC and TD3, one for DDPG).

use super::NetSpec;
use crate::nn::{Mlp, Name, Params, Scalar, Visitor};
use rand::Rng;

#[derive(Clone, Debug)]
pub struct Critics<T: Scalar> {
    pub nets: Vec<Mlp<T>>,
    pub obs_dim: usize,
    pub act_dim: usize,
    input: Vec<T>,
}

impl<T: Scalar> Critics<T> {
    pub fn new(n: usize, spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (obs_dim, act_dim, activation) = (spec.obs_dim, spec.act_dim, spec.activation);
        let mut sizes = vec![obs_dim + act_dim];
        sizes.extend_from_slice(&spec.hidden);
        sizes.push(1);
        Critics {
            nets: (0..n).map(|_| Mlp::new(&sizes, activation, false, rng)).collect(),
            obs_dim,
            act_dim,
            input: Vec::new(),
        }
    }

    fn concat(&mut self, batch: usize, obs: &[T], act: &[T]) {
        let (d, k) = (self.obs_dim, self.act_dim);
        self.input.clear();
        for b in 0..batch {
            self.input.extend_from_slice(&obs[b * d..(b + 1) * d]);
            self.input.extend_from_slice(&act[b * k..(b + 1) * k]);
        }
    }

    /// `Q_i(s, a)` for every critic: `out[i][b]`.
    pub fn forward(&mut self, batch: usize, obs: &[T], act: &[T]) -> Vec<Vec<T>> {
        self.concat(batch, obs, act);
        let input = std::mem::take(&mut self.input);
        let q = self.nets.iter_mut().map(|n| n.forward(batch, &input).to_vec()).collect();
        self.input = input;
        q
    }

    /// Accumulates parameter gradients from `∂L/∂Q_i` `dq[i][b]`.
    pub fn backward(&mut self, dq: &[Vec<T>]) {
        for (net, d) in self.nets.iter_mut().zip(dq) {
            net.backward(&self.input, d, true, false);
        }
    }

    /// `∂L/∂a` `[batch × k]` from `∂L/∂Q_i`, without touching parameter gradients.
    pub fn action_gradient(&mut self, batch: usize, dq: &[Vec<T>]) -> Vec<T> {
        let (d, k) = (self.obs_dim, self.act_dim);
        let mut da = vec![T::zero(); batch * k];
        for (net, g) in self.nets.iter_mut().zip(dq) {
            if g.iter().all(|x| *x == T::zero()) {
                continue;
            }
            for (a, g) in da.iter_mut().zip(net.input_gradient(g, d..d + k)) {
                *a += *g;
            }
        }
        da
    }
}

impl<T: Scalar> Params<T> for Critics<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        for (i, n) in self.nets.iter_mut().enumerate() {
            n.visit(&prefix.item("qf", i), f);
        }
    }
}
