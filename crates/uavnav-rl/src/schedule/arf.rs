//! Adaptive reward feedback (Eq. 37–39): `ρ = min(n/N_train, 1)` and
//! `λ_i(ρ) = λ_i⁰ + k_i ρ`, with k_g < 0 and k_o, k_z, k_ψ > 0: first reach the
//! goal, later fly safely and steadily. Without ARF every λ is 1; the
//! `arf-final-sac` control holds λ at ARF's final values from the start, so
//! that the schedule is separated from the reweighting.

use serde::{Deserialize, Serialize};
use uavnav_sim::RewardWeights;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RewardSchedule {
    Fixed,
    Arf {
        lambda0: RewardWeights,
        k: RewardWeights,
    },
    /// The same weights all through training.
    Constant {
        weights: RewardWeights,
    },
}

/// Eq. 37.
pub fn progress(step: u64, total: u64) -> f64 {
    (step as f64 / total.max(1) as f64).min(1.0)
}

impl RewardSchedule {
    /// Eq. 38 at progress ρ.
    pub fn weights(&self, rho: f64) -> RewardWeights {
        match self {
            RewardSchedule::Fixed => RewardWeights::REFERENCE,
            RewardSchedule::Constant { weights } => *weights,
            RewardSchedule::Arf { lambda0: l, k } => RewardWeights {
                goal: l.goal + k.goal * rho,
                obstacle: l.obstacle + k.obstacle * rho,
                altitude: l.altitude + k.altitude * rho,
                heading: l.heading + k.heading * rho,
            },
        }
    }

    /// Why these coefficients break the paper's sign rule, if they do.
    pub fn invalid_reason(&self) -> Option<String> {
        match self {
            RewardSchedule::Fixed => None,
            RewardSchedule::Constant { weights: w } => {
                let all = [w.goal, w.obstacle, w.altitude, w.heading];
                all.iter().any(|x| !x.is_finite()).then(|| "reward weights must be finite".into())
            }
            RewardSchedule::Arf { lambda0, k } => {
                let all = [
                    lambda0.goal,
                    lambda0.obstacle,
                    lambda0.altitude,
                    lambda0.heading,
                    k.goal,
                    k.obstacle,
                    k.altitude,
                    k.heading,
                ];
                if all.iter().any(|x| !x.is_finite()) {
                    return Some("ARF coefficients must be finite".into());
                }
                if k.goal >= 0.0 || k.obstacle <= 0.0 || k.altitude <= 0.0 || k.heading <= 0.0 {
                    return Some(format!(
                        "ARF needs k_g < 0 and k_o, k_z, k_psi > 0 (Eq. 38), got k = ({}, {}, {}, {})",
                        k.goal, k.obstacle, k.altitude, k.heading
                    ));
                }
                None
            }
        }
    }
}
