//! The networks of the three algorithms: an actor body in front of the actor
//! MLP (plain, DPCA gate, self-attention, or the two controls: a learned
//! constant scale, and a plain MLP widened to DPCA's parameter count), the squashed-Gaussian actor of
//! SAC, the deterministic actor of TD3/DDPG, and the Q critics.

pub mod critic;
pub mod deterministic;
pub mod encoder;
pub mod gaussian;

use encoder::{Encoder, ImageInput};
use rand::Rng;
use serde::{Deserialize, Serialize};
use uavnav_nn::attention::{AttentionTape, SelfAttention};
use uavnav_nn::dpca::{Dpca, DpcaTape};
use uavnav_nn::scale::{Scale, ScaleTape};
use uavnav_nn::{Access, Name, Params, Scalar, Visitor};

/// The shape of an actor-critic pair: sizes, hidden layers, activation, and
/// the actor's body.
#[derive(Clone, Debug, PartialEq)]
pub struct NetSpec {
    pub obs_dim: usize,
    pub act_dim: usize,
    pub hidden: Vec<usize>,
    pub activation: uavnav_nn::Activation,
    pub body: BodyKind,
    /// Width of the DPCA gate's hidden layer (Φ).
    pub dpca_hidden: usize,
    /// With an image observation: the image and its encoder E.
    pub image: Option<ImageInput>,
}

/// Which transform the actor applies to the state before its MLP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    Mlp,
    Dpca,
    Attention,
    /// `σ(w) ⊙ s`, a learned per-feature scale (`nn/scale.rs`).
    Scale,
    /// No body; the actor's first hidden layer widened until the actor has
    /// as many parameters as with DPCA (`NetSpec::actor_hidden`).
    Wide,
}

impl NetSpec {
    /// `|f|`, what the networks after the extractor read: the state, or
    /// with an image the encoder's features and the rest of the state.
    pub fn feature_dim(&self) -> usize {
        match &self.image {
            None => self.obs_dim,
            Some(i) => {
                let out = i.out_dim().expect("RunConfig::net_spec checked the encoder");
                out + self.obs_dim - i.size[0] * i.size[1]
            }
        }
    }

    /// The extractor E: `None` (the identity) without an image.
    pub fn encoder<T: Scalar>(&self, rng: &mut impl Rng) -> Option<Encoder<T>> {
        let i = self.image.as_ref()?;
        Some(Encoder::new(i, self.obs_dim, rng).expect("RunConfig::net_spec checked the encoder"))
    }

    /// Whether the critics read the actor's encoder (`ImageInput::shared`).
    pub fn shares_encoder(&self) -> bool {
        self.image.as_ref().is_some_and(|i| i.shared)
    }

    /// The actor MLP's hidden widths: `hidden`, except for `Wide`, whose
    /// first layer gains the units that DPCA's gate has parameters for.
    /// A unit of the first layer costs `obs_dim + 1` weights in and one per
    /// unit of the layer after it (or per output head), so the widening is
    /// the gate's count over that, rounded to the nearest unit.
    pub fn actor_hidden(&self) -> Vec<usize> {
        let mut hidden = self.hidden.clone();
        if self.body == BodyKind::Wide {
            if let Some(first) = hidden.first_mut() {
                let (d, h) = (self.feature_dim(), self.dpca_hidden);
                let gate = (d * h + h) + (h * d + d);
                let next = self.hidden.get(1).copied().unwrap_or(2 * self.act_dim);
                let per_unit = d + 1 + next;
                *first += (gate + per_unit / 2) / per_unit;
            }
        }
        hidden
    }
}

/// The actor's feature stage after the extractor E (the identity over the
/// state, SB3's flatten extractor, or with an image the encoder of
/// `encoder.rs`; docs/architecture.md, "Methods"): the chosen transform.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // one body per actor: size does not matter
pub enum Body<T: Scalar> {
    Identity,
    Dpca(Dpca<T>),
    Attention(SelfAttention<T>),
    Scale(Scale<T>),
}

/// One pass of a body (the identity keeps nothing).
#[derive(Clone, Debug, Default)]
pub enum BodyTape<T: Scalar> {
    #[default]
    Identity,
    Dpca(DpcaTape<T>),
    /// Boxed: the attention keeps many buffers, the other tapes few.
    Attention(Box<AttentionTape<T>>),
    Scale(ScaleTape<T>),
}

impl<T: Scalar> BodyTape<T> {
    /// The gate of the pass this tape holds (DPCA's g, or the scale σ(w)),
    /// if the body has one.
    pub fn gate(&self) -> Option<&[T]> {
        match self {
            BodyTape::Dpca(t) => Some(t.gate()),
            BodyTape::Scale(t) => Some(t.gate()),
            _ => None,
        }
    }
}

impl<T: Scalar> Body<T> {
    pub fn new(kind: BodyKind, dim: usize, dpca_hidden: usize, rng: &mut impl Rng) -> Self {
        match kind {
            BodyKind::Mlp | BodyKind::Wide => Body::Identity,
            BodyKind::Dpca => Body::Dpca(Dpca::new(dim, dpca_hidden, rng)),
            BodyKind::Attention => Body::Attention(SelfAttention::new(dim, rng)),
            BodyKind::Scale => Body::Scale(Scale::new(dim)),
        }
    }

    /// A tape for this body's passes.
    pub fn tape(&self) -> BodyTape<T> {
        match self {
            Body::Identity => BodyTape::Identity,
            Body::Dpca(_) => BodyTape::Dpca(DpcaTape::default()),
            Body::Attention(_) => BodyTape::Attention(Box::default()),
            Body::Scale(_) => BodyTape::Scale(ScaleTape::default()),
        }
    }

    /// The features the actor's MLP reads: `s` itself, or the body's output.
    pub fn forward<'a>(&self, tape: &'a mut BodyTape<T>, batch: usize, s: &'a [T]) -> &'a [T] {
        match (self, tape) {
            (Body::Identity, _) => s,
            (Body::Dpca(d), BodyTape::Dpca(t)) => d.forward(t, batch, s),
            (Body::Attention(a), BodyTape::Attention(t)) => a.forward(t, batch, s),
            (Body::Scale(x), BodyTape::Scale(t)) => x.forward(t, batch, s),
            _ => panic!("Body::forward: the tape is another kind of body's"),
        }
    }

    /// Accumulates the body's parameter gradients from `∂L/∂f̃`; returns
    /// `∂L/∂f` if `want_df` (an encoder before the body learns from it;
    /// the identity extractor has nothing to learn, so it is not asked).
    pub fn backward<'a>(&mut self, tape: &'a mut BodyTape<T>, d: &'a [T], want_df: bool) -> Option<&'a [T]> {
        match (self, tape) {
            (Body::Identity, _) => want_df.then_some(d),
            (Body::Dpca(x), BodyTape::Dpca(t)) => x.backward(t, d, want_df),
            (Body::Attention(x), BodyTape::Attention(t)) => x.backward(t, d, want_df),
            (Body::Scale(x), BodyTape::Scale(t)) => x.backward(t, d, want_df),
            _ => panic!("Body::backward: the tape is another kind of body's"),
        }
    }

    pub fn is_identity(&self) -> bool {
        matches!(self, Body::Identity)
    }
}

impl<T: Scalar> Params<T> for Body<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        match self {
            Body::Identity => {}
            Body::Dpca(d) => d.visit_with(&prefix.join("dpca."), access, f),
            Body::Attention(a) => a.visit_with(&prefix.join("attention."), access, f),
            Body::Scale(x) => x.visit_with(&prefix.join("scale."), access, f),
        }
    }
}
