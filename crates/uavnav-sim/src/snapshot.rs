//! What an env saves to continue exactly where it was (checkpoints): plain
//! data, one type per kind of env, and the enum the `Env` trait passes.

use crate::imperfection::perturber::PerturbState;
use crate::imperfection::Imperfections;
use crate::task::termination::Outcome;
use crate::vehicle::quadrotor::QuadrotorState;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Everything that changes while an episode runs, for checkpoints: with the
/// env's construction (scenario), enough to continue exactly where it was.
/// Serialised without a tag, as the fields of the inner snapshot, which is
/// how checkpoints before format version 1 wrote it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum EnvSnapshot {
    Uav(UavSnapshot),
    Pendulum(PendulumSnapshot),
}

/// A snapshot that does not belong to the env it is restored into.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("the saved environment state is a {saved} state, but this run's environment is a {env}")]
pub struct SnapshotError {
    pub saved: &'static str,
    pub env: &'static str,
}

impl EnvSnapshot {
    pub fn kind(&self) -> &'static str {
        match self {
            EnvSnapshot::Uav(_) => "UAV",
            EnvSnapshot::Pendulum(_) => "pendulum",
        }
    }
}

/// Everything that changes while a UAV episode runs: with the scenario
/// config, enough to continue the env exactly where it was (checkpoints).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UavSnapshot {
    pub rng: Xoshiro256PlusPlus,
    pub map_seed: Option<u64>,
    pub pos: [f64; 3],
    pub yaw: f64,
    pub cmd: [f64; 3],
    pub goal: [f64; 3],
    pub d0: f64,
    pub d_prev: f64,
    pub steps: usize,
    /// Episode time, s (it places moving obstacles); 0 in checkpoints made
    /// before they existed, whose scenes have none.
    #[serde(default)]
    pub time: f64,
    pub outcome: Outcome,
    /// Absent when no imperfection is on (and in checkpoints made before them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perturbations: Option<Box<PerturbState>>,
    /// With `randomize`: this episode's drawn settings and the draws' stream.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub randomized: Option<Box<Randomized>>,
    /// With `vehicle.kind = quadrotor`: its body, motors, controller,
    /// airframe factors and noise stream.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quadrotor: Option<Box<QuadrotorState>>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Randomized {
    pub rng: Xoshiro256PlusPlus,
    pub imperfections: Imperfections,
}

/// The pendulum's whole changing state (its checkpoint snapshot).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PendulumSnapshot {
    pub(crate) rng: Xoshiro256PlusPlus,
    pub(crate) th: f64,
    pub(crate) thdot: f64,
    pub(crate) steps: usize,
    pub(crate) done: bool,
}
