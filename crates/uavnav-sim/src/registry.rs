//! Environments by name: `pendulum`, a built-in UAV scenario
//! (`simple-avoid`, `nh-center`), or a scenario `.toml` / scene `.json` file.
//! The one place that knows every kind of env.

use crate::env::{Env, EnvSpec};
pub use crate::env_options::EnvOptions;
use crate::pendulum::Pendulum;
use crate::scenario::{self, ScenarioConfig, ScenarioError};
use crate::uav_env::{uav_spec, EnvError, UavEnv};

/// Gymnasium's Pendulum-v1 (for validating the learners).
pub const PENDULUM: &str = "pendulum";

/// The names `make_envs` takes besides file paths.
pub fn names() -> Vec<&'static str> {
    let mut v = scenario::builtin_names();
    v.push(PENDULUM);
    v
}

/// Builds `n` environments of a scenario; UAV envs share one world.
pub fn make_envs(name: &str, options: &EnvOptions, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
    if name == PENDULUM {
        if *options != EnvOptions::default() {
            return Err(ScenarioError::Invalid {
                origin: "[env]".into(),
                field: "env".into(),
                value: toml::to_string(options).unwrap_or_default().trim().replace('\n', ", "),
                allowed: "no env options for pendulum (they are options of the UAV scenarios)".into(),
            });
        }
        return Ok((0..n).map(|_| Box::new(Pendulum::new()) as Box<dyn Env>).collect());
    }
    let cfg = scenario_config(name, options)?;
    if cfg.airsim.is_some() {
        return Err(ScenarioError::Invalid {
            origin: name.into(),
            field: "airsim".into(),
            value: "a server".into(),
            allowed: "no [airsim] table here: envs flown in AirSim are built by uavnav_rl::envs".into(),
        });
    }
    let first = UavEnv::new(&cfg)?;
    let world = first.world().clone();
    let mut out: Vec<Box<dyn Env>> = vec![Box::new(first)];
    for _ in 1..n {
        out.push(Box::new(UavEnv::with_world(&cfg, world.clone())?));
    }
    Ok(out)
}

/// A UAV scenario with the env options applied, validated: what its envs
/// are built from (the pendulum is not a scenario: use `make_envs`).
pub fn scenario_config(name: &str, options: &EnvOptions) -> Result<ScenarioConfig, EnvError> {
    let cfg = options.apply(ScenarioConfig::resolve(name)?);
    cfg.validate("[env] options")?;
    Ok(cfg)
}

/// The spec of a scenario's env without building its world (sizes for the
/// networks and the checkpoint estimate). The scenario file is read and
/// validated; the scene is not generated.
pub fn env_spec(name: &str) -> Result<EnvSpec, EnvError> {
    if name == PENDULUM {
        return Ok(Pendulum::new().spec().clone());
    }
    Ok(uav_spec(&ScenarioConfig::resolve(name)?))
}
