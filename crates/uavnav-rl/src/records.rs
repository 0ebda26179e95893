//! The records a run writes besides its checkpoint, each one type that
//! both writes and reads it: a training episode (`episodes.jsonl`), an
//! evaluation (`evals.jsonl`), the final test (`test.json`). Test episodes
//! (`test_episodes.jsonl`) are the simulator's `Episode`.
//!
//! Log lines and `test.json` are written with their keys sorted (canonical
//! JSON), as they have been since the first release.

use crate::file_error::{err, FileError};
use serde::{Deserialize, Serialize};
use std::path::Path;
use uavnav_sim::rollout::Summary;
use uavnav_sim::{Outcome, RewardWeights};

/// One finished training episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    /// The env step the episode ended at.
    pub step: u64,
    /// 1 for the first episode.
    pub episode: u64,
    pub outcome: Outcome,
    pub length: usize,
    /// Under the reward weights in force when each step was taken (ARF).
    #[serde(rename = "return")]
    pub ret: f64,
    /// Under the reference weights (all λ = 1), comparable across methods.
    pub reference_return: f64,
    pub normalized_return: f64,
}

/// One evaluation during training: the metrics of the fixed evaluation
/// episodes, the learner's state, and the speed since the last one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalRecord {
    pub step: u64,
    pub success_rate: f64,
    pub collision_rate: f64,
    pub out_of_bounds_rate: f64,
    pub timeout_rate: f64,
    pub avg_episode_length: f64,
    pub reference_return: f64,
    pub normalized_return: f64,
    /// The reward weights λ in force at this step (Eq. 38).
    pub lambda: RewardWeights,
    /// Means over the updates since the last evaluation (none before
    /// learning starts; α for SAC only, actor loss only on actor updates).
    pub alpha: Option<f64>,
    pub critic_loss: Option<f64>,
    pub actor_loss: Option<f64>,
    pub steps_per_sec: f64,
    pub wall_seconds: f64,
    /// The mean DPCA gate g per state feature over the evaluation's actions.
    pub gate: Option<Vec<f64>>,
}

/// `test.json`: the final test. Its presence marks a finished run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TestResult {
    pub step: u64,
    pub summary: Summary,
    /// The first and last test-episode seed.
    pub seeds: [u64; 2],
}

impl TestResult {
    pub fn to_json(&self) -> String {
        canonical_pretty(self)
    }

    pub fn read(path: &Path) -> Result<Self, FileError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        serde_json::from_str(&text).map_err(|e| err(path, format!("damaged: {e}")))
    }
}

/// JSON with sorted keys on one line.
pub fn canonical<R: Serialize>(r: &R) -> String {
    serde_json::to_value(r).expect("records serialise").to_string()
}

/// JSON with sorted keys, indented.
pub fn canonical_pretty<R: Serialize>(r: &R) -> String {
    serde_json::to_string_pretty(&serde_json::to_value(r).expect("records serialise")).expect("values serialise")
}
