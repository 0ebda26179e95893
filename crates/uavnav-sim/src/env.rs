//! The `Env` interface the learners see: what one step reports, what an env
//! is (its spec), and what it saves to continue exactly (its snapshot).
//! The environments themselves are `UavEnv` (the paper's task) and
//! `Pendulum` (Gymnasium's, for validating the learners); `registry` builds
//! them by name.

use crate::render::Image;
pub use crate::snapshot::{EnvSnapshot, SnapshotError};
use crate::task::reward::RewardTerms;
pub use crate::task::termination::Outcome;
pub use crate::vehicle::quadrotor::BodyTelemetry;

/// Dimensions and bounds of an environment.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvSpec {
    pub name: String,
    pub obs_dim: usize,
    pub act_dim: usize,
    pub obs_low: Vec<f32>,
    pub obs_high: Vec<f32>,
    /// Actions are always in [−1, 1] per component (the tanh range, Eq. 36).
    pub act_low: Vec<f32>,
    pub act_high: Vec<f32>,
    pub max_steps: usize,
    pub obs_names: Vec<String>,
    /// With an image observation, its rows × columns: the state's first
    /// rows·cols numbers are a one-channel depth image, row by row, which a
    /// convolutional encoder reads (the rest goes past it).
    pub image: Option<[usize; 2]>,
    /// The return of a perfect straight flight, `R_goal + c_g·d_0`, that
    /// normalises evaluation returns (docs/architecture.md, "Metrics");
    /// `None` for tasks without such a scale, whose returns are left as they are.
    pub return_scale: Option<f64>,
}

impl EnvSpec {
    /// A return divided by the task's scale, where it has one.
    pub fn normalize(&self, ret: f64) -> f64 {
        self.return_scale.map_or(ret, |s| ret / s)
    }
}

/// What one step reports. The observation is read with [`Env::observation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    pub terms: RewardTerms,
    /// Ended by the MDP (success, collision, out of bounds): no bootstrap.
    pub terminated: bool,
    /// Cut by the step limit: the next state's value still counts.
    pub truncated: bool,
    pub outcome: Outcome,
}

/// A bad action is an error, never a silent fix.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ActionError {
    #[error("action has {got} components, the environment expects {expected}")]
    WrongLength { got: usize, expected: usize },
    #[error("action component {index} is {value}: actions must be finite (values outside [-1, 1] are clipped)")]
    NotFinite { index: usize, value: f32 },
    #[error("the episode has ended ({0}); call reset before stepping again")]
    EpisodeOver(&'static str),
    /// A remote simulator (AirSim) failed or went away.
    #[error("the simulator failed: {0}")]
    Simulator(String),
}

/// An action of `n` components (at most 3) checked and clipped to [−1, 1].
pub fn clip_action(action: &[f32], n: usize) -> Result<[f64; 3], ActionError> {
    if action.len() != n {
        return Err(ActionError::WrongLength { got: action.len(), expected: n });
    }
    let mut a = [0.0f64; 3];
    for (i, &x) in action.iter().enumerate() {
        if !x.is_finite() {
            return Err(ActionError::NotFinite { index: i, value: x });
        }
        a[i] = (x as f64).clamp(-1.0, 1.0);
    }
    Ok(a)
}

/// Where a vehicle is and what its sensor sees, for replays and trajectories.
/// Only environments with a vehicle have it (the pendulum has none).
#[derive(Clone, Debug, PartialEq)]
pub struct Telemetry {
    /// x, y, z in metres.
    pub position: [f64; 3],
    /// ψ in radians.
    pub yaw: f64,
    /// The band risks p_1..p_n of Eq. 7, unclipped.
    pub risks: Vec<f64>,
    /// The episode's start and goal, x, y, z in metres.
    pub start: [f64; 3],
    pub goal: [f64; 3],
    /// The velocity command in force: v_xy, v_z (m/s), ω (rad/s), as the
    /// state of Eq. 9/13 reads it.
    pub command: [f64; 3],
    /// A rigid-body vehicle's attitude and motors (`None` on the kinematic one).
    pub body: Option<BodyTelemetry>,
}

/// The camera's true per-pixel planar depth (metres, capped at the range),
/// row-major, row 0 at the top (`sensor::pixel`).
#[derive(Clone, Debug, PartialEq)]
pub struct DepthImage {
    pub width: usize,
    pub height: usize,
    pub depth: Vec<f64>,
}

/// A reinforcement-learning environment with reward terms kept apart.
///
/// Finite action components outside [−1, 1] are clipped to it; a wrong
/// length or a NaN/infinite component is an [`ActionError`].
pub trait Env: Send {
    fn spec(&self) -> &EnvSpec;
    /// Starts an episode. `Some(seed)` makes it a function of the seed alone;
    /// `None` continues the environment's own random stream.
    fn reset(&mut self, seed: Option<u64>) -> &[f32];
    fn step(&mut self, action: &[f32]) -> Result<Step, ActionError>;
    fn observation(&self) -> &[f32];
    /// The vehicle's pose and sensor reading, where the env has a vehicle.
    fn telemetry(&self) -> Option<Telemetry> {
        None
    }
    /// What the vehicle's camera sees now, exact, where the env has one.
    fn depth_image(&self) -> Option<DepthImage> {
        None
    }
    /// The map of the current episode (a fresh one per episode with
    /// `map.randomize`), where the env has one: what a replay draws.
    fn scene(&self) -> Option<&crate::scene::Scene> {
        None
    }
    fn snapshot(&self) -> EnvSnapshot;
    /// Continues from a [`Env::snapshot`] of an env built the same way.
    fn restore(&mut self, state: &EnvSnapshot) -> Result<(), SnapshotError>;
    /// A picture of the current state (`rgb_array` rendering).
    fn render(&self, width: usize, height: usize) -> Image;
}

/// Boxed envs are envs, so a `VecEnv` can hold any mix of them.
impl<E: Env + ?Sized> Env for Box<E> {
    fn spec(&self) -> &EnvSpec {
        (**self).spec()
    }
    fn reset(&mut self, seed: Option<u64>) -> &[f32] {
        (**self).reset(seed)
    }
    fn step(&mut self, action: &[f32]) -> Result<Step, ActionError> {
        (**self).step(action)
    }
    fn observation(&self) -> &[f32] {
        (**self).observation()
    }
    fn telemetry(&self) -> Option<Telemetry> {
        (**self).telemetry()
    }
    fn depth_image(&self) -> Option<DepthImage> {
        (**self).depth_image()
    }
    fn scene(&self) -> Option<&crate::scene::Scene> {
        (**self).scene()
    }
    fn snapshot(&self) -> EnvSnapshot {
        (**self).snapshot()
    }
    fn restore(&mut self, state: &EnvSnapshot) -> Result<(), SnapshotError> {
        (**self).restore(state)
    }
    fn render(&self, width: usize, height: usize) -> Image {
        (**self).render(width, height)
    }
}
