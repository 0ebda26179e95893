//! `uavnav-sim`: the paper's navigation task (Section 3) as a fast,
//! deterministic simulator. Geometry, scenes, the depth-sector sensor, the
//! kinematics, the MDP, and the `Env` interface the learners use. No neural
//! network code lives here.

#![deny(clippy::unwrap_used)]

pub mod dynamics;
pub mod env;
pub mod env_options;
pub mod episode;
pub mod geometry;
pub mod heuristics;
pub mod imperfection;
pub mod pendulum;
pub mod registry;
pub mod remote;
pub mod render;
pub mod rollout;
pub mod scenario;
pub mod scene;
pub mod sensor;
pub mod snapshot;
pub mod start_goal;
pub mod stop;
pub mod task;
pub mod uav_env;
pub mod vec_env;
pub mod vehicle;
pub mod world;

pub use env::{ActionError, BodyTelemetry, DepthImage, Env, EnvSnapshot, EnvSpec, Outcome, Step, Telemetry};
pub use registry::{EnvFactory, Scenario, Simulator};
pub use scenario::{ScenarioConfig, ScenarioError};
pub use stop::Stop;
pub use task::reward::{RewardTerms, RewardWeights};
pub use world::World;

/// Serde helper: angles are degrees in files and radians in code.
pub(crate) mod degrees {
    use serde::{Deserialize, Deserializer, Serializer};
    pub fn serialize<S: Serializer>(rad: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_f64(rad.to_degrees())
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(f64::deserialize(d)?.to_radians())
    }
}
