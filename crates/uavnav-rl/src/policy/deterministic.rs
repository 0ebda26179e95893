//! The deterministic actor of TD3 and DDPG: `a = tanh(F(body(E(s))))`, as
//! SB3's TD3 actor (an MLP whose output is squashed; E the features
//! extractor, `encoder.rs`).

use super::encoder::{Encoder, EncoderTape};
use super::{Body, BodyTape, NetSpec};
use rand::Rng;
use uavnav_nn::tape::{NetId, Stamp};
use uavnav_nn::{Access, Activation, Mlp, MlpTape, Name, Params, Scalar, Visitor};

#[derive(Clone, Debug)]
pub struct DeterministicActor<T: Scalar> {
    /// E; `None` is the identity.
    encoder: Option<Encoder<T>>,
    body: Body<T>,
    /// Hidden layers use the configured activation, the output tanh.
    net: Mlp<T>,
    act_dim: usize,
    out_layer_tanh: bool,
    id: NetId,
}

/// One pass of the actor: the body's, the features (the MLP's input), the
/// MLP's, the actions, and the backward's buffer.
#[derive(Clone, Debug, Default)]
pub struct DeterministicTape<T: Scalar> {
    encoder: EncoderTape<T>,
    body: BodyTape<T>,
    f: Vec<T>,
    net: MlpTape<T>,
    actions: Vec<T>,
    d: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> DeterministicTape<T> {
    /// `a = μ(s)`, `[batch × k]`.
    pub fn actions(&self) -> &[T] {
        &self.actions
    }
    /// The DPCA gate of this pass, if the actor has one.
    pub fn gate(&self) -> Option<&[T]> {
        self.body.gate()
    }
    /// With an encoder, `f = [E(s), rest]` of this pass.
    pub fn features(&self) -> &[T] {
        self.encoder.features()
    }
}

impl<T: Scalar> DeterministicActor<T> {
    pub fn new(spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (dim, act_dim, activation) = (spec.feature_dim(), spec.act_dim, spec.activation);
        let encoder = spec.encoder(rng);
        let body = Body::new(spec.body, dim, spec.dpca_hidden, rng);
        let mut sizes = vec![dim];
        sizes.extend_from_slice(&spec.actor_hidden());
        sizes.push(act_dim);
        // With tanh hidden layers the MLP's own "activate last" is the squash.
        let same = activation == Activation::Tanh;
        DeterministicActor {
            encoder,
            body,
            net: Mlp::new(&sizes, activation, same, rng),
            act_dim,
            out_layer_tanh: !same,
            id: NetId::new(),
        }
    }

    pub fn act_dim(&self) -> usize {
        self.act_dim
    }
    pub fn encoder(&self) -> Option<&Encoder<T>> {
        self.encoder.as_ref()
    }
    pub fn body(&self) -> &Body<T> {
        &self.body
    }

    /// The MLP after the body, and whether a tanh follows its last layer
    /// (otherwise the MLP's own last activation is the tanh).
    pub fn net(&self) -> (&Mlp<T>, bool) {
        (&self.net, self.out_layer_tanh)
    }

    /// A tape for this actor's passes.
    pub fn tape(&self) -> DeterministicTape<T> {
        DeterministicTape { body: self.body.tape(), ..Default::default() }
    }

    /// `a = μ(s)` `[batch × k]`, kept on the tape for backward.
    pub fn forward<'t>(&self, tape: &'t mut DeterministicTape<T>, batch: usize, obs: &[T]) -> &'t [T] {
        let e = match &self.encoder {
            Some(enc) => enc.forward(&mut tape.encoder, batch, obs),
            None => obs,
        };
        let f = self.body.forward(&mut tape.body, batch, e);
        tape.f.clear();
        tape.f.extend_from_slice(f);
        let a = self.net.forward(&mut tape.net, batch, &tape.f);
        tape.actions.clear();
        tape.actions.extend_from_slice(a);
        if self.out_layer_tanh {
            tape.actions.iter_mut().for_each(|x| *x = x.tanh());
        }
        tape.stamp.record(&self.id, batch);
        &tape.actions
    }

    /// Accumulates the gradients of a loss given `∂L/∂a`.
    pub fn backward(&mut self, tape: &mut DeterministicTape<T>, d_actions: &[T]) {
        tape.stamp.take(&self.id, "DeterministicActor::backward");
        let DeterministicTape { encoder, body, f, net, actions, d, .. } = tape;
        d.clear();
        d.extend_from_slice(d_actions);
        if self.out_layer_tanh {
            d.iter_mut().zip(actions.iter()).for_each(|(d, a)| *d *= T::one() - *a * *a);
        }
        let learns = self.encoder.is_some();
        let want = !self.body.is_identity() || learns;
        if let Some(df) = self.net.backward(net, f, d, true, want) {
            if let (Some(de), Some(enc)) = (self.body.backward(body, df, learns), &mut self.encoder) {
                enc.backward(encoder, de, enc.out_dim());
            }
        }
    }
}

impl<T: Scalar> Params<T> for DeterministicActor<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        if let Some(e) = &mut self.encoder {
            e.visit_with(prefix, access, f);
        }
        self.body.visit_with(prefix, access, f);
        self.net.visit_with(&prefix.join("mu."), access, f);
    }
}
