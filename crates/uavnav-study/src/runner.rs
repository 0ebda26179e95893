//! Running a study's jobs, J at a time on one machine (rayon): each job
//! resumes its run if a checkpoint is there and does nothing if the run is
//! finished, so running a study again continues it. A failed job is
//! reported and the others go on.

use crate::error::{Result, StudyError};
use crate::study::{Job, Study};
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use uavnav_rl::lock::DirLock;
use uavnav_rl::trainer::{Progress, RunOutcome, Trainer};

/// How a job ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Done {
    Finished,
    /// It had finished before.
    Skipped,
    Interrupted,
}

/// Where the steps of all jobs are counted (a shared progress bar).
pub trait StudyProgress: Sync {
    fn advance(&self, steps: u64);
}

/// Counts nothing.
pub struct Silent;
impl StudyProgress for Silent {
    fn advance(&self, _steps: u64) {}
}

/// One job's progress reports, as increments of the shared count.
struct Increments<'a> {
    total: &'a dyn StudyProgress,
    last: u64,
}

impl Progress for Increments<'_> {
    fn step(&mut self, step: u64, _total: u64) {
        self.total.advance(step.saturating_sub(self.last));
        self.last = step;
    }
}

/// Runs (or resumes, or skips) one job of `study`.
pub fn run_job(study: &Study, job: &Job, stop: &AtomicBool, progress: &dyn StudyProgress) -> Result<Done> {
    if Trainer::is_finished(&job.dir) {
        progress.advance(study.steps);
        crate::conditions::fly(study, &job.dir)?;
        return Ok(Done::Skipped);
    }
    let mut trainer = if uavnav_rl::checkpoint::find(&job.dir).is_some() {
        Trainer::resume(&job.dir)?
    } else {
        let cfg = study.request(&job.arm, job.seed).resolve()?;
        Trainer::create(cfg, &job.dir, true)?
    };
    let start = trainer.step();
    progress.advance(start);
    let mut inc = Increments { total: progress, last: start };
    let outcome = trainer.run(stop, &mut inc)?;
    // Progress is reported every 1 000 steps; add what the last report missed.
    progress.advance(trainer.step().saturating_sub(inc.last));
    Ok(match outcome {
        RunOutcome::Finished(_) => {
            crate::conditions::fly(study, &job.dir)?;
            Done::Finished
        }
        RunOutcome::Interrupted { .. } => Done::Interrupted,
    })
}

/// Prepares `out` for `study` and runs job `index` alone (a scheduler's
/// array task): resumed from its checkpoint, skipped if finished.
pub fn run_one(
    study: &Study,
    out: &Path,
    index: usize,
    stop: &AtomicBool,
    progress: &dyn StudyProgress,
) -> Result<Done> {
    let jobs = study.jobs(out);
    let Some(job) = jobs.get(index) else {
        return Err(StudyError::Invalid(format!(
            "--job {index} is not allowed: study {} has {} jobs, 0 to {}",
            study.name,
            jobs.len(),
            jobs.len().saturating_sub(1)
        )));
    };
    study.prepare(out)?;
    let _held = DirLock::shared(out)?;
    run_job(study, job, stop, progress)
}

/// What running a study did.
#[derive(Debug, Default)]
pub struct Tally {
    pub finished: usize,
    pub skipped: usize,
    pub interrupted: usize,
    /// Each failed job with its error, in one line.
    pub failed: Vec<(Job, String)>,
}

/// Jobs at a time when the user does not say: one per core.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

/// Prepares `out` for `study` and runs every job, `threads` at a time.
pub fn run_study(
    study: &Study,
    out: &Path,
    threads: usize,
    stop: &AtomicBool,
    progress: &dyn StudyProgress,
) -> Result<Tally> {
    if threads == 0 {
        return Err(StudyError::Invalid("--jobs = 0 is not allowed: expected a whole number > 0".into()));
    }
    let jobs = study.jobs(out);
    study.check_runs()?;
    // The largest run, `threads` at a time, must fit before anything is written.
    let mut largest = 0;
    for arm in study.arms() {
        let cfg = study.request(&arm, 0).resolve()?;
        largest = largest.max(uavnav_rl::resources::peak_bytes(&cfg)?);
    }
    let what = format!("the largest run of {}", study.name);
    uavnav_rl::resources::check_memory(&what, largest, threads.min(jobs.len().max(1)))
        .map_err(|e| StudyError::Invalid(e.to_string()))?;
    study.prepare(out)?;
    // Held shared while the jobs run: nothing rewrites the study under them.
    let _held = DirLock::shared(out)?;
    // The floor first: the controllers fly in seconds, whatever the runs do.
    crate::controllers::fly(study, out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| StudyError::Invalid(format!("cannot start {threads} worker threads: {e}")))?;
    let results: Vec<Result<Done>> =
        pool.install(|| jobs.par_iter().map(|j| run_job(study, j, stop, progress)).collect());
    let mut t = Tally::default();
    for (job, r) in jobs.into_iter().zip(results) {
        match r {
            Ok(Done::Finished) => t.finished += 1,
            Ok(Done::Skipped) => t.skipped += 1,
            Ok(Done::Interrupted) => t.interrupted += 1,
            Err(e) => t.failed.push((job, e.to_string().replace('\n', " "))),
        }
    }
    Ok(t)
}
