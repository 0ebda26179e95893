//! Flying a policy on the fixed test episodes (`uavnav eval`,
//! `uavnav.evaluate`): a trained run where it trained (written to the
//! run's `eval_episodes.jsonl`), a trained run elsewhere (another scenario
//! or other env options: `RUN_DIR/transfer/NAME/`), or a classical
//! controller. Every evaluation is all of its episodes or nothing: a stop
//! request returns `None` and writes nothing.

use crate::error::{AppError, Result};
use std::path::{Path, PathBuf};
use uavnav_envs::Backends;
use uavnav_rl::config::limits;
use uavnav_rl::run_dir::RunDir;
use uavnav_rl::transfer::{self, Target, TransferResult};
use uavnav_sim::rollout::{Summary, TEST_SEED_BASE};
use uavnav_sim::{heuristics, EnvFactory, Scenario, Stop};

/// A run flown on its own scenario's test episodes.
#[derive(Clone, Debug, PartialEq)]
pub struct Retested {
    pub method: String,
    pub seed: u64,
    pub scenario: String,
    /// Where the policy was read from (checkpoint or model file).
    pub source: String,
    pub summary: Summary,
}

fn seeds(episodes: usize) -> Result<impl Iterator<Item = u64>> {
    if episodes == 0 || episodes > limits::EPISODES {
        return Err(AppError::Invalid(format!(
            "--episodes = {episodes} is not allowed: expected a whole number in [1, {}]",
            limits::EPISODES
        )));
    }
    Ok((0..episodes as u64).map(|i| TEST_SEED_BASE + i))
}

/// The run's policy on `episodes` test episodes of its own scenario and
/// options, written to `RUN_DIR/eval_episodes.jsonl`.
pub fn retest(dir: &Path, episodes: usize, stop: &Stop) -> Result<Option<Retested>> {
    let seeds = seeds(episodes)?;
    let (run, mut agent, source) = uavnav_rl::trainer::load_policy(dir)?;
    let mut env = Backends.make(run.scenario(), 1)?.remove(0);
    let Some(flown) = uavnav_rl::evaluate::evaluate(&mut agent, env.as_mut(), seeds, true, stop)
        .map_err(|e| AppError::Failed(format!("{}: {e}", dir.display())))?
    else {
        return Ok(None);
    };
    RunDir::new(dir).write_eval_episodes(&flown.episodes)?;
    let cfg = run.config();
    Ok(Some(Retested {
        method: cfg.method.clone(),
        seed: cfg.seed,
        scenario: run.scenario().spec().name.clone(),
        source: source.to_string(),
        summary: Summary::of(&flown.episodes),
    }))
}

/// The run's policy flown elsewhere: `RUN_DIR/transfer/NAME/`.
pub fn transfer(dir: &Path, target: &Target, stop: &Stop) -> Result<Option<(PathBuf, TransferResult)>> {
    Ok(transfer::run(dir, target, &Backends, stop)?)
}

/// A classical controller (`straight`, `straight-high`, `apf`) on a
/// scenario's test episodes; nothing is written.
pub fn controller(name: &str, scenario: &str, episodes: usize, stop: &Stop) -> Result<Option<(String, Summary)>> {
    let seeds = seeds(episodes)?;
    let resolved = Scenario::resolve(scenario, &Default::default())?;
    let Some(cfg) = resolved.uav() else {
        return Err(AppError::Invalid(format!("--scenario {scenario}: the controllers fly the UAV scenarios")));
    };
    if let Some(why) = heuristics::unfit(name, cfg) {
        return Err(AppError::Invalid(format!("--policy {name} on {scenario}: {why}")));
    }
    let Some(mut policy) = heuristics::by_name(name, cfg) else {
        return Err(AppError::Invalid(format!(
            "--policy = {name}: unknown controller; allowed are {}",
            heuristics::NAMES.join(", ")
        )));
    };
    let mut env = Backends.make(&resolved, 1)?.remove(0);
    let flown = uavnav_sim::rollout::evaluate(env.as_mut(), policy.as_mut(), seeds, false, stop)
        .map_err(|e| AppError::Failed(e.to_string()))?;
    Ok(flown.map(|episodes| (resolved.spec().name.clone(), Summary::of(&episodes))))
}
