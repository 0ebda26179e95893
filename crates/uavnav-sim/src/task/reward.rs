//! The reward of Eq. 19–24, kept as separate terms so that a schedule (the
//! paper's ARF, Eq. 37–39) can weight them outside the simulator; and the
//! design variant that pays the reward as the paper's code base computes it.

use super::state::Relative;
use super::{Mode, RewardConfig, TaskConfig};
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

/// The code base's constants (heleidsn's `compute_reward_final`, as read
/// from its code): the obstacle penalty fades out over 5 m beyond the crash
/// distance; altitude costs 0.01 per metre above the goal plus 0.1·(Δz/5)²;
/// the cross-track cost saturates at 10 m; the action costs weigh 0.1.
const CB_OBSTACLE_FADE: f64 = 5.0;
const CB_ABOVE_PER_M: f64 = 0.01;
const CB_DZ_SQUARED: f64 = 0.1;
const CB_CROSS_TRACK: f64 = 0.1;
const CB_CROSS_TRACK_SATURATES: f64 = 10.0;
const CB_ACTION: f64 = 0.1;

/// What the code base's reward reads beyond the paper's: the smallest depth
/// over the whole image, the horizontal distance from the start–goal line,
/// and the commanded v_z and ω.
#[derive(Clone, Copy, Debug)]
pub struct CodeBaseInputs {
    pub min_depth: f64,
    pub cross_track: f64,
    pub v_z: f64,
    pub omega: f64,
}

/// The shaped terms of a non-terminal step as the code base computes them,
/// in the paper's four slots so that λ weights them alike:
/// - goal: `c_g (d_xy,t−1 − d_xy,t)`, as Eq. 20;
/// - obstacle: `−c_o (1 − clip((d_min − d_crash)/5, 0, 1))` on the whole
///   image's minimum depth, so zero beyond d_crash + 5 m;
/// - altitude: `−0.01 max(Δz, 0) − 0.1 (Δz/5)²` (0 in 2D);
/// - heading slot: the code base's course and control costs,
///   `−0.1 clip(cross-track/10, 0, 1) − 0.1 ((v_z/v_z,max)² + |ω|/ω_max)`.
///
/// The code base pays a terminal step its terminal reward only; the env
/// zeroes these terms there.
pub fn code_base_terms(task: &TaskConfig, d0: f64, d_prev: f64, rel: &Relative, x: &CodeBaseInputs) -> RewardTerms {
    let cfg = &task.reward;
    let near = 1.0 - ((x.min_depth - task.crash_distance) / CB_OBSTACLE_FADE).clamp(0.0, 1.0);
    let altitude = match task.mode {
        Mode::TwoD => 0.0,
        Mode::ThreeD => -CB_ABOVE_PER_M * rel.dz.max(0.0) - CB_DZ_SQUARED * (rel.dz / task.dz_scale).powi(2),
    };
    let course = CB_CROSS_TRACK * (x.cross_track / CB_CROSS_TRACK_SATURATES).clamp(0.0, 1.0);
    let control = CB_ACTION * ((x.v_z / task.v_z_max).powi(2) + x.omega.abs() / task.yaw_rate_max());
    RewardTerms {
        goal: cfg.c_g_total / d0 * (d_prev - rel.d_xy),
        obstacle: -cfg.c_o * near,
        altitude,
        heading: -(course + control),
        terminal: 0.0,
    }
}
