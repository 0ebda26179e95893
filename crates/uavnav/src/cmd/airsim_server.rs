//! `uavnav airsim-server --scenario S [--port 41451]`: our simulator behind
//! AirSim's RPC protocol (`uavnav_airsim`), for code written against AirSim.

use anyhow::Result;
use clap::Args;

#[derive(Args)]
pub struct AirSimArgs {
    /// A built-in scenario, a scenario .toml, or a scene .json.
    #[arg(long, default_value = "nh-center")]
    pub scenario: String,
    /// Map seed for generated scenarios (default: the scenario's own map).
    #[arg(long)]
    pub seed: Option<u64>,
    /// TCP port (AirSim's is 41451; 0: any free port, printed once bound).
    #[arg(long, default_value_t = 41451)]
    pub port: u16,
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: String,
}

pub fn run(a: AirSimArgs) -> Result<()> {
    Ok(uavnav_app::airsim::serve(&a.scenario, a.seed, &a.bind, a.port, |line| eprintln!("{line}"))?)
}
