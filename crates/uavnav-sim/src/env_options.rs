//! Options of the environment, a run config's `[env]` section: each one
//! overrides the scenario's own setting of the same name, and each left out
//! keeps the scenario as it is (the paper's reading). Today the design
//! variants (`task::variant`, `sensor::CameraRows`); sensor and
//! actuation imperfections will join them here, each off by default.

use crate::scenario::ScenarioConfig;
use crate::sensor::CameraRows;
use crate::task::variant::{RewardForm, StartYaw, SuccessDistance};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvOptions {
    /// `paper` (Eq. 19–24) or `code_base` (the public code's reward).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reward_form: Option<RewardForm>,
    /// `horizontal` (Eq. 24's d_xy) or `3d`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub success: Option<SuccessDistance>,
    /// `fixed` (the scene's) or `uniform`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_yaw: Option<StartYaw>,
    /// `all` (the ground is seen) or `above_horizon`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera_rows: Option<CameraRows>,
}

impl EnvOptions {
    /// The scenario with these options in force.
    pub fn apply(&self, mut cfg: ScenarioConfig) -> ScenarioConfig {
        let task = &mut cfg.task;
        task.reward_form = self.reward_form.unwrap_or(task.reward_form);
        task.success = self.success.unwrap_or(task.success);
        task.start_yaw = self.start_yaw.unwrap_or(task.start_yaw);
        cfg.camera.rows = self.camera_rows.unwrap_or(cfg.camera.rows);
        cfg
    }
}
