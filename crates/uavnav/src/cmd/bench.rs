//! `uavnav bench env`: single-thread env steps per second under random actions.

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::time::Instant;
use uavnav_sim::env::{Env, UavEnv};
use uavnav_sim::ScenarioConfig;

#[derive(Subcommand)]
pub enum BenchCmd {
    /// Env steps per second on one core, random actions, full sensor.
    Env(EnvBench),
}

#[derive(Args)]
pub struct EnvBench {
    #[arg(long)]
    pub scenario: String,
    /// Steps to time (after a warm-up of a tenth as many).
    #[arg(long, default_value_t = 1_000_000)]
    pub steps: u64,
    /// Print `{"steps_per_sec": ...}`.
    #[arg(long)]
    pub json: bool,
}

pub fn run(c: BenchCmd) -> Result<()> {
    match c {
        BenchCmd::Env(b) => bench_env(b),
    }
}

/// A tiny deterministic generator so the benchmark measures the env, not an RNG.
struct SplitMix(u64);
impl SplitMix {
    fn next_unit(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }
}

fn bench_env(b: EnvBench) -> Result<()> {
    let cfg = ScenarioConfig::resolve(&b.scenario).context("--scenario")?;
    let mut env = UavEnv::new(&cfg)?;
    let k = env.spec().act_dim;
    let mut rng = SplitMix(7);
    let mut action = vec![0.0f32; k];
    let mut run = |steps: u64, env: &mut UavEnv| -> Result<u64> {
        let mut episodes = 0;
        env.reset(Some(0));
        for _ in 0..steps {
            action.iter_mut().for_each(|a| *a = rng.next_unit());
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
