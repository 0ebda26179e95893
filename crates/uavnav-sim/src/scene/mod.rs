//! A scene is what a map file holds: the workspace, the start pose, how goals
//! are drawn, and the obstacles. Generators for the paper's two scenarios
//! live beside it; `file` reads and writes the documented JSON format.

pub mod difficulty;
pub mod file;
pub mod nh_center;
pub mod poles;
pub mod simple_avoid;
pub mod traffic;

use crate::geometry::{Mover, Primitive};
use glam::{DVec2, DVec3};
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The box the UAV must stay in. Leaving it ends the episode (Eq. 24, R_out).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Workspace {
    pub x: [f64; 2],
    pub y: [f64; 2],
    pub z: [f64; 2],
}

impl Workspace {
    pub fn contains(&self, p: DVec3, check_z: bool) -> bool {
        let inside = |v: f64, r: [f64; 2]| v >= r[0] && v <= r[1];
        inside(p.x, self.x) && inside(p.y, self.y) && (!check_z || inside(p.z, self.z))
    }
    pub fn min_xy(&self) -> DVec2 {
        DVec2::new(self.x[0], self.y[0])
    }
    pub fn max_xy(&self) -> DVec2 {
        DVec2::new(self.x[1], self.y[1])
    }
}

/// How an episode's goal is drawn from its seed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum GoalSpec {
    /// On a circle of `radius` around the start, at a uniformly random bearing
    /// (simple-avoid: 50 m).
    Ring { radius: f64, altitude: f64 },
    /// On the boundary of the square `[-half, half]²` centred at the start, at
    /// a uniformly random bearing from the start (nh-center: 128 m).
    SquareBoundary { half: f64, altitude: f64 },
    /// Always the same point.
    Fixed { position: DVec3 },
}

impl GoalSpec {
    /// Draws a goal for an episode. `start` is the take-off point.
    pub fn sample(&self, start: DVec3, rng: &mut impl RngExt) -> DVec3 {
        match *self {
            GoalSpec::Ring { radius, altitude } => {
                let b: f64 = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                DVec3::new(start.x + radius * b.cos(), start.y + radius * b.sin(), altitude)
            }
            GoalSpec::SquareBoundary { half, altitude } => {
                let b: f64 = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                let (s, c) = b.sin_cos();
                // Scale the unit direction until it meets the square's boundary.
                let k = half / c.abs().max(s.abs());
                DVec3::new(start.x + k * c, start.y + k * s, altitude)
            }
            GoalSpec::Fixed { position } => position,
        }
    }
}

/// A complete map: everything that is fixed while an episode runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub name: String,
    pub workspace: Workspace,
    pub start: DVec3,
    /// Initial heading, stored in files in degrees.
    #[serde(rename = "start_yaw_deg", with = "crate::degrees", default)]
    pub start_yaw: f64,
    pub goal: GoalSpec,
    pub obstacles: Vec<Primitive>,
    /// Moving obstacles (`geometry::motion`); none in the paper's scenes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub movers: Vec<Mover>,
}

/// The longest side a workspace may have, in metres: a small UAV's task
/// (and it keeps the obstacle grid a few megabytes at most).
pub const MAX_WORKSPACE_SIDE: f64 = 10_000.0;

/// Why a scene cannot be flown.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SceneError {
    #[error("scene `{scene}`: {what}")]
    Invalid { scene: String, what: String },
}

impl Scene {
    fn invalid(&self, what: impl Into<String>) -> SceneError {
        SceneError::Invalid { scene: self.name.clone(), what: what.into() }
    }

    /// Checks what does not depend on the task: finite numbers, a proper
    /// workspace, valid solids, and a start inside the workspace. Clearance of
    /// the start and goals is checked by the world, which knows the crash
    /// distance.
    pub fn validate(&self) -> Result<(), SceneError> {
        let w = &self.workspace;
        for (axis, r) in [("x", w.x), ("y", w.y), ("z", w.z)] {
            if !(r[0].is_finite() && r[1].is_finite() && r[0] < r[1] && r[1] - r[0] <= MAX_WORKSPACE_SIDE) {
                return Err(self.invalid(format!(
                    "workspace.{axis} = [{}, {}]: needs two finite numbers with min < max, at most {MAX_WORKSPACE_SIDE} m apart",
                    r[0], r[1]
                )));
            }
        }
        if !(self.start.is_finite() && self.start_yaw.is_finite()) {
            return Err(self.invalid("start and start_yaw_deg must be finite"));
        }
        if !w.contains(self.start, true) {
            return Err(self.invalid(format!(
                "start {:?} is outside the workspace x {:?} y {:?} z {:?}",
                self.start.to_array(),
                w.x,
                w.y,
                w.z
            )));
        }
        if self.obstacles.is_empty() {
            return Err(self.invalid("the scene has no obstacles; a navigation task needs at least one"));
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            if let Some(why) = o.invalid_reason() {
                return Err(self.invalid(format!("obstacles[{i}]: {why}")));
            }
        }
        for (i, m) in self.movers.iter().enumerate() {
            if let Some(why) = m.invalid_reason() {
                return Err(self.invalid(format!("movers[{i}]: {why}")));
            }
        }
        let goal_ok = match self.goal {
            GoalSpec::Ring { radius, altitude } => radius.is_finite() && radius > 0.0 && altitude.is_finite(),
            GoalSpec::SquareBoundary { half, altitude } => half.is_finite() && half > 0.0 && altitude.is_finite(),
            GoalSpec::Fixed { position } => position.is_finite(),
        };
        if !goal_ok {
            return Err(self.invalid(format!("goal {:?}: distances must be finite and > 0", self.goal)));
        }
        Ok(())
    }
}
