//! `checkpoint/state.json`: everything besides tensors that a run needs to
//! continue exactly — the step, the random streams, the env mid-episode,
//! the learner's counters, the sums of the current log intervals, and the
//! sizes of the logs when the checkpoint was taken.
//!
//! Format version 2 (this one) says what work of the current step was
//! still due (`Pending`: a stop can land between gradient steps or in an
//! evaluation); version 1 named the counters and was written between steps
//! only (it reads as nothing pending); version 0 (checkpoints written
//! before versions existed) kept the counters as a list of three numbers.
//! All three are read.

use crate::agent::Counters;
use crate::file_error::{err, FileError};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};
use std::path::Path;
use uavnav_sim::EnvSnapshot;

/// The version this build writes; it reads this one and every older one.
pub const FORMAT_VERSION: u32 = 2;

/// Running sums of the update statistics since the last evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UpdateSums {
    pub updates: u64,
    pub critic_loss: f64,
    pub actor_updates: u64,
    pub actor_loss: f64,
    pub alpha: f64,
}

/// The work of the current step still due when a checkpoint was taken.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Pending {
    /// None: the next thing is the next step (or, after the last, the test).
    #[default]
    Nothing,
    /// The step was collected and `done` of its gradient steps taken.
    Updates { done: usize },
    /// The evaluation due at this step (and the checkpoint after it).
    Evaluation,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainState {
    pub format_version: u32,
    pub step: u64,
    pub policy_rng: Xoshiro256PlusPlus,
    pub replay_rng: Xoshiro256PlusPlus,
    pub env: EnvSnapshot,
    /// The observation the next action is taken from.
    pub obs: Vec<f32>,
    /// The current training episode: return under the weights in force,
    /// return under the reference weights, length.
    pub ep_return: f64,
    pub ep_reference: f64,
    pub ep_len: usize,
    /// Training episodes finished so far.
    pub episodes: u64,
    pub acc: UpdateSums,
    pub counters: Counters,
    pub per_max_priority: Option<f64>,
    pub store_pos: usize,
    pub store_len: usize,
    /// Sizes of `episodes.jsonl` and `evals.jsonl` when the checkpoint was
    /// taken (resume truncates to them).
    pub log_bytes: [u64; 2],
    pub wall_seconds: f64,
    pub steps_at_last_eval: u64,
    pub wall_at_last_eval: f64,
    /// Absent before version 2: nothing.
    #[serde(default)]
    pub pending: Pending,
}

impl TrainState {
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("train states serialise")
    }

    /// Reads a `state.json` of any known version. `sac` says which learner
    /// the run has (version 0 stored its counters without their names).
    pub fn read(path: &Path, sac: bool) -> Result<Self, FileError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        let mut v: serde_json::Value = serde_json::from_str(&text).map_err(|e| err(path, format!("damaged: {e}")))?;
        let obj = v.as_object_mut().ok_or_else(|| err(path, "damaged: not a JSON object"))?;
        let version = match obj.get("format_version") {
            None => 0,
            Some(x) => x
                .as_u64()
                .and_then(|x| u32::try_from(x).ok())
                .ok_or_else(|| err(path, format!("damaged: format_version = {x} is not a version number")))?,
        };
        if version > FORMAT_VERSION {
            return Err(err(
                path,
                format!(
                    "format version {version} is newer than this build reads (up to {FORMAT_VERSION}): update uavnav"
                ),
            ));
        }
        if version == 0 {
            upgrade_v0(obj, sac).map_err(|m| err(path, format!("damaged: {m}")))?;
        }
        obj.insert("format_version".into(), FORMAT_VERSION.into());
        serde_json::from_value(v).map_err(|e| err(path, format!("damaged: {e}")))
    }
}

/// Version 0 → 1: the counters `[actor, critic, alpha-or-updates]` get names.
fn upgrade_v0(obj: &mut serde_json::Map<String, serde_json::Value>, sac: bool) -> Result<(), String> {
    let list = obj.get("counters").and_then(|c| c.as_array()).ok_or("`counters` is not a list")?;
    let c: Vec<u64> = list.iter().map(|x| x.as_u64()).collect::<Option<_>>().ok_or("`counters` holds a non-count")?;
    let [actor_steps, critic_steps, third] = c[..] else {
        return Err(format!("`counters` has {} values, expected 3", c.len()));
    };
    let counters = if sac {
        Counters::Sac { actor_steps, critic_steps, alpha_steps: third }
    } else {
        Counters::Td3 { actor_steps, critic_steps, updates: third }
    };
    obj.insert("counters".into(), serde_json::to_value(counters).expect("counters serialise"));
    Ok(())
}
