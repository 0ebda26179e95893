//! Running a study's jobs, J at a time on one machine (rayon): each job
//! resumes its run if a checkpoint is there and does nothing if the run is
//! finished, so running a study again continues it. A failed job is
//! reported and the others go on. The envs come from the factory the
//! caller hands in; a stop request reaches every job's loops.

use crate::error::{Result, StudyError};
use crate::plan::Plan;
use crate::study::Job;
use rayon::prelude::*;
use std::path::Path;
use uavnav_rl::lock::DirLock;
use uavnav_rl::trainer::{Progress, RunOutcome, Trainer};
use uavnav_sim::{EnvFactory, Stop};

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

/// What a job's runs are flown with, and when to stop.
#[derive(Clone, Copy)]
pub struct Context<'a> {
    pub envs: &'a dyn EnvFactory,
    pub stop: &'a Stop,
    pub progress: &'a dyn StudyProgress,
}

/// Runs (or resumes, or skips) one job of the plan, then flies the finished
/// run under the study's test conditions.
pub fn run_job(plan: &Plan, job: &Job, cx: Context) -> Result<Done> {
    let study = plan.study();
    if Trainer::is_finished(&job.dir) {
        cx.progress.advance(study.steps);
        return fly_conditions(plan, job, cx, Done::Skipped);
    }
    let mut trainer = if uavnav_rl::checkpoint::find(&job.dir).is_some() {
        Trainer::resume(&job.dir, cx.envs)?
    } else {
        Trainer::create(plan.run(job)?, &job.dir, true, cx.envs)?
    };
    let start = trainer.step();
    cx.progress.advance(start);
    let mut inc = Increments { total: cx.progress, last: start };
    let outcome = trainer.run(cx.stop, &mut inc)?;
    // Progress is reported every 1 000 steps; add what the last report missed.
    cx.progress.advance(trainer.step().saturating_sub(inc.last));
    drop(trainer);
    match outcome {
        RunOutcome::Finished(_) => fly_conditions(plan, job, cx, Done::Finished),
        RunOutcome::Interrupted { .. } => Ok(Done::Interrupted),
    }
}

/// The conditions of a finished run; `done` unless a stop cut them short.
fn fly_conditions(plan: &Plan, job: &Job, cx: Context, done: Done) -> Result<Done> {
    let flown = crate::conditions::fly(plan.study(), &job.dir, job.seed, cx.envs, cx.stop)?;
    Ok(if flown { done } else { Done::Interrupted })
}

/// Prepares `out` for the plan's study and runs job `index` alone (a
/// scheduler's array task): resumed from its checkpoint, skipped if finished.
pub fn run_one(plan: &Plan, out: &Path, index: usize, cx: Context) -> Result<Done> {
    let study = plan.study();
    let jobs = study.jobs(out);
    let Some(job) = jobs.get(index) else {
        return Err(StudyError::Invalid(format!(
            "--job {index} is not allowed: study {} has {} jobs, 0 to {}",
            study.name,
            jobs.len(),
            jobs.len().saturating_sub(1)
        )));
    };
    plan.prepare(out)?;
    let _held = DirLock::shared(out)?;
    run_job(plan, job, cx)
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

/// Prepares `out` for the plan's study and runs every job, `threads` at a time.
pub fn run_study(plan: &Plan, out: &Path, threads: usize, cx: Context) -> Result<Tally> {
    let study = plan.study();
    if threads == 0 {
        return Err(StudyError::Invalid("--jobs = 0 is not allowed: expected a whole number > 0".into()));
    }
    let jobs = study.jobs(out);
    // The largest run, `threads` at a time, must fit before anything is written.
    let what = format!("the largest run of {}", study.name);
    uavnav_rl::resources::check_memory(&what, plan.largest_run(), threads.min(jobs.len().max(1)))
        .map_err(|e| StudyError::Invalid(e.to_string()))?;
    plan.prepare(out)?;
    // Held shared while the jobs run: nothing rewrites the study under them.
    let _held = DirLock::shared(out)?;
    // The floor first: the controllers fly in seconds, whatever the runs do.
    let mut t = Tally::default();
    if !crate::controllers::fly(plan, out, cx.envs, cx.stop)? {
        t.interrupted = jobs.len();
        return Ok(t);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| StudyError::Invalid(format!("cannot start {threads} worker threads: {e}")))?;
    let results: Vec<Result<Done>> = pool.install(|| jobs.par_iter().map(|j| run_job(plan, j, cx)).collect());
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
