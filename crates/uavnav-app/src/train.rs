//! Training one run and resuming one (`uavnav train`, `uavnav resume`,
//! `uavnav.train`, `uavnav.resume`). The run's request is resolved once
//! (config and scenario, no env built), then trained with every backend's
//! envs (`uavnav_envs::Backends`). The edge cases are decided here, once,
//! for both front ends: resuming a finished run is no error (it returns the
//! run's test result), a stop request checkpoints and returns `Interrupted`.

use crate::error::Result;
use std::path::{Path, PathBuf};
use uavnav_envs::Backends;
use uavnav_rl::config::RunRequest;
use uavnav_rl::run_dir::RunDir;
use uavnav_rl::trainer::{Progress, RunOutcome, Trainer};
use uavnav_sim::rollout::Summary;
use uavnav_sim::Stop;

/// A new run: what to train, and where.
#[derive(Clone, Debug, Default)]
pub struct TrainRequest {
    pub run: RunRequest,
    /// The run directory; `None` is `runs/SCENARIO/METHOD/seedN`.
    pub out: Option<PathBuf>,
    /// Replace a run already in `out`.
    pub force: bool,
}

/// How a run ended, and where it is.
#[derive(Clone, Debug, PartialEq)]
pub enum Trained {
    /// Trained to its end now: the final test's metrics.
    Finished { dir: PathBuf, method: String, scenario: String, seed: u64, summary: Summary },
    /// It had finished before (resuming a finished run): its test result.
    AlreadyFinished { dir: PathBuf, summary: Summary },
    /// Stopped on request, with a checkpoint: `resume` continues it.
    Interrupted { dir: PathBuf, step: u64 },
}

impl Trained {
    pub fn dir(&self) -> &Path {
        match self {
            Trained::Finished { dir, .. } | Trained::AlreadyFinished { dir, .. } | Trained::Interrupted { dir, .. } => {
                dir
            }
        }
    }

    /// The test metrics, unless the run was interrupted.
    pub fn summary(&self) -> Option<&Summary> {
        match self {
            Trained::Finished { summary, .. } | Trained::AlreadyFinished { summary, .. } => Some(summary),
            Trained::Interrupted { .. } => None,
        }
    }
}

/// Trains a new run to its end (or until `stop`).
pub fn train(request: &TrainRequest, stop: &Stop, progress: &mut dyn Progress) -> Result<Trained> {
    let run = request.run.resolve()?;
    let dir = request.out.clone().unwrap_or_else(|| run.config().default_dir());
    let trainer = Trainer::create(run, &dir, request.force, &Backends)?;
    drive(trainer, stop, progress)
}

/// Continues a run from its newest checkpoint; a finished run is returned
/// as it is.
pub fn resume(dir: &Path, stop: &Stop, progress: &mut dyn Progress) -> Result<Trained> {
    if let Some(test) = RunDir::new(dir).read_test()? {
        return Ok(Trained::AlreadyFinished { dir: dir.to_path_buf(), summary: test.summary });
    }
    drive(Trainer::resume(dir, &Backends)?, stop, progress)
}

fn drive(mut trainer: Trainer, stop: &Stop, progress: &mut dyn Progress) -> Result<Trained> {
    let dir = trainer.dir().to_path_buf();
    Ok(match trainer.run(stop, progress)? {
        RunOutcome::Finished(summary) => {
            let cfg = trainer.config();
            Trained::Finished {
                method: cfg.method.clone(),
                scenario: trainer.scenario_name().to_string(),
                seed: cfg.seed,
                summary,
                dir,
            }
        }
        RunOutcome::Interrupted { step } => Trained::Interrupted { dir, step },
    })
}
