//! `uavnav experiment ablation-2d|main-3d|FILE.toml`: every (method, seed)
//! run of a study, J at a time, with one progress bar, then its report.
//! Running the same command again skips finished runs and resumes
//! unfinished ones; a failed run is reported and the others go on.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use uavnav_study::runner::{run_jobs, Done, StudyProgress};
use uavnav_study::Study;

#[derive(Args)]
pub struct ExperimentArgs {
    /// ablation-2d, main-3d, or a study .toml (see configs/experiments/).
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
}

struct Bar(ProgressBar);

impl StudyProgress for Bar {
    fn advance(&self, steps: u64) {
        self.0.inc(steps);
    }
}

pub fn run(a: ExperimentArgs) -> Result<()> {
    let mut study = Study::resolve(&a.study)?;
    if let Some(s) = a.seeds {
        if s == 0 {
            bail!("--seeds = 0 is not allowed: expected a whole number > 0");
        }
        study.seeds = s;
    }
    if let Some(s) = a.steps {
        study.steps = s;
    }
    study.set.extend(a.set.iter().cloned());
    let jobs = a.jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1));
    if jobs == 0 {
        bail!("--jobs = 0 is not allowed: expected a whole number > 0");
    }
    let out = a.out.clone().unwrap_or_else(|| PathBuf::from("runs/experiments").join(&study.name));
    study.prepare(&out)?;
    let all = study.jobs(&out);
    let bar = ProgressBar::new(study.steps * all.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {percent}% {per_sec} ETA {eta} {msg}")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{}: {} runs, {jobs} at a time", study.name, all.len()));
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    let results = run_jobs(&study, &all, jobs, &stop, &Bar(bar.clone()))?;
    bar.finish_and_clear();

    let (mut finished, mut skipped, mut interrupted, mut failed) = (0, 0, 0, Vec::new());
    for (job, r) in all.iter().zip(&results) {
        match r {
            Ok(Done::Finished) => finished += 1,
            Ok(Done::Skipped) => skipped += 1,
            Ok(Done::Interrupted) => interrupted += 1,
            Err(e) => failed.push(format!("{} seed {}: {}", job.method, job.seed, e.to_string().replace('\n', " "))),
        }
    }
    println!(
        "{}: {finished} runs finished, {skipped} already done, {interrupted} interrupted, {} failed",
        study.name,
        failed.len()
    );
    for f in &failed {
        eprintln!("failed: {f}");
    }
    if interrupted > 0 {
        eprintln!("interrupted; run the same command again to continue");
        std::process::exit(130);
    }
    uavnav_study::report::build(&out)?;
    println!("report: {}", out.join("report.md").display());
    if !failed.is_empty() {
        bail!("{} of {} runs failed (listed above); the report covers the others", failed.len(), all.len());
    }
    Ok(())
}
