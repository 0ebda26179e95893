//! `uavnav eval RUN_DIR` (a trained policy), `uavnav eval RUN_DIR
//! --scenario S --set env.KEY=VALUE` (the policy flown elsewhere, results
//! under `RUN_DIR/transfer/NAME/`) or `uavnav eval --policy P --scenario S`
//! (a classical controller), on the fixed test set.

use anyhow::{bail, Result};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
use uavnav_app::evaluate;
use uavnav_app::{Stop, Summary, Target};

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
    /// Test episodes (seeds 1000000, 1000001, ...), at most 10000.
    #[arg(long, default_value_t = 50)]
    pub episodes: usize,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The metrics of flown episodes, as a table or (`json`) one line.
pub fn report(label: &str, scenario: &str, s: &Summary, json: bool) -> Result<()> {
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

pub fn run(a: EvalArgs, stop: &Stop) -> Result<ExitCode> {
    let interrupted = || {
        eprintln!("interrupted; nothing written");
        Ok(ExitCode::from(130))
    };
    match (&a.run_dir, &a.policy) {
        (Some(dir), None) if a.scenario.is_some() || !a.set.is_empty() => {
            let target =
                Target { scenario: a.scenario.clone(), set: a.set.clone(), name: a.name.clone(), episodes: a.episodes };
            let Some((out, r)) = evaluate::transfer(dir, &target, stop)? else { return interrupted() };
            report(
                &format!("{} (seed {}, trained on {})", r.method, r.seed, r.trained_on),
                &r.scenario,
                &r.summary,
                a.json,
            )?;
            if !a.json {
                println!("  written to          {}", out.display());
            }
        }
        (Some(dir), None) => {
            if a.name.is_some() {
                bail!("--name goes with --scenario or --set (a run evaluated where it trained writes eval_episodes.jsonl)");
            }
            let Some(r) = evaluate::retest(dir, a.episodes, stop)? else { return interrupted() };
            if !a.json {
                println!("policy from {}", r.source);
            }
            report(&format!("{} (seed {})", r.method, r.seed), &r.scenario, &r.summary, a.json)?;
        }
        (None, Some(policy)) => {
            if !a.set.is_empty() || a.name.is_some() {
                bail!("--set and --name go with a run directory");
            }
            let Some(scen) = &a.scenario else { bail!("--policy needs --scenario") };
            let Some((name, summary)) = evaluate::controller(policy, scen, a.episodes, stop)? else {
                return interrupted();
            };
            report(&format!("policy {policy}"), &name, &summary, a.json)?;
        }
        (Some(_), Some(_)) => bail!("give either a run directory or --policy, not both"),
        (None, None) => bail!("nothing to evaluate: give a run directory, or --policy P --scenario S"),
    }
    Ok(ExitCode::SUCCESS)
}
