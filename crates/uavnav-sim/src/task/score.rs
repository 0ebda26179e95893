//! One step's reward terms and outcome from what the step measured after
//! the move: the reward of Eq. 19–24 (or the code base's form) and the
//! termination rules. Our simulator (`UavEnv`) and a remote one
//! (`uavnav-airsim`'s env) score a step the same way.

use crate::task::reward::{code_base_terms, shaped_terms, CodeBaseInputs, RewardTerms};
use crate::task::state::Relative;
use crate::task::termination::{judge, Outcome};
use crate::task::variant::{RewardForm, SuccessDistance};
use crate::task::TaskConfig;
use glam::DVec3;

/// What a step measured, at the true pose after the move.
#[derive(Clone, Copy, Debug)]
pub struct Measured {
    /// The pose relative to the goal.
    pub rel: Relative,
    /// The largest band risk p_i (Eq. 7).
    pub max_risk: f64,
    /// Horizontal distance from the start–goal line (the code base's reward).
    pub cross_track: f64,
    /// The rates flown, v_z (m/s) and ω (rad/s) (the code base's reward).
    pub v_z: f64,
    pub omega: f64,
    /// Distance to the nearest surface over the step (the crash test).
    pub clearance: f64,
    /// Inside the workspace.
    pub inside: bool,
}

/// The step's reward terms (with `terminal` = r^term of Eq. 24) and outcome.
/// `range` is the camera's; `d0`, `d_prev` the episode's first and last
/// horizontal goal distances; `steps` counts this step.
pub fn score(
    task: &TaskConfig,
    range: f64,
    d0: f64,
    d_prev: f64,
    m: &Measured,
    steps: usize,
) -> (RewardTerms, Outcome) {
    let rel = &m.rel;
    let mut terms = match task.reward_form {
        RewardForm::Paper => shaped_terms(&task.reward, task.mode, d0, d_prev, rel, m.max_risk),
        RewardForm::CodeBase => {
            let inputs = CodeBaseInputs {
                min_depth: range * (1.0 - m.max_risk),
                cross_track: m.cross_track,
                v_z: m.v_z,
                omega: m.omega,
            };
            code_base_terms(task, d0, d_prev, rel, &inputs)
        }
    };
    let d_goal = match task.success {
        SuccessDistance::Horizontal => rel.d_xy,
        SuccessDistance::ThreeD => rel.d_xy.hypot(rel.dz),
    };
    let (outcome, r_term) = judge(task, m.clearance, m.inside, d_goal, steps);
    if task.reward_form == RewardForm::CodeBase && outcome.terminated() {
        terms = RewardTerms::default();
    }
    terms.terminal = r_term;
    (terms, outcome)
}

/// Horizontal distance from `pos` to the line through `start` and `goal`.
pub fn cross_track(start: DVec3, goal: DVec3, pos: DVec3) -> f64 {
    let (a, d) = (start.truncate(), (goal - start).truncate());
    let len = d.length();
    if len < 1e-12 {
        return (pos.truncate() - a).length();
    }
    d.perp_dot(pos.truncate() - a).abs() / len
}
