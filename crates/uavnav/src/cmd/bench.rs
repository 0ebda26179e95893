//! `uavnav bench env`: single-thread env steps per second under random actions.

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use rand::{Rng, SeedableRng};
use rand_xoshiro::SplitMix64;
use std::time::Instant;
use uavnav_sim::env::Env;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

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
        BenchCmd::Env(b) => bench_env(b),
        BenchCmd::Train(b) => bench_train(b),
        BenchCmd::Policy(b) => bench_policy(b),
    }
}

/// A tiny deterministic generator so the benchmark measures the env, not an RNG.
/// A uniform number in [−1, 1) from the top 24 bits of a draw.
fn unit(rng: &mut SplitMix64) -> f32 {
    ((rng.next_u64() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
}

fn bench_env(b: EnvBench) -> Result<()> {
    let options = uavnav_rl::config::env_options_with(&Default::default(), &b.set)?;
    let cfg = options.apply(ScenarioConfig::resolve(&b.scenario).context("--scenario")?);
    cfg.validate("--set")?;
    let mut env = UavEnv::new(&cfg)?;
    let k = env.spec().act_dim;
    let mut rng = SplitMix64::seed_from_u64(7);
    let mut action = vec![0.0f32; k];
    let mut run = |steps: u64, env: &mut UavEnv| -> Result<u64> {
        let mut episodes = 0;
        env.reset(Some(0));
        for _ in 0..steps {
            action.iter_mut().for_each(|a| *a = unit(&mut rng));
            // Forward-biased random flight, so episodes last and see obstacles.
            action[0] = 0.5 + 0.5 * action[0];
            let s = env.step(&action)?;
            if s.terminated || s.truncated {
                episodes += 1;
                env.reset(None);
            }
        }
        Ok(episodes)
    };
    run(b.steps / 10, &mut env)?;
    let t = Instant::now();
    let episodes = run(b.steps, &mut env)?;
    let secs = t.elapsed().as_secs_f64();
    let sps = b.steps as f64 / secs;
    if b.json {
        println!(
            "{}",
            serde_json::json!({ "steps_per_sec": sps, "steps": b.steps, "episodes": episodes, "scenario": cfg.name })
        );
    } else {
        println!(
            "{}: {:.0} env steps/s on one core ({} steps, {} episodes, {:.2} s)",
            cfg.name, sps, b.steps, episodes, secs
        );
    }
    Ok(())
}

fn bench_config(method: &str, scenario: &str, steps: u64) -> Result<uavnav_rl::config::RunConfig> {
    let mut t = uavnav_rl::method::base_table(method)?;
    t.insert("scenario".into(), toml_string(scenario));
    t.insert("seed".into(), toml::Value::Integer(0));
    let mut cfg = uavnav_rl::config::RunConfig::from_table(t, "benchmark")?;
    cfg.train.steps = cfg.train.learning_starts + steps + 1;
    cfg.eval.every = u64::MAX;
    Ok(cfg)
}

fn toml_string(s: &str) -> toml::Value {
    toml::Value::String(s.to_string())
}

fn bench_train(b: TrainBench) -> Result<()> {
    let cfg = bench_config(&b.method, &b.scenario, b.steps)?;
    let dir = std::env::temp_dir().join(format!("uavnav-bench-{}", std::process::id()));
    let mut trainer = uavnav_rl::trainer::Trainer::create(cfg.clone(), &dir, true)?;
    for _ in 0..cfg.train.learning_starts {
        trainer.collect_and_train()?;
    }
    let t = Instant::now();
    for _ in 0..b.steps {
        trainer.collect_and_train()?;
    }
    let secs = t.elapsed().as_secs_f64();
    std::fs::remove_dir_all(&dir).ok();
    let sps = b.steps as f64 / secs;
    if b.json {
        println!(
            "{}",
            serde_json::json!({ "steps_per_sec": sps, "steps": b.steps, "method": b.method, "scenario": b.scenario })
        );
    } else {
        println!(
            "{} on {}: {:.0} env steps/s with training ({} steps after learning starts, {:.2} s)",
            b.method, b.scenario, sps, b.steps, secs
        );
    }
    Ok(())
}

fn bench_policy(b: PolicyBench) -> Result<()> {
    use uavnav_sim::env::Env;
    let cfg = bench_config(&b.method, &b.scenario, 1)?;
    let scen = ScenarioConfig::resolve(&cfg.scenario)?;
    let mut env = UavEnv::new(&scen)?;
    let spec = env.spec().clone();
    let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(0);
    let mut agent = uavnav_rl::agent::Agent::<f32>::new(&cfg, spec.obs_dim, spec.act_dim, &mut rng);
    let obs = env.reset(Some(0)).to_vec();
    let mut out = Vec::new();
    for _ in 0..b.actions / 10 {
        agent.act_greedy(1, &obs, &mut out);
    }
    let t = Instant::now();
    for _ in 0..b.actions {
        agent.act_greedy(1, std::hint::black_box(&obs), &mut out);
    }
    let us = t.elapsed().as_secs_f64() * 1e6 / b.actions as f64;
    if b.json {
        println!("{}", serde_json::json!({ "us_per_action": us, "method": b.method, "scenario": b.scenario }));
    } else {
        println!("{} policy ({} -> {}): {:.2} us per action at batch 1", b.method, spec.obs_dim, spec.act_dim, us);
    }
    Ok(())
}
