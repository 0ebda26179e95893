//! The navigation task of the paper's Section 3: its constants, the state
//! vector (`state`), the reward terms (`reward`) and the end of an episode
//! (`termination`). The environment in `env` puts them together.

pub mod reward;
pub mod score;
pub mod state;
pub mod termination;
pub mod variant;

use serde::{Deserialize, Serialize};
use variant::{is_default, RewardForm, StartYaw, SuccessDistance};

/// The longest episode a task may have, steps (recorded episodes keep
/// every step, so this bounds an evaluation's memory).
pub const MAX_EPISODE_STEPS: usize = 100_000;

/// 2D SimpleAvoid (altitude held, action `[v_xy, ω]`, Eq. 13, 18) or 3D
/// NH_center (action `[v_xy, v_z, ω]`, Eq. 9, 14).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    #[serde(rename = "2d")]
    TwoD,
    #[serde(rename = "3d")]
    ThreeD,
}

/// The task's constants (Table 1; defaults in `configs/scenarios/*.toml`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskConfig {
    pub mode: Mode,
    /// Control period Δt, seconds.
    pub dt: f64,
    /// Eq. 16 limits: v_xy ∈ [0, v_xy_max], v_z ∈ [−v_z_max, v_z_max], ω ∈ ±yaw_rate_max.
    pub v_xy_max: f64,
    pub v_z_max: f64,
    pub yaw_rate_max_deg: f64,
    /// Episode limit; reaching it truncates (the value is bootstrapped).
    pub max_steps: usize,
    /// ε_g: success when d_xy ≤ accept_radius.
    pub accept_radius: f64,
    /// Collision when the UAV centre is closer than this to any surface.
    pub crash_distance: f64,
    /// Δz is normalised as Δz / (2·dz_scale) + 1/2 in the state.
    pub dz_scale: f64,
    /// Design variants (`variant.rs`), the paper's reading by default.
    #[serde(default, skip_serializing_if = "is_default")]
    pub reward_form: RewardForm,
    #[serde(default, skip_serializing_if = "is_default")]
    pub success: SuccessDistance,
    #[serde(default, skip_serializing_if = "is_default")]
    pub start_yaw: StartYaw,
    pub reward: RewardConfig,
}

/// Reward constants of Eq. 20–24.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RewardConfig {
    /// c_g = c_g_total / d_0: a whole straight flight earns c_g_total.
    pub c_g_total: f64,
    pub c_o: f64,
    /// Per metre of |Δz|; unused in 2D.
    pub c_z: f64,
    /// c_ψ = c_psi_at_90deg / (π/2): the penalty at a 90° heading error.
    pub c_psi_at_90deg: f64,
    pub r_goal: f64,
    pub r_col: f64,
    pub r_out: f64,
}

impl TaskConfig {
    pub fn act_dim(&self) -> usize {
        match self.mode {
            Mode::TwoD => 2,
            Mode::ThreeD => 3,
        }
    }

    pub fn obs_dim(&self, bands: usize) -> usize {
        bands
            + match self.mode {
                Mode::TwoD => 3,
                Mode::ThreeD => 5,
            }
    }

    pub fn yaw_rate_max(&self) -> f64 {
        self.yaw_rate_max_deg.to_radians()
    }

    /// The first invalid field as `(field, value, what is allowed)`.
    pub fn invalid_field(&self) -> Option<(String, String, &'static str)> {
        let positive = [
            ("task.dt", self.dt),
            ("task.v_xy_max", self.v_xy_max),
            ("task.v_z_max", self.v_z_max),
            ("task.yaw_rate_max_deg", self.yaw_rate_max_deg),
            ("task.accept_radius", self.accept_radius),
            ("task.crash_distance", self.crash_distance),
            ("task.dz_scale", self.dz_scale),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Some((name.into(), v.to_string(), "a finite number > 0"));
            }
        }
        if self.max_steps == 0 || self.max_steps > MAX_EPISODE_STEPS {
            return Some(("task.max_steps".into(), self.max_steps.to_string(), "a whole number in [1, 100000]"));
        }
        let r = &self.reward;
        let non_negative = [
            ("task.reward.c_g_total", r.c_g_total),
            ("task.reward.c_o", r.c_o),
            ("task.reward.c_z", r.c_z),
            ("task.reward.c_psi_at_90deg", r.c_psi_at_90deg),
            ("task.reward.r_goal", r.r_goal),
            ("task.reward.r_col", r.r_col),
            ("task.reward.r_out", r.r_out),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Some((name.into(), v.to_string(), "a finite number >= 0 (penalties are stated as magnitudes)"));
            }
        }
        None
    }
}
