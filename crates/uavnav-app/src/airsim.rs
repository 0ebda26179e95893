//! `uavnav airsim-server`: our simulator behind AirSim's RPC protocol
//! (`uavnav_airsim::server`), for code written against AirSim.

use crate::error::{AppError, Result};
pub use uavnav_airsim::limits::Limits;
use uavnav_airsim::server::{run, Sim, API_VERSION};
use uavnav_sim::ScenarioConfig;

/// Listens on `bind:port` (port 0: any free one) and serves, each request
/// within `limits`, until the listener fails; `ready` is told what is
/// served, and on which port, once the port is bound.
pub fn serve(
    scenario: &str,
    seed: Option<u64>,
    bind: &str,
    port: u16,
    limits: Limits,
    ready: impl FnOnce(&str),
) -> Result<()> {
    if limits.max_request_bytes < 1024 {
        let n = limits.max_request_bytes;
        return Err(AppError::Invalid(format!("--max-request-bytes = {n} is not allowed: expected at least 1024")));
    }
    if limits.max_images == 0 {
        return Err(AppError::Invalid("--max-images = 0 is not allowed: expected at least 1".into()));
    }
    let cfg = ScenarioConfig::resolve(scenario)?;
    let sim = Sim::of_scenario(&cfg, seed).map_err(|e| AppError::Invalid(e.to_string()))?.with_limits(limits);
    let listener = std::net::TcpListener::bind((bind, port))
        .map_err(|e| AppError::Invalid(format!("cannot listen on {bind}:{port}: {e}")))?;
    let port = listener.local_addr().map_or(port, |a| a.port());
    ready(&format!("airsim-server: {} on {bind}:{port} (AirSim API {API_VERSION})", cfg.name));
    run(listener, sim).map_err(|e| AppError::Failed(format!("the server stopped: {e}")))
}
