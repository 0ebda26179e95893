//! `uavnav eval RUN_DIR` (a trained policy), `uavnav eval RUN_DIR
//! --scenario S --set env.KEY=VALUE` (the policy flown elsewhere, results
//! under `RUN_DIR/transfer/NAME/`) or `uavnav eval --policy P --scenario S`
//! (a classical controller), on the fixed test set.

use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::PathBuf;
use uavnav_rl::evaluate::Greedy;
use uavnav_rl::trainer::load_policy;
use uavnav_rl::transfer::{self, Target};
use uavnav_sim::heuristics;
use uavnav_sim::rollout::{evaluate, Episode, Summary, TEST_SEED_BASE};
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

#[derive(Args)]
pub struct EvalArgs {
    /// A run directory to evaluate (its newest checkpoint, or its
    /// model.safetensors where it keeps none, as published runs).
    pub run_dir: Option<PathBuf>,
    /// Instead of a run: a built-in controller (straight, straight-high, apf).
    #[arg(long)]
    pub policy: Option<String>,
    /// A built-in scenario, a scenario .toml or a scene .json: with --policy,
    /// where it flies; with a run, where the run's policy flies instead of
    /// its own scenario.
    #[arg(long)]
    pub scenario: Option<String>,
    /// With a run: an env option over the run's own, e.g. --set
    /// env.wind_mean=[2,0,0] (repeatable; env.KEY only).
    #[arg(long = "set", value_name = "env.KEY=VALUE")]
    pub set: Vec<String>,
    /// With --scenario or --set: the name of the results' directory under
    /// RUN_DIR/transfer/ (default: made from the scenario and settings).
    #[arg(long)]
    pub name: Option<String>,
    /// Test episodes (seeds 1000000, 1000001, ...).
    #[arg(long, default_value_t = 50)]
    pub episodes: usize,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
}

fn report(label: &str, scenario: &str, s: &Summary, json: bool) -> Result<()> {
    if json {
        println!("{}", serde_json::to_string(s)?);
    } else {
        println!("{label} on {scenario} ({} test episodes)", s.episodes);
        println!("  success rate        {:.3}", s.success_rate);
        println!("  collision rate      {:.3}", s.collision_rate);
        println!("  out-of-bounds rate  {:.3}", s.out_of_bounds_rate);
        println!("  timeout rate        {:.3}", s.timeout_rate);
        println!("  avg episode length  {:.1}", s.avg_episode_length);
        println!("  normalized return   {:.3}", s.normalized_return);
    }
    Ok(())
}

pub fn run(a: EvalArgs) -> Result<()> {
    if a.episodes == 0 {
        bail!("--episodes = 0 is not allowed: expected a whole number >= 1");
    }
    let seeds = (0..a.episodes as u64).map(|i| TEST_SEED_BASE + i);
    match (&a.run_dir, &a.policy) {
        (Some(dir), None) if a.scenario.is_some() || !a.set.is_empty() => {
            let target =
                Target { scenario: a.scenario.clone(), set: a.set.clone(), name: a.name.clone(), episodes: a.episodes };
            let (out, r) = transfer::run(dir, &target)?;
            report(
                &format!("{} (seed {}, trained on {})", r.method, r.seed, r.trained_on),
                &r.scenario,
                &r.summary,
                a.json,
            )?;
            if !a.json {
                println!("  written to          {}", out.display());
            }
            Ok(())
        }
        (Some(dir), None) => {
            if a.name.is_some() {
                bail!("--name goes with --scenario or --set (a run evaluated where it trained writes eval_episodes.jsonl)");
            }
            let (cfg, mut agent, source) = load_policy(dir)?;
            if !a.json {
                println!("policy from {source}");
            }
            let mut env = uavnav_rl::envs::make_envs(&cfg.scenario, &cfg.env, 1)?.remove(0);
            let episodes = evaluate(env.as_mut(), &mut Greedy::new(&mut agent), seeds, true)
                .with_context(|| format!("{}", dir.display()))?;
            write_episodes(dir, &episodes)?;
            report(
                &format!("{} (seed {})", cfg.method, cfg.seed),
                &env.spec().name.clone(),
                &Summary::of(&episodes),
                a.json,
            )
        }
        (None, Some(policy)) => {
            if !a.set.is_empty() || a.name.is_some() {
                bail!("--set and --name go with a run directory");
            }
            let Some(scen) = &a.scenario else { bail!("--policy needs --scenario") };
            let cfg = ScenarioConfig::resolve(scen).context("--scenario")?;
            let Some(mut p) = heuristics::by_name(policy, &cfg) else {
                bail!("--policy = {policy}: unknown controller; allowed are {}", heuristics::NAMES.join(", "));
            };
            let mut env = UavEnv::new(&cfg)?;
            let episodes = evaluate(&mut env, p.as_mut(), seeds, false)?;
            report(&format!("policy {policy}"), &cfg.name, &Summary::of(&episodes), a.json)
        }
        (Some(_), Some(_)) => bail!("give either a run directory or --policy, not both"),
        (None, None) => bail!("nothing to evaluate: give a run directory, or --policy P --scenario S"),
    }
}

/// Per-episode outcomes with trajectories, next to the run's own files.
fn write_episodes(dir: &std::path::Path, episodes: &[Episode]) -> Result<()> {
    let text = uavnav_rl::jsonl::lines(episodes);
    let path = dir.join("eval_episodes.jsonl");
    uavnav_sim::scene::file::write_atomic(&path, text.as_bytes())
        .with_context(|| format!("cannot write {}", path.display()))
}
