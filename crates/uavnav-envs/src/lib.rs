//! `uavnav-envs`: every env a scenario names, whatever flies it — our
//! simulator (`uavnav_sim::Simulator`), or, for a scenario with an
//! `[airsim]` table, the paper's task in a running AirSim
//! (`uavnav_airsim::airsim_env`); for `vehicle = "betaflight"`, our
//! simulator flown by Betaflight's SITL (`uavnav_betaflight`). The learner, the studies and the Python
//! envs are handed [`Backends`] as their `EnvFactory` and know nothing of
//! which backend a scenario takes; a new backend joins here alone.

#![deny(clippy::unwrap_used)]

use uavnav_sim::uav_env::EnvError;
use uavnav_sim::vehicle::VehicleKind;
use uavnav_sim::{Env, EnvFactory, Scenario, Simulator};

/// Every backend: the one a resolved scenario names.
#[derive(Clone, Copy, Debug, Default)]
pub struct Backends;

impl EnvFactory for Backends {
    fn make(&self, scenario: &Scenario, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
        match scenario.uav() {
            Some(cfg) if cfg.airsim.is_some() => {
                let envs = uavnav_airsim::airsim_env::make_envs(cfg, n)?;
                Ok(envs.into_iter().map(|e| Box::new(e) as Box<dyn Env>).collect())
            }
            Some(cfg) if cfg.vehicle.kind == VehicleKind::Betaflight => {
                let envs = uavnav_betaflight::make_envs(cfg, n)?;
                Ok(envs.into_iter().map(|e| Box::new(e) as Box<dyn Env>).collect())
            }
            _ => Simulator.make(scenario, n),
        }
    }
}

/// `n` envs of scenario `source` with `options` over it, resolved once
/// (the Python envs, the benchmarks).
pub fn make(source: &str, options: &uavnav_sim::registry::EnvOptions, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
    Backends.make(&Scenario::resolve(source, options)?, n)
}
