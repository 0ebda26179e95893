//! The networks of the three algorithms: an actor body in front of the actor
//! MLP (plain, DPCA gate, or self-attention), the squashed-Gaussian actor of
//! SAC, the deterministic actor of TD3/DDPG, and the Q critics.

pub mod critic;
pub mod deterministic;
pub mod gaussian;

use crate::nn::attention::SelfAttention;
use crate::nn::dpca::Dpca;
use crate::nn::{Name, Params, Scalar, Visitor};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// The shape of an actor-critic pair: sizes, hidden layers, activation, and
/// the actor's body.
#[derive(Clone, Debug, PartialEq)]
pub struct NetSpec {
    pub obs_dim: usize,
    pub act_dim: usize,
    pub hidden: Vec<usize>,
    pub activation: crate::nn::Activation,
    pub body: BodyKind,
    /// Width of the DPCA gate's hidden layer (Φ).
    pub dpca_hidden: usize,
}

/// Which transform the actor applies to the state before its MLP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    Mlp,
    Dpca,
    Attention,
}

/// The actor's feature stage: the extractor E is the identity over the state
/// (SB3's flatten extractor; docs/architecture.md, "Methods"), followed by the chosen transform.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // one body per actor: size does not matter
pub enum Body<T: Scalar> {
    Identity,
    Dpca(Dpca<T>),
    Attention(SelfAttention<T>),
}

impl<T: Scalar> Body<T> {
    pub fn new(kind: BodyKind, dim: usize, dpca_hidden: usize, rng: &mut impl Rng) -> Self {
        match kind {
            BodyKind::Mlp => Body::Identity,
            BodyKind::Dpca => Body::Dpca(Dpca::new(dim, dpca_hidden, rng)),
            BodyKind::Attention => Body::Attention(SelfAttention::new(dim, rng)),
        }
    }

    pub fn forward(&mut self, batch: usize, s: &[T]) -> Vec<T> {
        match self {
            Body::Identity => s.to_vec(),
            Body::Dpca(d) => d.forward(batch, s),
            Body::Attention(a) => a.forward(batch, s),
        }
    }

    pub fn backward(&mut self, d: &[T]) {
        match self {
            Body::Identity => {}
            Body::Dpca(x) => {
                x.backward(d);
            }
            Body::Attention(x) => {
                x.backward(d);
            }
        }
    }

    /// The DPCA gate g of the last forward pass, if this body has one.
    pub fn gate(&self) -> Option<&[T]> {
        match self {
            Body::Dpca(d) => Some(&d.gate),
            _ => None,
        }
    }
}

impl<T: Scalar> Params<T> for Body<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        match self {
            Body::Identity => {}
            Body::Dpca(d) => d.visit(&prefix.join("dpca."), f),
            Body::Attention(a) => a.visit(&prefix.join("attention."), f),
        }
    }
}
