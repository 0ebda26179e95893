//! `uavnav train` and `uavnav resume`: one run, with a progress bar, a
//! checkpoint on Ctrl-C, and the test metrics at the end.

use anyhow::Result;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use uavnav_rl::config::RunRequest;
use uavnav_rl::trainer::{Progress, RunOutcome, Trainer};
use uavnav_sim::rollout::Summary;

#[derive(Args)]
pub struct TrainArgs {
    /// One of: sac, per-sac, arf-sac, arf-per-sac, dpca-arf-per-sac, am-sac, td3, ddpg.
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
}

#[derive(Args)]
pub struct ResumeArgs {
    pub run_dir: PathBuf,
    #[arg(long)]
    pub json: bool,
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

struct Bar(ProgressBar);

impl Progress for Bar {
    fn step(&mut self, step: u64, _total: u64) {
        self.0.set_position(step);
    }
    fn eval(&mut self, step: u64, s: &Summary) {
        self.0.set_message(format!(
            "eval @{step}: success {:.2} collision {:.2} len {:.0}",
            s.success_rate, s.collision_rate, s.avg_episode_length
        ));
    }
}

fn interrupt_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    // A second handler registration fails only if one exists; then the first one stays.
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
    flag
}

pub fn drive(mut trainer: Trainer, json: bool) -> Result<()> {
    let total = trainer.config().train.steps;
    let bar = ProgressBar::new(total);
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} steps {per_sec} ETA {eta} {msg}")
            .expect("template")
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{} {} seed {}", trainer.config().method, trainer.scenario_name(), trainer.config().seed));
    bar.set_position(trainer.step());
    let flag = interrupt_flag();
    let outcome = trainer.run(&flag, &mut Bar(bar.clone()));
    bar.finish_and_clear();
    match outcome? {
        RunOutcome::Interrupted { step } => {
            eprintln!(
                "interrupted at step {step}; checkpoint saved. Continue with: uavnav resume {}",
                trainer.dir().display()
            );
            std::process::exit(130);
        }
        RunOutcome::Finished(s) => {
            if json {
                println!("{}", serde_json::to_string(&s)?);
            } else {
                println!(
                    "{} on {} (seed {}): {} test episodes",
                    trainer.config().method,
                    trainer.scenario_name(),
                    trainer.config().seed,
                    s.episodes
                );
                println!(
                    "  success rate {:.3}  collision rate {:.3}  avg length {:.1}  normalized return {:.3}",
                    s.success_rate, s.collision_rate, s.avg_episode_length, s.normalized_return
                );
                println!("  run directory: {}", trainer.dir().display());
            }
        }
    }
    Ok(())
}

pub fn run(a: TrainArgs) -> Result<()> {
    let cfg = a.request().resolve()?;
    let dir = a.out.clone().unwrap_or_else(|| cfg.default_dir());
    let trainer = Trainer::create(cfg, &dir, a.force)?;
    drive(trainer, a.json)
}

pub fn resume(a: ResumeArgs) -> Result<()> {
    if Trainer::is_finished(&a.run_dir) {
        println!("{} is finished (test.json exists); nothing to resume", a.run_dir.display());
        return Ok(());
    }
    let trainer = Trainer::resume(&a.run_dir)?;
    drive(trainer, a.json)
}
