//! A trained policy flown somewhere else: another scenario or scene file,
//! or its own with other env options (imperfections, design variants), on
//! the fixed test episodes. The results go under the run's `transfer/NAME/`
//! and never over the run's own:
//!
//! ```text
//! RUN_DIR/transfer/NAME/transfer.json        the TransferResult (where, what, the summary)
//!                       test_episodes.jsonl  the episodes, with trajectories
//!                       episodes.partial.jsonl  while flying: the episodes so far
//! ```
//!
//! A flight stopped part-way resumes at its next episode (`flight_journal.rs`).

use crate::config::env_options_with;
use crate::evaluate;
use crate::file_error::{err, FileError};
use crate::flight_journal::{self, Flown, Journal};
use crate::jsonl;
use crate::records::canonical_pretty;
use crate::trainer::{load_policy, TrainError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::rollout::{self, Episode, Summary, TEST_SEED_BASE};
use uavnav_sim::scene::file::write_atomic;
use uavnav_sim::{heuristics, EnvFactory, Scenario, Stop};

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
    /// The scenario this target flies in (the run's own, `own`, when it
    /// names none) with its settings over `options`, resolved once.
    fn resolve(&self, own: &str, options: &EnvOptions) -> Result<Scenario, TransferError> {
        if self.episodes == 0 || self.episodes > crate::config::limits::EPISODES {
            return Err(TransferError::Invalid(format!(
                "--episodes = {} is not allowed: expected a whole number in [1, {}]",
                self.episodes,
                crate::config::limits::EPISODES
            )));
        }
        let scenario = self.scenario.as_deref().unwrap_or(own);
        let env = env_options_with(options, &self.set).map_err(|e| TransferError::Invalid(e.to_string()))?;
        Scenario::resolve(scenario, &env).map_err(|e| TransferError::Invalid(e.to_string()))
    }

    /// The directory name: `--name`, or the scenario and settings.
    fn dir_name(&self, scenario: &str) -> Result<String, TransferError> {
        let name = match &self.name {
            Some(n) => n.clone(),
            None => {
                let stem =
                    Path::new(scenario).file_stem().map_or(scenario.into(), |s| s.to_string_lossy().into_owned());
                let sets =
                    self.set.iter().map(|s| s.trim_start_matches("env.").replace([' ', '[', ']', '{', '}', '"'], ""));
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
/// result, or `None` if `stop` was requested first (the episodes ended so
/// far stay in its journal: the next call resumes after them). A
/// scenario whose observation or action does not match the policy's is
/// refused before anything is flown or written.
pub fn run(
    dir: &Path,
    target: &Target,
    envs: &dyn EnvFactory,
    stop: &Stop,
) -> Result<Option<(PathBuf, TransferResult)>, TransferError> {
    let (trained, mut agent, _) = load_policy(dir)?;
    let cfg = trained.config();
    let there = target.resolve(&cfg.scenario, &cfg.env)?;
    let (own, spec) = (trained.scenario().spec(), there.spec());
    if (own.obs_dim, own.act_dim) != (spec.obs_dim, spec.act_dim) || own.obs_names != spec.obs_names {
        return Err(TransferError::Invalid(format!(
            "--scenario {}: its observation ({} values: {}) and action ({}) are not the policy's ({} values: {}; action {}), trained on {}",
            there.source(),
            spec.obs_dim,
            spec.obs_names.join(", "),
            spec.act_dim,
            own.obs_dim,
            own.obs_names.join(", "),
            own.act_dim,
            cfg.scenario
        )));
    }
    let name = target.dir_name(there.source())?;
    let mut env = envs.make(&there, 1).map_err(TrainError::from)?.remove(0);
    let out = dir.join(DIR).join(&name);
    let done = |e: &[Episode]| result(cfg.method.clone(), cfg.seed, cfg.scenario.clone(), &there, e);
    let result = fly(&out, flown(&cfg.method, cfg.seed, &there), target.episodes, stop, done, |seed| {
        let e = evaluate::evaluate(&mut agent, env.as_mut(), [seed], true, stop)
            .map_err(|e| TransferError::Invalid(format!("{}: {e}", dir.display())))?;
        Ok(e.map(|e| e.episodes))
    })?;
    Ok(result.map(|r| (out, r)))
}

/// A classical controller (`uavnav_sim::heuristics`) flown as [`run`] flies
/// a policy: on the target's scenario (`scenario` when it names none) with
/// its settings over `env`, written into `out` (`transfer.json`, `method`
/// the controller's name, seed 0, `trained_on` "-": nothing was trained);
/// `None` if `stop` was requested first (resumed as [`run`] is).
pub fn run_controller(
    controller: &str,
    scenario: &str,
    env: &EnvOptions,
    target: &Target,
    out: &Path,
    envs: &dyn EnvFactory,
    stop: &Stop,
) -> Result<Option<TransferResult>, TransferError> {
    let there = target.resolve(scenario, env)?;
    let Some(cfg) = there.uav() else {
        return Err(TransferError::Invalid(format!(
            "controller {controller:?} flies the UAV scenarios, not {scenario}"
        )));
    };
    if let Some(why) = heuristics::unfit(controller, cfg) {
        return Err(TransferError::Invalid(format!("controller {controller:?} on {scenario}: {why}")));
    }
    let Some(mut policy) = heuristics::by_name(controller, cfg) else {
        return Err(TransferError::Invalid(format!(
            "controller {controller:?} is unknown: allowed are {}",
            heuristics::NAMES.join(", ")
        )));
    };
    let mut env = envs.make(&there, 1).map_err(TrainError::from)?.remove(0);
    let done = |e: &[Episode]| result(controller.to_string(), 0, "-".into(), &there, e);
    fly(out, flown(controller, 0, &there), target.episodes, stop, done, |seed| {
        rollout::evaluate(env.as_mut(), policy.as_mut(), [seed], true, stop)
            .map_err(|e| TransferError::Invalid(format!("{controller} on {}: {e}", there.source())))
    })
}

fn flown(method: &str, seed: u64, there: &Scenario) -> Flown {
    Flown {
        format_version: flight_journal::FORMAT_VERSION,
        method: method.to_string(),
        seed,
        scenario: there.source().to_string(),
        env: there.options().clone(),
    }
}

/// The test episodes `0..n` into `out`: those its journal holds, then each
/// of the others flown by `one(seed)` (`None`: stopped) and journaled as
/// it ends; at the end the episodes and `done(episodes)` are written, then
/// the journal removed.
fn fly(
    out: &Path,
    flown: Flown,
    n: usize,
    stop: &Stop,
    done: impl FnOnce(&[Episode]) -> TransferResult,
    mut one: impl FnMut(u64) -> Result<Option<Vec<Episode>>, TransferError>,
) -> Result<Option<TransferResult>, TransferError> {
    let mut journal = Journal::open(out, &flown)?;
    for i in journal.episodes().len()..n {
        if stop.requested() {
            return Ok(None);
        }
        let Some(e) = one(TEST_SEED_BASE + i as u64)? else { return Ok(None) };
        e.into_iter().try_for_each(|e| journal.append(e))?;
    }
    let episodes = &journal.episodes()[..n];
    let result = done(episodes);
    write(out, &result, episodes)?;
    journal.finish()?;
    Ok(Some(result))
}

/// `transfer.json` of `episodes` flown in `there`.
fn result(method: String, seed: u64, trained_on: String, there: &Scenario, episodes: &[Episode]) -> TransferResult {
    TransferResult {
        format_version: FORMAT_VERSION,
        method,
        seed,
        trained_on,
        scenario: there.source().to_string(),
        env: there.options().clone(),
        seeds: [TEST_SEED_BASE, TEST_SEED_BASE + episodes.len() as u64 - 1],
        summary: Summary::of(episodes),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The default name is the scenario and the settings with spaces,
    /// brackets, braces and quotes dropped, so a table or list value names
    /// a directory too.
    #[test]
    fn default_names_take_any_setting() {
        let t = |set: &[&str]| Target {
            scenario: None,
            set: set.iter().map(|s| s.to_string()).collect(),
            name: None,
            episodes: 50,
        };
        let name = t(&["env.vehicle=\"kinematic\"", "env.airframe_ranges={ mass = [0.8, 1.2] }"]).dir_name("nh-center");
        assert_eq!(name.unwrap(), "nh-center,vehicle=kinematic,airframe_ranges=mass=0.8,1.2");
        assert_eq!(t(&["env.wind_mean=[1.5, 0.0, 0.0]"]).dir_name("a/b.toml").unwrap(), "b,wind_mean=1.5,0.0,0.0");
    }
}
