//! A trained policy flown somewhere else: another scenario or scene file,
//! or its own with other env options (imperfections, design variants), on
//! the fixed test episodes. The results go under the run's `transfer/NAME/`
//! and never over the run's own:
//!
//! ```text
//! RUN_DIR/transfer/NAME/transfer.json        the TransferResult (where, what, the summary)
//!                       test_episodes.jsonl  the episodes, with trajectories
//! ```

use crate::config::{env_options_with, RunConfig};
use crate::envs::make_envs;
use crate::evaluate;
use crate::file_error::{err, FileError};
use crate::jsonl;
use crate::records::canonical_pretty;
use crate::trainer::{load_policy, TrainError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use uavnav_sim::registry::{env_spec, EnvOptions};
use uavnav_sim::rollout::{self, Episode, Summary, TEST_SEED_BASE};
use uavnav_sim::scene::file::write_atomic;
use uavnav_sim::{heuristics, ScenarioConfig};

pub const DIR: &str = "transfer";
pub const RESULT: &str = "transfer.json";
pub const EPISODES: &str = "test_episodes.jsonl";
/// The version of `transfer.json`'s layout.
pub const FORMAT_VERSION: u32 = 1;

#[derive(Debug, thiserror::Error)]
pub enum TransferError {
    #[error(transparent)]
    Train(#[from] TrainError),
    #[error(transparent)]
    File(#[from] FileError),
    #[error("{0}")]
    Invalid(String),
}

/// Where to fly the policy: `scenario` (the run's own when `None`) and
/// `env.KEY=VALUE` settings over the run's own env options.
#[derive(Clone, Debug, Default)]
pub struct Target {
    pub scenario: Option<String>,
    pub set: Vec<String>,
    /// The results' directory name; made from the target when `None`.
    pub name: Option<String>,
    pub episodes: usize,
}

/// `transfer.json`: what was flown where, and how it went.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransferResult {
    pub format_version: u32,
    pub method: String,
    /// The run's seed.
    pub seed: u64,
    /// The scenario the policy was trained on, and the one flown here.
    pub trained_on: String,
    pub scenario: String,
    /// The env options in force (the run's, with the target's over them).
    pub env: EnvOptions,
    /// The first and last test-episode seed.
    pub seeds: [u64; 2],
    pub summary: Summary,
}

impl Target {
    /// The scenario and env options this target flies in, from the run's.
    fn resolve(&self, cfg: &RunConfig) -> Result<(String, EnvOptions), TransferError> {
        let scenario = self.scenario.clone().unwrap_or_else(|| cfg.scenario.clone());
        let env = env_options_with(&cfg.env, &self.set).map_err(|e| TransferError::Invalid(e.to_string()))?;
        Ok((scenario, env))
    }

    /// The directory name: `--name`, or the scenario and settings.
    fn dir_name(&self, scenario: &str) -> Result<String, TransferError> {
        let name = match &self.name {
            Some(n) => n.clone(),
            None => {
                let stem =
                    Path::new(scenario).file_stem().map_or(scenario.into(), |s| s.to_string_lossy().into_owned());
                let sets = self.set.iter().map(|s| s.trim_start_matches("env.").replace([' ', '[', ']', '"'], ""));
                std::iter::once(stem).chain(sets).collect::<Vec<_>>().join(",")
            }
        };
        let ok = |c: char| c.is_ascii_alphanumeric() || "._,=+-@".contains(c);
        if name.is_empty() || name.starts_with('.') || !name.chars().all(ok) {
            return Err(TransferError::Invalid(format!(
                "--name {name:?}: expected letters, digits and . _ , = + - @ (not starting with a dot)"
            )));
        }
        Ok(name)
    }
}

/// Flies the run's policy on the target's test episodes and writes the
/// results under `RUN_DIR/transfer/NAME/`; returns that directory and the
/// result. A scenario whose observation or action does not match the
/// policy's is refused before anything is written.
pub fn run(dir: &Path, target: &Target) -> Result<(PathBuf, TransferResult), TransferError> {
    if target.episodes == 0 {
        return Err(TransferError::Invalid("--episodes = 0 is not allowed: expected a whole number >= 1".into()));
    }
    let (cfg, mut agent, _) = load_policy(dir)?;
    let (scenario, env_options) = target.resolve(&cfg)?;
    let (own, there) =
        (env_spec(&cfg.scenario).map_err(TrainError::from)?, env_spec(&scenario).map_err(TrainError::from)?);
    if (own.obs_dim, own.act_dim) != (there.obs_dim, there.act_dim) || own.obs_names != there.obs_names {
        return Err(TransferError::Invalid(format!(
            "--scenario {scenario}: its observation ({} values: {}) and action ({}) are not the policy's ({} values: {}; action {}), trained on {}",
            there.obs_dim,
            there.obs_names.join(", "),
            there.act_dim,
            own.obs_dim,
            own.obs_names.join(", "),
            own.act_dim,
            cfg.scenario
        )));
    }
    let name = target.dir_name(&scenario)?;
    let mut env = make_envs(&scenario, &env_options, 1).map_err(TrainError::from)?.remove(0);
    let seeds = (0..target.episodes as u64).map(|i| TEST_SEED_BASE + i);
    let run = evaluate::evaluate(&mut agent, env.as_mut(), seeds, true)
        .map_err(|e| TransferError::Invalid(format!("{}: {e}", dir.display())))?;
    let result = TransferResult {
        format_version: FORMAT_VERSION,
        method: cfg.method.clone(),
        seed: cfg.seed,
        trained_on: cfg.scenario.clone(),
        scenario,
        env: env_options,
        seeds: [TEST_SEED_BASE, TEST_SEED_BASE + target.episodes as u64 - 1],
        summary: Summary::of(&run.episodes),
    };
    let out = dir.join(DIR).join(&name);
    write(&out, &result, &run.episodes)?;
    Ok((out, result))
}

/// A classical controller (`uavnav_sim::heuristics`) flown as [`run`] flies
/// a policy: on the target's scenario (`scenario` when it names none) with
/// its settings over `env`, written into `out` (`transfer.json`, `method`
/// the controller's name, seed 0, `trained_on` "-": nothing was trained).
pub fn run_controller(
    controller: &str,
    scenario: &str,
    env: &EnvOptions,
    target: &Target,
    out: &Path,
) -> Result<TransferResult, TransferError> {
    if target.episodes == 0 {
        return Err(TransferError::Invalid("--episodes = 0 is not allowed: expected a whole number >= 1".into()));
    }
    let scenario = target.scenario.clone().unwrap_or_else(|| scenario.to_string());
    let env_options = env_options_with(env, &target.set).map_err(|e| TransferError::Invalid(e.to_string()))?;
    let cfg = env_options.apply(ScenarioConfig::resolve(&scenario).map_err(TrainError::from)?);
    let Some(mut policy) = heuristics::by_name(controller, &cfg) else {
        return Err(TransferError::Invalid(format!(
            "controller {controller:?} is unknown: allowed are {}",
            heuristics::NAMES.join(", ")
        )));
    };
    let mut env = make_envs(&scenario, &env_options, 1).map_err(TrainError::from)?.remove(0);
    let seeds = (0..target.episodes as u64).map(|i| TEST_SEED_BASE + i);
    let episodes = rollout::evaluate(env.as_mut(), policy.as_mut(), seeds, true)
        .map_err(|e| TransferError::Invalid(format!("{controller} on {scenario}: {e}")))?;
    let result = TransferResult {
        format_version: FORMAT_VERSION,
        method: controller.to_string(),
        seed: 0,
        trained_on: "-".into(),
        scenario,
        env: env_options,
        seeds: [TEST_SEED_BASE, TEST_SEED_BASE + target.episodes as u64 - 1],
        summary: Summary::of(&episodes),
    };
    write(out, &result, &episodes)?;
    Ok(result)
}

/// The episodes first and the result last, each atomically: a
/// `transfer.json` is there only with its episodes.
fn write(out: &Path, result: &TransferResult, episodes: &[Episode]) -> Result<(), FileError> {
    std::fs::create_dir_all(out).map_err(|e| err(out, format!("cannot create: {e}")))?;
    let path = out.join(EPISODES);
    write_atomic(&path, jsonl::lines(episodes).as_bytes()).map_err(|e| err(&path, format!("cannot write: {e}")))?;
    let path = out.join(RESULT);
    write_atomic(&path, canonical_pretty(result).as_bytes()).map_err(|e| err(&path, format!("cannot write: {e}")))
}

impl TransferResult {
    pub fn read(path: &Path) -> Result<Self, FileError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        let r: TransferResult = serde_json::from_str(&text).map_err(|e| err(path, format!("damaged: {e}")))?;
        if r.format_version != FORMAT_VERSION {
            return Err(err(
                path,
                format!("format version {} is not {FORMAT_VERSION}, which this build reads", r.format_version),
            ));
        }
        Ok(r)
    }
}
