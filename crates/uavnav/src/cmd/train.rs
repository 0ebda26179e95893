//! `uavnav train` and `uavnav resume`: one run, with a progress bar, a
//! checkpoint on Ctrl-C, and the test metrics at the end.

use anyhow::Result;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::process::ExitCode;
use uavnav_app::train::{TrainRequest, Trained};
use uavnav_app::{Progress, RunConfig, RunRequest, Stop, Summary};

#[derive(Args)]
pub struct TrainArgs {
    /// A method of configs/methods.toml: sac, per-sac, arf-sac, arf-per-sac, dpca-arf-per-sac, am-sac, td3, ddpg, or a control (dpca-sac, arf-final-sac, scale-sac, wide-sac).
    #[arg(long)]
    pub method: String,
    /// A built-in scenario (simple-avoid, nh-center), a scenario .toml or a scene .json.
    #[arg(long)]
    pub scenario: String,
    /// Total env steps (default: 200000, Table 1).
    #[arg(long)]
    pub steps: Option<u64>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Run directory (default: runs/SCENARIO/METHOD/seedN).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A TOML file with settings in the layout of a run's config.toml ([train], [sac], [per], ...).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Override one setting, e.g. --set train.lr=1e-3 (repeatable); the value
    /// at KEY is replaced whole, a table too (--set env.randomize={} clears it).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Replace an existing run directory.
    #[arg(long)]
    pub force: bool,
    /// Print the test metrics as JSON.
    #[arg(long)]
    pub json: bool,
    /// Instead of a progress bar, one line on stderr as training starts and
    /// as each evaluation starts and ends (for batch logs).
    #[arg(long)]
    pub progress_lines: bool,
}

#[derive(Args)]
pub struct ResumeArgs {
    pub run_dir: PathBuf,
    #[arg(long)]
    pub json: bool,
    /// As for `uavnav train`.
    #[arg(long)]
    pub progress_lines: bool,
}

impl TrainArgs {
    pub fn request(&self) -> RunRequest {
        RunRequest {
            method: self.method.clone(),
            scenario: self.scenario.clone(),
            seed: self.seed,
            steps: self.steps,
            config: self.config.clone(),
            set: self.set.clone(),
        }
    }
}

/// Where a run's progress goes: a bar on a terminal, or with
/// `--progress-lines` one line per event on stderr — the start, each
/// evaluation as it starts and as it ends, the final test — so that a batch
/// job's log (or a test's pipe) says where the run is.
struct Bar {
    bar: Option<ProgressBar>,
    lines: bool,
    total: u64,
}

impl Bar {
    fn new(lines: bool) -> Self {
        Bar { bar: None, lines, total: 0 }
    }
}

impl Progress for Bar {
    fn begin(&mut self, run: &RunConfig, scenario: &str, step: u64) {
        self.total = run.train.steps;
        let prefix = format!("{} {scenario} seed {}", run.method, run.seed);
        if self.lines {
            eprintln!("{prefix}: training from step {step} to {}", self.total);
            return;
        }
        let bar = ProgressBar::new(run.train.steps);
        bar.set_style(
            ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} steps {per_sec} ETA {eta} {msg}")
                .expect("template")
                .progress_chars("=> "),
        );
        bar.set_prefix(prefix);
        bar.set_position(step);
        self.bar = Some(bar);
    }
    fn step(&mut self, step: u64, _total: u64) {
        if let Some(b) = &self.bar {
            b.set_position(step);
        }
    }
    fn evaluating(&mut self, step: u64, episodes: usize, test: bool) {
        if self.lines {
            let what = if test { "final test" } else { "evaluating" };
            eprintln!("step {step}/{}: {what} ({episodes} episodes)", self.total);
        }
    }
    fn eval(&mut self, step: u64, s: &Summary) {
        let line = format!(
            "eval @{step}: success {:.2} collision {:.2} len {:.0}",
            s.success_rate, s.collision_rate, s.avg_episode_length
        );
        match &self.bar {
            Some(b) => b.set_message(line),
            None if self.lines => eprintln!("step {step}/{}: {line}", self.total),
            None => {}
        }
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// What the run came to, printed; 130 if it was interrupted.
fn report(trained: Trained, json: bool) -> Result<ExitCode> {
    match trained {
        Trained::Interrupted { dir, step } => {
            eprintln!("interrupted at step {step}; checkpoint saved. Continue with: uavnav resume {}", dir.display());
            return Ok(ExitCode::from(130));
        }
        Trained::AlreadyFinished { dir, summary } => {
            if json {
                println!("{}", serde_json::to_string(&summary)?);
            } else {
                println!("{} is finished (test.json exists); nothing to resume", dir.display());
            }
        }
        Trained::Finished { dir, method, scenario, seed, summary: s } => {
            if json {
                println!("{}", serde_json::to_string(&s)?);
            } else {
                println!("{method} on {scenario} (seed {seed}): {} test episodes", s.episodes);
                println!(
                    "  success rate {:.3}  collision rate {:.3}  avg length {:.1}  normalized return {:.3}",
                    s.success_rate, s.collision_rate, s.avg_episode_length, s.normalized_return
                );
                println!("  run directory: {}", dir.display());
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run(a: TrainArgs, stop: &Stop) -> Result<ExitCode> {
    let request = TrainRequest { run: a.request(), out: a.out.clone(), force: a.force };
    let trained = uavnav_app::train::train(&request, stop, &mut Bar::new(a.progress_lines))?;
    report(trained, a.json)
}

pub fn resume(a: ResumeArgs, stop: &Stop) -> Result<ExitCode> {
    let trained = uavnav_app::train::resume(&a.run_dir, stop, &mut Bar::new(a.progress_lines))?;
    report(trained, a.json)
}
