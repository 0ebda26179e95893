//! The reward of Eq. 19–24, kept as separate terms so that a schedule (the
//! paper's ARF, Eq. 37–39) can weight them outside the simulator.

use super::state::Relative;
use super::{Mode, RewardConfig};
use serde::{Deserialize, Serialize};

/// The unweighted terms of one step: `r^g, r^o, r^z, r^ψ, r^term`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RewardTerms {
    /// Eq. 20: `c_g (d_xy,t−1 − d_xy,t)`.
    pub goal: f64,
    /// Eq. 21: `−c_o max_k p_k`.
    pub obstacle: f64,
    /// Eq. 22: `−c_z |Δz|` (0 in 2D).
    pub altitude: f64,
    /// Eq. 23: `−c_ψ |Δψ|`.
    pub heading: f64,
    /// Eq. 24: `+R_goal`, `−R_col`, `−R_out` or 0. Never weighted. Envs
    /// without shaped terms (the pendulum) report their whole reward here.
    pub terminal: f64,
}

/// The weights λ_g, λ_o, λ_z, λ_ψ of Eq. 19.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RewardWeights {
    pub goal: f64,
    pub obstacle: f64,
    pub altitude: f64,
    pub heading: f64,
}

impl RewardWeights {
    /// All λ = 1: the fixed reward of the non-ARF methods and the reference
    /// under which every evaluation return is also reported.
    pub const REFERENCE: RewardWeights = RewardWeights { goal: 1.0, obstacle: 1.0, altitude: 1.0, heading: 1.0 };
}

impl Default for RewardWeights {
    fn default() -> Self {
        Self::REFERENCE
    }
}

impl RewardTerms {
    /// Eq. 19: `r = λ_g r^g + λ_o r^o + λ_z r^z + λ_ψ r^ψ + r^term`.
    pub fn total(&self, w: &RewardWeights) -> f64 {
        w.goal * self.goal
            + w.obstacle * self.obstacle
            + w.altitude * self.altitude
            + w.heading * self.heading
            + self.terminal
    }
}

/// The shaped terms (Eq. 20–23) of a step that moved from horizontal goal
/// distance `d_prev` to the state `rel`; the terminal term is set by the
/// termination check.
pub fn shaped_terms(
    cfg: &RewardConfig,
    mode: Mode,
    d0: f64,
    d_prev: f64,
    rel: &Relative,
    max_risk: f64,
) -> RewardTerms {
    let c_g = cfg.c_g_total / d0;
    let c_psi = cfg.c_psi_at_90deg / std::f64::consts::FRAC_PI_2;
    RewardTerms {
        goal: c_g * (d_prev - rel.d_xy),
        obstacle: -cfg.c_o * max_risk,
        altitude: match mode {
            Mode::TwoD => 0.0,
            Mode::ThreeD => -cfg.c_z * rel.dz.abs(),
        },
        heading: -c_psi * rel.dpsi.abs(),
        terminal: 0.0,
    }
}
