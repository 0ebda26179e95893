//! `uavnav eval --policy straight|straight-high|apf --scenario S`: the classical
//! controllers on the fixed test set.

use anyhow::{bail, Context, Result};
use clap::Args;
use uavnav_sim::env::UavEnv;
use uavnav_sim::heuristics;
use uavnav_sim::rollout::{evaluate, Summary, TEST_SEED_BASE};
use uavnav_sim::ScenarioConfig;

#[derive(Args)]
pub struct EvalArgs {
    /// A built-in controller: straight, straight-high or apf.
    #[arg(long)]
    pub policy: String,
    /// A built-in scenario (simple-avoid, nh-center), a scenario .toml or a scene .json.
    #[arg(long)]
    pub scenario: String,
    /// Test episodes (seeds 1000000, 1000001, ...).
    #[arg(long, default_value_t = 50)]
    pub episodes: usize,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: EvalArgs) -> Result<()> {
    if a.episodes == 0 {
        bail!("--episodes = 0 is not allowed: expected a whole number >= 1");
    }
    let cfg = ScenarioConfig::resolve(&a.scenario).context("--scenario")?;
    let Some(mut policy) = heuristics::by_name(&a.policy, &cfg) else {
        bail!("--policy = {}: unknown controller; allowed are {}", a.policy, heuristics::NAMES.join(", "));
    };
    let mut env = UavEnv::new(&cfg)?;
    let episodes = evaluate(&mut env, policy.as_mut(), (0..a.episodes as u64).map(|i| TEST_SEED_BASE + i), false);
    let s = Summary::of(&episodes);
    if a.json {
        println!("{}", serde_json::to_string(&s)?);
    } else {
        println!("policy {} on {} ({} test episodes)", a.policy, cfg.name, s.episodes);
        println!("  success rate        {:.3}", s.success_rate);
        println!("  collision rate      {:.3}", s.collision_rate);
        println!("  out-of-bounds rate  {:.3}", s.out_of_bounds_rate);
        println!("  timeout rate        {:.3}", s.timeout_rate);
        println!("  avg episode length  {:.1}", s.avg_episode_length);
        println!("  normalized return   {:.3}", s.normalized_return);
    }
    Ok(())
}
