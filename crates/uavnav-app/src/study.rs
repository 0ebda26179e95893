//! Whole studies (`uavnav experiment`, `uavnav report`, `uavnav.run_study`,
//! `uavnav.report`, and the Ray driver's jobs): the study resolved once
//! (every arm's run, `uavnav_study::Plan`), its jobs run J at a time or one
//! by one, then its report. A stop request reaches every job.

use crate::error::{AppError, Result};
use serde::Serialize;
use std::path::{Path, PathBuf};
use uavnav_envs::Backends;
use uavnav_rl::config::RunRequest;
use uavnav_sim::Stop;
use uavnav_study::runner::{self, Context, Done, StudyProgress, Tally};
use uavnav_study::summary::StudySummary;
use uavnav_study::{Plan, Study};

/// Which study, changed how, kept where.
#[derive(Clone, Debug, Default)]
pub struct StudyRequest {
    /// A built-in study's name or a study `.toml`.
    pub study: String,
    /// Seeds per arm (default: the study's).
    pub seeds: Option<u64>,
    /// Env steps per run (default: the study's).
    pub steps: Option<u64>,
    /// Settings for every run, as `--set` pairs.
    pub set: Vec<String>,
    /// The study directory; `None` is `runs/experiments/NAME`.
    pub out: Option<PathBuf>,
}

impl StudyRequest {
    /// The study with its every arm resolved, and its directory.
    pub fn plan(&self) -> Result<(Plan, PathBuf)> {
        let study = Study::resolve(&self.study)?.with(self.seeds, self.steps, &self.set)?;
        let out = self.out.clone().unwrap_or_else(|| study.default_dir());
        Ok((study.plan()?, out))
    }
}

/// What running a study did.
#[derive(Debug)]
pub struct StudyRun {
    pub name: String,
    pub dir: PathBuf,
    pub tally: Tally,
    /// `report.md`, when every job finished (or failed) and the report was built.
    pub report: Option<PathBuf>,
}

/// Runs (or continues) every job, `jobs` at a time (default one per
/// core), then builds the report unless a stop cut the study short.
pub fn run_study(
    request: &StudyRequest,
    jobs: Option<usize>,
    stop: &Stop,
    progress: &dyn StudyProgress,
) -> Result<StudyRun> {
    let (plan, out) = request.plan()?;
    let threads = jobs.unwrap_or_else(runner::default_threads);
    let tally = runner::run_study(&plan, &out, threads, Context { envs: &Backends, stop, progress })?;
    let report = if tally.interrupted == 0 {
        uavnav_study::report::build(&out)?;
        Some(out.join("report.md"))
    } else {
        None
    };
    Ok(StudyRun { name: plan.study().name.clone(), dir: out, tally, report })
}

/// Job `index` of the study alone (a Slurm array task, a Ray task); no report.
pub fn run_job(request: &StudyRequest, index: usize, stop: &Stop, progress: &dyn StudyProgress) -> Result<Done> {
    let (plan, out) = request.plan()?;
    Ok(runner::run_one(&plan, &out, index, Context { envs: &Backends, stop, progress })?)
}

/// Makes the directory the study's (as every job does first) and flies
/// its declared classical controllers there; `false` if `stop` cut that short.
pub fn prepare(request: &StudyRequest, stop: &Stop) -> Result<bool> {
    let (plan, out) = request.plan()?;
    plan.prepare(&out)?;
    Ok(uavnav_study::controllers::fly(&plan, &out, &Backends, stop)?)
}

/// A job as `--list-jobs --json` prints it, for a scheduler to hand out.
#[derive(Clone, Debug, Serialize)]
pub struct JobListing {
    /// The job's index, as `--job I` takes it.
    pub index: usize,
    pub arm: String,
    pub method: String,
    pub seed: u64,
    pub dir: PathBuf,
    /// The `uavnav train` arguments that make the same run.
    pub train_args: Vec<String>,
}

/// Every job of the study, as a scheduler sees it; nothing is written.
pub fn list_jobs(request: &StudyRequest) -> Result<(String, Vec<JobListing>)> {
    let (plan, out) = request.plan()?;
    let study = plan.study();
    let jobs = study.jobs(&out);
    let listing = jobs
        .into_iter()
        .enumerate()
        .map(|(index, j)| JobListing {
            index,
            train_args: train_args(&study.request(&j.arm, j.seed), &j.dir),
            arm: j.arm.label,
            method: j.arm.method,
            seed: j.seed,
            dir: j.dir,
        })
        .collect();
    Ok((study.name.clone(), listing))
}

/// The `uavnav train` arguments that make `request`'s run in `dir` (the
/// program name left out): the CLI's flags, spelled here, in the layer
/// that knows them.
pub fn train_args(request: &RunRequest, dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = vec!["train".into(), "--method".into(), request.method.clone()];
    v.extend(["--scenario".into(), request.scenario.clone(), "--seed".into(), request.seed.to_string()]);
    if let Some(n) = request.steps {
        v.extend(["--steps".into(), n.to_string()]);
    }
    if let Some(c) = &request.config {
        v.extend(["--config".into(), c.display().to_string()]);
    }
    for kv in &request.set {
        v.extend(["--set".into(), kv.clone()]);
    }
    v.extend(["--out".into(), dir.display().to_string()]);
    v
}

/// Rebuilds a study directory's report, tables and figures; its numbers.
pub fn report(dir: &Path) -> Result<StudySummary> {
    if !dir.join(uavnav_study::study::RECORD).exists() {
        return Err(AppError::Invalid(format!(
            "{} is not a study directory (no {})",
            dir.display(),
            uavnav_study::study::RECORD
        )));
    }
    Ok(uavnav_study::report::build(dir)?)
}

/// Jobs at a time when the user does not say: one per core.
pub fn default_jobs() -> usize {
    runner::default_threads()
}

/// The names of the built-in studies.
pub fn builtin() -> Vec<&'static str> {
    uavnav_study::study::builtin_names()
}
