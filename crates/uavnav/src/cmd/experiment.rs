//! `uavnav experiment STUDY|FILE.toml`: every (arm, seed) run of a study,
//! J at a time, with one progress bar, then its report. Running the same
//! command again skips finished runs and resumes unfinished ones; a failed
//! run is reported and the others go on. For a cluster's scheduler,
//! `--list-jobs [--json]` prints the jobs and `--job I` runs one of them.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use uavnav_app::study::{self, StudyRequest};
use uavnav_app::{Done, Silent, Stop, StudyProgress};

#[derive(Args)]
pub struct ExperimentArgs {
    /// A built-in study (configs/experiments/: ablation-2d, main-3d, ablation-3d,
    /// robustness-3d, dynamic-3d, ...) or a study .toml.
    pub study: String,
    /// Seeds per method (default: the study's, 5).
    #[arg(long)]
    pub seeds: Option<u64>,
    /// Runs at a time (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Env steps per run (default: the study's, 200000).
    #[arg(long)]
    pub steps: Option<u64>,
    /// Experiment directory (default: runs/experiments/NAME).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A setting for every run, e.g. --set eval.episodes=10 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Print the study's jobs (index, arm, seed, run directory, train
    /// arguments) instead of running them.
    #[arg(long, conflicts_with = "job")]
    pub list_jobs: bool,
    /// With --list-jobs: as JSON.
    #[arg(long, requires = "list_jobs")]
    pub json: bool,
    /// Run job I alone (a Slurm array task: --job $SLURM_ARRAY_TASK_ID); no report.
    #[arg(long, value_name = "I")]
    pub job: Option<usize>,
}

struct Bar(ProgressBar);

impl StudyProgress for Bar {
    fn advance(&self, steps: u64) {
        self.0.inc(steps);
    }
}

impl ExperimentArgs {
    fn request(&self) -> StudyRequest {
        StudyRequest {
            study: self.study.clone(),
            seeds: self.seeds,
            steps: self.steps,
            set: self.set.clone(),
            out: self.out.clone(),
        }
    }
}

pub fn run(a: ExperimentArgs, stop: &Stop) -> Result<ExitCode> {
    let request = a.request();
    if a.list_jobs {
        return list_jobs(&request, a.json);
    }
    if let Some(i) = a.job {
        let done = study::run_job(&request, i, stop, &Silent)?;
        let (plan, _) = request.plan()?;
        println!("{} job {i}: {}", plan.study().name, format!("{done:?}").to_lowercase());
        return Ok(if done == Done::Interrupted { ExitCode::from(130) } else { ExitCode::SUCCESS });
    }
    let (plan, _) = request.plan()?;
    let (name, runs, steps) = (&plan.study().name, plan.study().jobs(Path::new("")).len() as u64, plan.study().steps);
    let jobs = a.jobs.unwrap_or_else(uavnav_app::study::default_jobs);
    let bar = ProgressBar::new(steps * runs);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {percent}% {per_sec} ETA {eta} {msg}")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{name}: {runs} runs, {jobs} at a time"));
    let done = study::run_study(&request, Some(jobs), stop, &Bar(bar.clone()));
    bar.finish_and_clear();
    let done = done?;
    let t = &done.tally;
    println!(
        "{}: {} runs finished, {} already done, {} interrupted, {} failed",
        done.name,
        t.finished,
        t.skipped,
        t.interrupted,
        t.failed.len()
    );
    for (job, e) in &t.failed {
        eprintln!("failed: {} seed {}: {e}", job.arm.label, job.seed);
    }
    let Some(report) = &done.report else {
        eprintln!("interrupted; run the same command again to continue");
        return Ok(ExitCode::from(130));
    };
    println!("report: {}", report.display());
    if !t.failed.is_empty() {
        bail!("{} of {runs} runs failed (listed above); the report covers the others", t.failed.len());
    }
    Ok(ExitCode::SUCCESS)
}

/// The jobs one per line (`I ARM seedS DIR`), or as a JSON array.
fn list_jobs(request: &StudyRequest, json: bool) -> Result<ExitCode> {
    let (_, listing) = study::list_jobs(request)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&listing).context("job listing")?);
    } else {
        for j in &listing {
            println!("{}\t{}\tseed{}\t{}", j.index, j.arm, j.seed, j.dir.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}
