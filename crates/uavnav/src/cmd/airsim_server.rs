//! `uavnav airsim-server --scenario S [--port 41451]`: our simulator behind
//! AirSim's RPC protocol (`uavnav_airsim`), for code written against AirSim.

use anyhow::{Context, Result};
use clap::Args;
use uavnav_airsim::server::{run as serve, Sim};
use uavnav_sim::ScenarioConfig;

#[derive(Args)]
pub struct AirSimArgs {
    /// A built-in scenario, a scenario .toml, or a scene .json.
    #[arg(long, default_value = "nh-center")]
    pub scenario: String,
    /// Map seed for generated scenarios (default: the scenario's own map).
    #[arg(long)]
    pub seed: Option<u64>,
    /// TCP port (AirSim's is 41451).
    #[arg(long, default_value_t = 41451)]
    pub port: u16,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: String,
}

pub fn run(a: AirSimArgs) -> Result<()> {
    let cfg = ScenarioConfig::resolve(&a.scenario)?;
    let sim = Sim::of_scenario(&cfg, a.seed)?;
    let listener = std::net::TcpListener::bind((a.bind.as_str(), a.port))
        .with_context(|| format!("cannot listen on {}:{}", a.bind, a.port))?;
    eprintln!(
        "airsim-server: {} on {}:{} (AirSim API {})",
        cfg.name,
        a.bind,
        a.port,
        uavnav_airsim::server::API_VERSION
    );
    serve(listener, sim).context("the server stopped")?;
    Ok(())
}
