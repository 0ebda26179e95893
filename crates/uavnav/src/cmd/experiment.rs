//! `uavnav experiment ablation-2d|main-3d|FILE.toml`: every (method, seed)
//! run of a study, J at a time, each an ordinary run directory
//! `OUT/METHOD/seedS`. Running the same command again skips finished runs and
//! resumes unfinished ones; a failed run is reported and the others go on.
//! The report is built at the end.

use crate::cmd::report;
use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use uavnav_rl::method::RunRequest;
use uavnav_rl::trainer::{prepare_run_dir, Progress, RunOutcome, Trainer};

const STUDIES: &[(&str, &str)] = &[
    ("ablation-2d", include_str!("../../../../configs/experiments/ablation-2d.toml")),
    ("main-3d", include_str!("../../../../configs/experiments/main-3d.toml")),
];

/// The paper's single-seed numbers for one method, where its text gives them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperRow {
    pub success_rate: Option<f64>,
    pub collision_rate: Option<f64>,
    pub avg_episode_length: Option<f64>,
}

/// A study: which methods, on which scenario, with how many seeds and steps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    pub name: String,
    pub scenario: String,
    pub methods: Vec<String>,
    /// The method compared against each of the others.
    pub proposed: String,
    pub seeds: u64,
    pub steps: u64,
    /// Settings passed to every run, as `--set` pairs.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub set: Vec<String>,
    #[serde(default)]
    pub paper: BTreeMap<String, PaperRow>,
}

impl Study {
    pub fn resolve(spec: &str) -> Result<Self> {
        let (text, origin) = match STUDIES.iter().find(|(n, _)| *n == spec) {
            Some((_, t)) => (t.to_string(), format!("built-in study {spec}")),
            None if spec.ends_with(".toml") => {
                (std::fs::read_to_string(spec).with_context(|| format!("study {spec}: cannot read"))?, spec.to_string())
            }
            None => bail!("unknown study `{spec}`: allowed are ablation-2d, main-3d, or a path to a study .toml"),
        };
        Self::parse(&text, &origin)
    }

    pub fn parse(text: &str, origin: &str) -> Result<Self> {
        let s: Study =
            toml::from_str(text).map_err(|e| anyhow::anyhow!("{origin}: {}", e.to_string().replace('\n', " ")))?;
        if s.methods.is_empty() {
            bail!("{origin}: methods = [] is not allowed: expected at least one method");
        }
        if !s.methods.contains(&s.proposed) {
            bail!(
                "{origin}: proposed = {} is not allowed: expected one of the study's methods ({})",
                s.proposed,
                s.methods.join(", ")
            );
        }
        if s.seeds == 0 {
            bail!("{origin}: seeds = 0 is not allowed: expected a whole number > 0");
        }
        Ok(s)
    }

    pub fn run_dir(&self, out: &Path, method: &str, seed: u64) -> PathBuf {
        out.join(method).join(format!("seed{seed}"))
    }

    /// One run of this study, as `uavnav train` would ask for it.
    fn request(&self, method: &str, seed: u64) -> RunRequest {
        RunRequest {
            method: method.to_string(),
            scenario: self.scenario.clone(),
            seed,
            steps: Some(self.steps),
            config: None,
            set: self.set.clone(),
        }
    }
}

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
    /// A setting for every run, e.g. --set train.eval_episodes=10 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Adds each run's progress to the overall bar.
struct Shared {
    bar: ProgressBar,
    last: u64,
}

impl Progress for Shared {
    fn step(&mut self, step: u64, _total: u64) {
        self.bar.inc(step.saturating_sub(self.last));
        self.last = step;
    }
}

enum Done {
    Finished,
    Skipped,
    Interrupted,
}

fn run_one(study: &Study, out: &Path, method: &str, seed: u64, stop: &AtomicBool, bar: &ProgressBar) -> Result<Done> {
    let dir = study.run_dir(out, method, seed);
    if Trainer::is_finished(&dir) {
        bar.inc(study.steps);
        return Ok(Done::Skipped);
    }
    let mut trainer = if uavnav_rl::checkpoint::find(&dir).is_some() {
        Trainer::resume(&dir)?
    } else {
        let cfg = study.request(method, seed).resolve()?;
        prepare_run_dir(&dir, true, &cfg)?;
        Trainer::new(cfg, &dir)?
    };
    let start = trainer.step();
    bar.inc(start);
    let mut progress = Shared { bar: bar.clone(), last: start };
    let outcome = trainer.run(stop, &mut progress)?;
    // Progress is reported every 1 000 steps; add what the last report missed.
    bar.inc(trainer.step().saturating_sub(progress.last));
    Ok(match outcome {
        RunOutcome::Finished(_) => Done::Finished,
        RunOutcome::Interrupted { .. } => Done::Interrupted,
    })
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
    // Every run's config must resolve before anything starts.
    for m in &study.methods {
        study.request(m, 0).resolve().with_context(|| format!("study {}, method {m}", study.name))?;
    }
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create experiment directory {}", out.display()))?;
    let record = out.join("experiment.toml");
    let text = toml::to_string(&study).expect("studies serialise");
    // The same study again continues it; more seeds extend it (each seed is
    // an independent run); anything else would mix two experiments.
    if let Ok(old) = std::fs::read_to_string(&record) {
        let old = Study::parse(&old, &record.display().to_string())?;
        let same_but_seeds = Study { seeds: study.seeds, ..old.clone() } == study;
        if !same_but_seeds || study.seeds < old.seeds {
            bail!(
                "{} holds a different experiment (other methods, steps or settings, or fewer seeds): choose another --out",
                out.display()
            )
        }
    }
    uavnav_sim::scene::file::write_atomic(&record, text.as_bytes())
        .with_context(|| format!("cannot write {}", record.display()))?;
    let pairs: Vec<(String, u64)> =
        study.methods.iter().flat_map(|m| (0..study.seeds).map(move |s| (m.clone(), s))).collect();
    let bar = ProgressBar::new(study.steps * pairs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {percent}% {per_sec} ETA {eta} {msg}")
            .expect("template")
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{}: {} runs, {jobs} at a time", study.name, pairs.len()));
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().context("cannot start worker threads")?;
    let results: Vec<((String, u64), Result<Done>)> = pool.install(|| {
        pairs.par_iter().map(|(m, s)| ((m.clone(), *s), run_one(&study, &out, m, *s, &stop, &bar))).collect()
    });
    bar.finish_and_clear();

    let (mut finished, mut skipped, mut interrupted, mut failed) = (0, 0, 0, Vec::new());
    for ((m, s), r) in &results {
        match r {
            Ok(Done::Finished) => finished += 1,
            Ok(Done::Skipped) => skipped += 1,
            Ok(Done::Interrupted) => interrupted += 1,
            Err(e) => failed.push(format!("{m} seed {s}: {}", crate::cmd::one_line(e))),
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
    report::build(&out)?;
    println!("report: {}", out.join("report.md").display());
    if !failed.is_empty() {
        bail!("{} of {} runs failed (listed above); the report covers the others", failed.len(), pairs.len());
    }
    Ok(())
}
