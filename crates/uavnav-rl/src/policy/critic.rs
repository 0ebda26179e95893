//! Q critics `Q(s, a) = MLP([E(s), a])` (SB3's `ContinuousCritic`): `n` of
//! them side by side (twin for SAC and TD3, one for DDPG), reading one
//! features extractor E of their own (the identity, or an image's encoder,
//! `encoder.rs`), which every critic's loss trains.

use super::encoder::{Encoder, EncoderTape};
use super::NetSpec;
use rand::Rng;
use uavnav_nn::tape::{NetId, Stamp};
use uavnav_nn::{Access, Mlp, MlpTape, Name, Params, Scalar, Visitor};

#[derive(Clone, Debug)]
pub struct Critics<T: Scalar> {
    /// E; `None` is the identity.
    encoder: Option<Encoder<T>>,
    nets: Vec<Mlp<T>>,
    /// `|E(s)|`, where the action's columns start.
    obs_dim: usize,
    act_dim: usize,
    id: NetId,
}

/// One pass of the critics: their shared input `[s, a]`, each network's
/// tape and values, and the action gradient's buffers (the rows a critic
/// has a gradient for, their gradients, and their part of the tape).
#[derive(Clone, Debug, Default)]
pub struct CriticsTape<T: Scalar> {
    encoder: EncoderTape<T>,
    input: Vec<T>,
    /// `∂L/∂[E(s), a]` summed over the critics, for E's backward.
    d_input: Vec<T>,
    nets: Vec<MlpTape<T>>,
    q: Vec<Vec<T>>,
    da: Vec<T>,
    rows: Vec<usize>,
    dq_rows: Vec<T>,
    part: MlpTape<T>,
    stamp: Stamp,
}

impl<T: Scalar> Critics<T> {
    pub fn new(n: usize, spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (obs_dim, act_dim, activation) = (spec.feature_dim(), spec.act_dim, spec.activation);
        // With a shared encoder the critics read the actor's features.
        let encoder = if spec.shares_encoder() { None } else { spec.encoder(rng) };
        let mut sizes = vec![obs_dim + act_dim];
        sizes.extend_from_slice(&spec.hidden);
        sizes.push(1);
        Critics {
            encoder,
            nets: (0..n).map(|_| Mlp::new(&sizes, activation, false, rng)).collect(),
            obs_dim,
            act_dim,
            id: NetId::new(),
        }
    }

    pub fn nets(&self) -> &[Mlp<T>] {
        &self.nets
    }

    pub fn encoder(&self) -> Option<&Encoder<T>> {
        self.encoder.as_ref()
    }

    /// These critics reading the raw state through `encoder` of their own
    /// (SAC's target critics with a shared encoder: a copy of the actor's).
    pub fn with_encoder(mut self, encoder: Encoder<T>) -> Self {
        self.encoder = Some(encoder);
        self
    }

    /// `Q_i(s, a)` for every critic: `out[i][b]`; `obs` is the state, or
    /// with a shared encoder the features `[E(s), rest]` the actor's gave.
    pub fn forward<'t>(&self, tape: &'t mut CriticsTape<T>, batch: usize, obs: &[T], act: &[T]) -> &'t [Vec<T>] {
        let (d, k) = (self.obs_dim, self.act_dim);
        let CriticsTape { encoder, input, nets, q, .. } = tape;
        let obs = match &self.encoder {
            Some(e) => e.forward(encoder, batch, obs),
            None => obs,
        };
        input.clear();
        for b in 0..batch {
            input.extend_from_slice(&obs[b * d..(b + 1) * d]);
            input.extend_from_slice(&act[b * k..(b + 1) * k]);
        }
        nets.resize_with(self.nets.len(), MlpTape::default);
        q.resize_with(self.nets.len(), Vec::new);
        for ((net, t), qi) in self.nets.iter().zip(nets.iter_mut()).zip(q.iter_mut()) {
            qi.clear();
            qi.extend_from_slice(net.forward(t, batch, input));
        }
        tape.stamp.record(&self.id, batch);
        &tape.q
    }

    /// Accumulates parameter gradients from `∂L/∂Q_i` `dq[i][b]`, E's
    /// from every critic's.
    pub fn backward(&mut self, tape: &mut CriticsTape<T>, dq: &[Vec<T>]) {
        tape.stamp.take(&self.id, "Critics::backward");
        let learns = self.encoder.is_some();
        let CriticsTape { encoder, input, d_input, nets, .. } = tape;
        if learns {
            d_input.clear();
            d_input.resize(input.len(), T::zero());
        }
        for ((net, t), d) in self.nets.iter_mut().zip(nets.iter_mut()).zip(dq) {
            if let Some(dx) = net.backward(t, input, d, true, learns) {
                d_input.iter_mut().zip(dx).for_each(|(a, g)| *a += *g);
            }
        }
        if let Some(e) = &mut self.encoder {
            e.backward(encoder, d_input, self.obs_dim + self.act_dim);
        }
    }

    /// `∂L/∂a` `[batch × k]` from `∂L/∂Q_i`, without touching parameter
    /// gradients. A critic goes back through the rows it has a gradient for
    /// only (SAC's actor loss, Eq. 52, takes the smaller critic per row, so
    /// each of the twins has about half); the others would add zeros.
    pub fn action_gradient<'t>(&mut self, tape: &'t mut CriticsTape<T>, dq: &[Vec<T>]) -> &'t [T] {
        let batch = tape.stamp.take(&self.id, "Critics::action_gradient");
        let (d, k) = (self.obs_dim, self.act_dim);
        let CriticsTape { nets, da, rows, dq_rows, part, .. } = tape;
        da.clear();
        da.resize(batch * k, T::zero());
        for ((net, t), g) in self.nets.iter_mut().zip(nets.iter_mut()).zip(dq) {
            rows.clear();
            rows.extend((0..batch).filter(|&j| g[j] != T::zero()));
            if rows.is_empty() {
                continue;
            }
            if rows.len() == batch {
                for (a, g) in da.iter_mut().zip(net.input_gradient(t, g, d..d + k)) {
                    *a += *g;
                }
                continue;
            }
            dq_rows.clear();
            dq_rows.extend(rows.iter().map(|&j| g[j]));
            let dx = net.input_gradient_of_rows(t, rows, part, dq_rows, d..d + k);
            for (&j, g) in rows.iter().zip(dx.chunks_exact(k)) {
                for (a, g) in da[j * k..(j + 1) * k].iter_mut().zip(g) {
                    *a += *g;
                }
            }
        }
        &tape.da
    }
}

impl<T: Scalar> Params<T> for Critics<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        if let Some(e) = &mut self.encoder {
            e.visit_with(prefix, access, f);
        }
        for (i, n) in self.nets.iter_mut().enumerate() {
            n.visit_with(&prefix.item("qf", i), access, f);
        }
    }
}
