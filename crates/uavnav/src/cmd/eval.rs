//! `uavnav eval RUN_DIR` (a trained policy) or `uavnav eval --policy P
//! --scenario S` (a classical controller), on the fixed test set.

use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::PathBuf;
use uavnav_rl::evaluate::Greedy;
use uavnav_rl::trainer::load_agent;
use uavnav_sim::heuristics;
use uavnav_sim::rollout::{evaluate, Episode, Summary, TEST_SEED_BASE};
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

#[derive(Args)]
pub struct EvalArgs {
    /// A run directory to evaluate (its newest checkpoint).
    pub run_dir: Option<PathBuf>,
    /// Instead of a run: a built-in controller (straight, straight-high, apf).
    #[arg(long)]
    pub policy: Option<String>,
    /// With --policy: a built-in scenario, a scenario .toml or a scene .json.
    #[arg(long)]
    pub scenario: Option<String>,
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
        (Some(dir), None) => {
            if a.scenario.is_some() {
                bail!("--scenario goes with --policy; a run is evaluated on its own scenario");
            }
            let (cfg, mut agent) = load_agent(dir)?;
            let mut env = uavnav_sim::registry::make_envs(&cfg.scenario, &cfg.env, 1)?.remove(0);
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
