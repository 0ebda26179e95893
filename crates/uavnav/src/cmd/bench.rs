//! `uavnav bench env|train|policy`: speed, measured by `uavnav_app::bench`.

use anyhow::Result;
use clap::{Args, Subcommand};
use uavnav_app::bench;

#[derive(Subcommand)]
pub enum BenchCmd {
    /// Env steps per second on one core, random actions, full sensor.
    Env(EnvBench),
    /// Whole training loop: env steps per second after learning starts.
    Train(TrainBench),
    /// Microseconds per action of a policy at batch 1, as onboard inference runs.
    Policy(PolicyBench),
}

#[derive(Args)]
pub struct TrainBench {
    #[arg(long, default_value = "sac")]
    pub method: String,
    #[arg(long, default_value = "nh-center")]
    pub scenario: String,
    /// Steps to time after the learning_starts warm-up.
    #[arg(long, default_value_t = 20_000)]
    pub steps: u64,
    /// A config option, e.g. --set env.observation="image" or
    /// --set encoder.layout="cnn_gap" (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
pub struct PolicyBench {
    #[arg(long, default_value = "dpca-arf-per-sac")]
    pub method: String,
    #[arg(long, default_value = "nh-center")]
    pub scenario: String,
    #[arg(long, default_value_t = 200_000)]
    pub actions: u64,
    /// A config option, e.g. --set env.observation="image" (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
pub struct EnvBench {
    #[arg(long)]
    pub scenario: String,
    /// Steps to time (after a warm-up of a tenth as many).
    #[arg(long, default_value_t = 1_000_000)]
    pub steps: u64,
    /// An env option, e.g. --set env.sensor_model="pixel" (repeatable; env.KEY only).
    #[arg(long = "set", value_name = "env.KEY=VALUE")]
    pub set: Vec<String>,
    /// Print `{"steps_per_sec": ...}`.
    #[arg(long)]
    pub json: bool,
}

pub fn run(c: BenchCmd) -> Result<()> {
    match c {
        BenchCmd::Env(b) => {
            let r = bench::env(&b.scenario, &b.set, b.steps)?;
            if b.json {
                println!("{}", serde_json::to_string(&r)?);
            } else {
                println!(
                    "{}: {:.0} env steps/s on one core ({} steps, {} episodes, {:.2} s)",
                    r.scenario, r.steps_per_sec, r.steps, r.episodes, r.seconds
                );
            }
        }
        BenchCmd::Train(b) => {
            let r = bench::train(&b.method, &b.scenario, &b.set, b.steps)?;
            if b.json {
                println!("{}", serde_json::to_string(&r)?);
            } else {
                println!(
                    "{} on {}: {:.0} env steps/s with training ({} steps after learning starts, {:.2} s)",
                    r.method, r.scenario, r.steps_per_sec, r.steps, r.seconds
                );
            }
        }
        BenchCmd::Policy(b) => {
            let r = bench::policy(&b.method, &b.scenario, &b.set, b.actions)?;
            if b.json {
                println!("{}", serde_json::to_string(&r)?);
            } else {
                println!(
                    "{} policy ({} -> {}): {:.2} us per action at batch 1",
                    r.method, r.obs_dim, r.act_dim, r.us_per_action
                );
            }
        }
    }
    Ok(())
}
