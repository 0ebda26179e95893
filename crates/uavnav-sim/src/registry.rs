//! Scenarios by name, resolved once into a [`Scenario`]: `pendulum`, a
//! built-in UAV scenario (`simple-avoid`, `nh-center`, ...), or a scenario
//! `.toml` / scene `.json` file, with a run's env options in force and every
//! field validated. Resolving reads files; it never builds an env or opens
//! a connection. A command resolves its scenario once and hands the value
//! down; an [`EnvFactory`] turns it into envs: [`Simulator`] builds ours,
//! and `uavnav-envs` every backend's (a running AirSim, ...).

use crate::env::{Env, EnvSpec};
pub use crate::env_options::EnvOptions;
use crate::pendulum::Pendulum;
use crate::scenario::{self, ScenarioConfig, ScenarioError};
use crate::start_goal::check_world;
use crate::uav_env::{uav_spec, EnvError, UavEnv};
use crate::world::World;

/// Gymnasium's Pendulum-v1 (for validating the learners).
pub const PENDULUM: &str = "pendulum";

/// The names `Scenario::resolve` takes besides file paths.
pub fn names() -> Vec<&'static str> {
    let mut v = scenario::builtin_names();
    v.push(PENDULUM);
    v
}

/// A scenario as a command resolved it: what the run names it by, the env
/// options in force, and the task they make, with its spec.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    source: String,
    options: EnvOptions,
    task: Task,
    spec: EnvSpec,
}

#[derive(Clone, Debug, PartialEq)]
enum Task {
    Pendulum,
    /// The scenario with the options applied.
    Uav(Box<ScenarioConfig>),
}

impl Scenario {
    /// `source` (a name or a file) with `options` over it, every field
    /// checked; a scene file is read and its start and goals checked too.
    pub fn resolve(source: &str, options: &EnvOptions) -> Result<Self, EnvError> {
        if source == PENDULUM {
            if *options != EnvOptions::default() {
                return Err(ScenarioError::Invalid {
                    origin: "[env]".into(),
                    field: "env".into(),
                    value: toml::to_string(options).unwrap_or_default().trim().replace('\n', ", "),
                    allowed: "no env options for pendulum (they are options of the UAV scenarios)".into(),
                });
            }
            let spec = Pendulum::new().spec().clone();
            return Ok(Scenario { source: source.into(), options: options.clone(), task: Task::Pendulum, spec });
        }
        let cfg = options.apply(ScenarioConfig::resolve(source)?);
        cfg.validate("[env] options")?;
        if cfg.map.file.is_some() {
            check_world(&cfg, &World::new(cfg.scene(cfg.map.seed)?))?;
        }
        let spec = uav_spec(&cfg);
        Ok(Scenario { source: source.into(), options: options.clone(), task: Task::Uav(Box::new(cfg)), spec })
    }

    /// The name or path the scenario was resolved from (a run config's `scenario`).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The env options in force (a run config's `[env]`).
    pub fn options(&self) -> &EnvOptions {
        &self.options
    }

    /// The spec of its envs, known without building one.
    pub fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    /// The UAV task with the options applied; `None` for the pendulum.
    pub fn uav(&self) -> Option<&ScenarioConfig> {
        match &self.task {
            Task::Uav(cfg) => Some(cfg),
            Task::Pendulum => None,
        }
    }
}

/// Builds `n` envs of a resolved scenario (a run's training and evaluation
/// envs, a vector env's). The learner is handed one and knows nothing else
/// of where its envs come from.
pub trait EnvFactory: Sync {
    fn make(&self, scenario: &Scenario, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError>;
}

/// Our simulator: the UAV scenarios (their envs share one world) and the
/// pendulum. A scenario flown elsewhere (an `[airsim]` table) is refused;
/// `uavnav-envs` builds those.
#[derive(Clone, Copy, Debug, Default)]
pub struct Simulator;

impl EnvFactory for Simulator {
    fn make(&self, scenario: &Scenario, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
        let Some(cfg) = scenario.uav() else {
            return Ok((0..n).map(|_| Box::new(Pendulum::new()) as Box<dyn Env>).collect());
        };
        if cfg.airsim.is_some() {
            return Err(ScenarioError::Invalid {
                origin: scenario.source.clone(),
                field: "airsim".into(),
                value: "a server".into(),
                allowed: "no [airsim] table in our simulator (uavnav-envs builds envs flown in AirSim)".into(),
            });
        }
        let first = UavEnv::new(cfg)?;
        let world = first.world().clone();
        let mut out: Vec<Box<dyn Env>> = vec![Box::new(first)];
        for _ in 1..n {
            out.push(Box::new(UavEnv::with_world(cfg, world.clone())?));
        }
        Ok(out)
    }
}
