//! A run's config with its scenario resolved, once: what a command builds
//! from the user's request, validates, and hands down to the trainer (and
//! a study to each of its jobs). Resolving reads files and checks every
//! field; it builds no env and opens no connection.

use super::error::ConfigError;
use super::run_config::RunConfig;
use uavnav_sim::Scenario;

#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedRun {
    config: RunConfig,
    scenario: Scenario,
}

impl ResolvedRun {
    /// `config` with the scenario it names resolved under its `[env]`.
    pub fn new(config: RunConfig) -> Result<Self, ConfigError> {
        let scenario =
            Scenario::resolve(&config.scenario, &config.env).map_err(|e| ConfigError::Scenario(e.to_string()))?;
        config.net_spec(scenario.spec())?;
        Ok(ResolvedRun { config, scenario })
    }

    /// `config` on a scenario resolved before (a study's arm, the same for
    /// each seed); refused unless it is the scenario the config names.
    pub fn with_scenario(config: RunConfig, scenario: Scenario) -> Result<Self, ConfigError> {
        if scenario.source() != config.scenario || *scenario.options() != config.env {
            return Err(ConfigError::Scenario(format!(
                "{} with its [env] is not the scenario resolved for this run ({})",
                config.scenario,
                scenario.source()
            )));
        }
        config.net_spec(scenario.spec())?;
        Ok(ResolvedRun { config, scenario })
    }

    pub fn config(&self) -> &RunConfig {
        &self.config
    }

    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    pub fn into_parts(self) -> (RunConfig, Scenario) {
        (self.config, self.scenario)
    }
}
