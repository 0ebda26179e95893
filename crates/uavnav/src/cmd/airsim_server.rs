//! `uavnav airsim-server --scenario S [--port 41451]`: our simulator behind
//! AirSim's RPC protocol (`uavnav_airsim`), for code written against AirSim.

use anyhow::Result;
use clap::Args;
use uavnav_app::airsim::Limits;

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
    /// The longest request in bytes; a longer one ends its connection.
    #[arg(long, default_value_t = Limits::default().max_request_bytes)]
    pub max_request_bytes: u64,
    /// The most images one simGetImages call may ask for.
    #[arg(long, default_value_t = Limits::default().max_images)]
    pub max_images: usize,
}

pub fn run(a: AirSimArgs) -> Result<()> {
    let limits = Limits { max_request_bytes: a.max_request_bytes, max_images: a.max_images };
    Ok(uavnav_app::airsim::serve(&a.scenario, a.seed, &a.bind, a.port, limits, |line| eprintln!("{line}"))?)
}
