//! The three learners. Each reads top to bottom as its paper does; the
//! replay buffer, the actor body and the reward schedule are chosen outside.

pub mod ddpg;
pub mod sac;
pub mod td3;

use serde::{Deserialize, Serialize};
use uavnav_nn::{Access, Name, Params, Scalar, Visitor};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AlgorithmKind {
    Sac,
    Td3,
    Ddpg,
}

/// What one gradient step reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UpdateStats {
    pub critic_loss: f64,
    /// `None` on TD3's delayed steps, where the actor is not updated.
    pub actor_loss: Option<f64>,
    pub alpha: Option<f64>,
    /// `y − min_i Q_i(s, a)` after the critic update (Eq. 49), for PER.
    pub td_error: Vec<f64>,
    /// The first weight tensor that became NaN or infinite in this update
    /// (`network.tensor`, value), if any.
    pub non_finite: Option<(String, f64)>,
}

/// Keeps the first non-finite tensor report, naming its network.
pub fn first_non_finite(acc: &mut Option<(String, f64)>, network: &str, found: Option<(String, f64)>) {
    if acc.is_none() {
        *acc = found.map(|(t, v)| (format!("{network}.{t}"), v));
    }
}

/// A single trainable scalar (SAC's log α).
#[derive(Clone, Debug, PartialEq)]
pub struct Scalar1<T: Scalar> {
    pub value: Vec<T>,
    pub grad: Vec<T>,
}

impl<T: Scalar> Scalar1<T> {
    pub fn new(v: T) -> Self {
        Scalar1 { value: vec![v], grad: vec![T::zero()] }
    }
}

impl<T: Scalar> Params<T> for Scalar1<T> {
    fn visit_with(&mut self, prefix: &Name, _access: Access, f: &mut Visitor<T>) {
        f(&prefix.join("log_ent_coef"), &mut self.value, &mut self.grad);
    }
}

/// `mean` in f64 for logs.
pub(crate) fn mean<T: Scalar>(v: &[T]) -> f64 {
    v.iter().map(|x| x.f64()).sum::<f64>() / v.len().max(1) as f64
}
