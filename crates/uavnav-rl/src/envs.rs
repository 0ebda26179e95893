//! Every env a run can use, by scenario name: our simulator's
//! (`uavnav_sim::registry`: the UAV scenarios and the pendulum) and, for a
//! scenario with an `[airsim]` table, the paper's task flown in a running
//! AirSim (`uavnav_airsim::airsim_env`). Everything that builds a run's envs
//! — the trainer, evaluation, transfer tests, replays, the Python package —
//! builds them here.

use uavnav_sim::env::Env;
use uavnav_sim::registry::{self, EnvOptions, PENDULUM};
use uavnav_sim::uav_env::EnvError;

/// Builds `n` environments of a scenario.
pub fn make_envs(name: &str, options: &EnvOptions, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
    if name != PENDULUM {
        let cfg = registry::scenario_config(name, options)?;
        if cfg.airsim.is_some() {
            let envs = uavnav_airsim::airsim_env::make_envs(&cfg, n)?;
            return Ok(envs.into_iter().map(|e| Box::new(e) as Box<dyn Env>).collect());
        }
    }
    registry::make_envs(name, options, n)
}
