//! Speed measurements (`uavnav bench`): env steps per second, the whole
//! training loop's steps per second, and a policy's microseconds per action.
//! Targets live here and in `bench/`, never in timed tests.

use crate::error::{AppError, Result};
use rand::{Rng, SeedableRng};
use rand_xoshiro::{SplitMix64, Xoshiro256PlusPlus};
use std::time::Instant;
use uavnav_envs::Backends;
use uavnav_rl::agent::Agent;
use uavnav_rl::config::{env_options_with, merge, parse_set, ResolvedRun, RunConfig};
use uavnav_rl::trainer::Trainer;
use uavnav_sim::{EnvFactory, Scenario};

/// A uniform number in [−1, 1) from the top 24 bits of a draw (a tiny
/// deterministic generator, so the benchmark measures the env, not an RNG).
fn unit(rng: &mut SplitMix64) -> f32 {
    ((rng.next_u64() >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
}

/// What one measurement gave.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EnvSpeed {
    pub scenario: String,
    pub steps: u64,
    pub episodes: u64,
    pub seconds: f64,
    pub steps_per_sec: f64,
}

/// Env steps per second on one core under forward-biased random actions
/// (so episodes last and see obstacles), after a warm-up of a tenth.
pub fn env(scenario: &str, set: &[String], steps: u64) -> Result<EnvSpeed> {
    let options = env_options_with(&Default::default(), set)?;
    let resolved = Scenario::resolve(scenario, &options)?;
    let mut env = Backends.make(&resolved, 1)?.remove(0);
    let mut action = vec![0.0f32; env.spec().act_dim];
    let mut rng = SplitMix64::seed_from_u64(7);
    let mut run = |steps: u64, env: &mut dyn uavnav_sim::Env| -> Result<u64> {
        let mut episodes = 0;
        env.reset(Some(0));
        for _ in 0..steps {
            action.iter_mut().for_each(|a| *a = unit(&mut rng));
            action[0] = 0.5 + 0.5 * action[0];
            let s = env.step(&action).map_err(|e| AppError::Failed(e.to_string()))?;
            if s.terminated || s.truncated {
                episodes += 1;
                env.reset(None);
            }
        }
        Ok(episodes)
    };
    run(steps / 10, env.as_mut())?;
    let t = Instant::now();
    let episodes = run(steps, env.as_mut())?;
    let seconds = t.elapsed().as_secs_f64();
    Ok(EnvSpeed {
        scenario: resolved.spec().name.clone(),
        steps,
        episodes,
        seconds,
        steps_per_sec: steps as f64 / seconds,
    })
}

/// A method's config for timing: Table 1's settings, no evaluation, long
/// enough for `steps` after learning starts.
/// The method's config on `scenario` with `--set` options (any key, as
/// `train` takes them: `env.observation="image"`, `encoder.layout=...`).
fn config(method: &str, scenario: &str, set: &[String], steps: u64) -> Result<RunConfig> {
    let mut t = uavnav_rl::method::base_table(method).map_err(|e| AppError::Invalid(e.to_string()))?;
    t.insert("scenario".into(), toml::Value::String(scenario.to_string()));
    t.insert("seed".into(), toml::Value::Integer(0));
    for s in set {
        merge(&mut t, &parse_set(s)?);
    }
    let mut cfg = RunConfig::from_table(t, "benchmark")?;
    cfg.train.steps = cfg.train.learning_starts + steps + 1;
    cfg.eval.every = u64::MAX;
    Ok(cfg)
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct TrainSpeed {
    pub method: String,
    pub scenario: String,
    pub steps: u64,
    pub seconds: f64,
    pub steps_per_sec: f64,
}

/// The whole training loop (env step and updates) in steps per second,
/// timed over `steps` after learning starts, in a scratch run directory.
pub fn train(method: &str, scenario: &str, set: &[String], steps: u64) -> Result<TrainSpeed> {
    let run = ResolvedRun::new(config(method, scenario, set, steps)?)?;
    let learning_starts = run.config().train.learning_starts;
    let dir = std::env::temp_dir().join(format!("uavnav-bench-{}", std::process::id()));
    let mut trainer = Trainer::create(run, &dir, true, &Backends)?;
    let timed = (|| {
        for _ in 0..learning_starts {
            trainer.collect_and_train()?;
        }
        let t = Instant::now();
        for _ in 0..steps {
            trainer.collect_and_train()?;
        }
        Ok::<f64, uavnav_rl::trainer::TrainError>(t.elapsed().as_secs_f64())
    })();
    drop(trainer);
    std::fs::remove_dir_all(&dir).ok();
    let seconds = timed?;
    Ok(TrainSpeed {
        method: method.into(),
        scenario: scenario.into(),
        steps,
        seconds,
        steps_per_sec: steps as f64 / seconds,
    })
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct PolicySpeed {
    pub method: String,
    pub scenario: String,
    pub obs_dim: usize,
    pub act_dim: usize,
    pub us_per_action: f64,
}

/// A freshly initialised policy's microseconds per action at batch 1, as
/// onboard inference runs it.
pub fn policy(method: &str, scenario: &str, set: &[String], actions: u64) -> Result<PolicySpeed> {
    let run = ResolvedRun::new(config(method, scenario, set, 1)?)?;
    let mut env = Backends.make(run.scenario(), 1)?.remove(0);
    let spec = env.spec().clone();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
    let net = run.config().net_spec(&spec)?;
    let mut agent = Agent::<f32>::new(run.config(), &net, &mut rng);
    let obs = env.reset(Some(0)).to_vec();
    let mut out = Vec::new();
    for _ in 0..actions / 10 {
        agent.act_greedy(1, &obs, &mut out);
    }
    let t = Instant::now();
    for _ in 0..actions {
        agent.act_greedy(1, std::hint::black_box(&obs), &mut out);
    }
    let us_per_action = t.elapsed().as_secs_f64() * 1e6 / actions as f64;
    Ok(PolicySpeed {
        method: method.into(),
        scenario: scenario.into(),
        obs_dim: spec.obs_dim,
        act_dim: spec.act_dim,
        us_per_action,
    })
}
