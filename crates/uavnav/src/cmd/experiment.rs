//! `uavnav experiment STUDY|FILE.toml`: every (arm, seed) run of a study,
//! J at a time, with one progress bar, then its report. Running the same
//! command again skips finished runs and resumes unfinished ones; a failed
//! run is reported and the others go on. For a cluster's scheduler,
//! `--list-jobs [--json]` prints the jobs and `--job I` runs one of them.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use uavnav_study::runner::{default_threads, run_one, run_study, Done, Silent, StudyProgress};
use uavnav_study::Study;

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

pub fn run(a: ExperimentArgs) -> Result<()> {
    let study = Study::resolve(&a.study)?.with(a.seeds, a.steps, &a.set)?;
    let jobs = a.jobs.unwrap_or_else(default_threads);
    let out = a.out.clone().unwrap_or_else(|| study.default_dir());
    if a.list_jobs {
        return list_jobs(&study, &out, a.json);
    }
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    if let Some(i) = a.job {
        let done = run_one(&study, &out, i, &stop, &Silent)?;
        println!("{} job {i}: {}", study.name, format!("{done:?}").to_lowercase());
        if done == Done::Interrupted {
            std::process::exit(130);
        }
        return Ok(());
    }
    let runs = study.arms().len() as u64 * study.seeds;
    let bar = ProgressBar::new(study.steps * runs);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {percent}% {per_sec} ETA {eta} {msg}")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{}: {runs} runs, {jobs} at a time", study.name));
    let t = run_study(&study, &out, jobs, &stop, &Bar(bar.clone()))?;
    bar.finish_and_clear();
    println!(
        "{}: {} runs finished, {} already done, {} interrupted, {} failed",
        study.name,
        t.finished,
        t.skipped,
        t.interrupted,
        t.failed.len()
    );
    for (job, e) in &t.failed {
        eprintln!("failed: {} seed {}: {e}", job.arm.label, job.seed);
    }
    if t.interrupted > 0 {
        eprintln!("interrupted; run the same command again to continue");
        std::process::exit(130);
    }
    uavnav_study::report::build(&out)?;
    println!("report: {}", out.join("report.md").display());
    if !t.failed.is_empty() {
        bail!("{} of {runs} runs failed (listed above); the report covers the others", t.failed.len());
    }
    Ok(())
}

/// The jobs one per line (`I ARM seedS DIR`), or as a JSON array.
fn list_jobs(study: &Study, out: &std::path::Path, json: bool) -> Result<()> {
    let listing = study.listing(out);
    if json {
        println!("{}", serde_json::to_string_pretty(&listing).context("job listing")?);
    } else {
        for j in &listing {
            println!("{}\t{}\tseed{}\t{}", j.index, j.arm, j.seed, j.dir.display());
        }
    }
    Ok(())
}
