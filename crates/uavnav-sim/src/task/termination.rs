//! How an episode ends (Eq. 5, 24). Checked in this order after every step:
//! collision, leaving the workspace, reaching the goal, and the step limit.
//! The first three *terminate* (no bootstrap); the limit *truncates*.

use super::TaskConfig;
use serde::{Deserialize, Serialize};

/// The state of an episode after a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Running,
    Success,
    Collision,
    OutOfBounds,
    Timeout,
}

impl Outcome {
    pub fn terminated(self) -> bool {
        matches!(self, Outcome::Success | Outcome::Collision | Outcome::OutOfBounds)
    }
    pub fn truncated(self) -> bool {
        self == Outcome::Timeout
    }
    pub fn as_str(self) -> &'static str {
        match self {
            Outcome::Running => "running",
            Outcome::Success => "success",
            Outcome::Collision => "collision",
            Outcome::OutOfBounds => "out_of_bounds",
            Outcome::Timeout => "timeout",
        }
    }
}

/// Decides the outcome of a step and its terminal reward `r^term` (Eq. 24);
/// `d_goal` is the distance the task's success test measures (d_xy unless
/// the 3D variant).
pub fn judge(cfg: &TaskConfig, clearance: f64, in_workspace: bool, d_goal: f64, steps: usize) -> (Outcome, f64) {
    let r = &cfg.reward;
    if clearance < cfg.crash_distance {
        (Outcome::Collision, -r.r_col)
    } else if !in_workspace {
        (Outcome::OutOfBounds, -r.r_out)
    } else if d_goal <= cfg.accept_radius {
        (Outcome::Success, r.r_goal)
    } else if steps >= cfg.max_steps {
        (Outcome::Timeout, 0.0)
    } else {
        (Outcome::Running, 0.0)
    }
}
