//! A scenario flown in a running AirSim (or Colosseum, Cosys-AirSim, or
//! `uavnav airsim-server`) instead of our simulator: the `[airsim]` table of
//! a scenario file. The scenario's map then only declares, for the server's
//! map, the start, the goal region and the workspace (and the obstacles, if
//! known, which the goal draw keeps clear of); the vehicle's motion, depth
//! images and collisions are the server's. The env is `uavnav-airsim`'s.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AirSimServer {
    #[serde(default = "default_host")]
    pub host: String,
    /// AirSim's RPC port.
    #[serde(default = "default_port")]
    pub port: u16,
    /// The vehicle's name in the server's settings; "" is its default one.
    #[serde(default)]
    pub vehicle: String,
    /// The camera whose depth image is the sensor.
    #[serde(default = "default_camera")]
    pub camera: String,
    #[serde(default)]
    pub image: DepthEncoding,
    #[serde(default)]
    pub motion: RemoteMotion,
    /// Seconds to wait for the server to answer a call.
    #[serde(default = "default_timeout")]
    pub timeout: f64,
}

/// How the depth image crosses the wire.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DepthEncoding {
    /// `DepthPlanar` as floats (metres): the band risks exactly.
    #[default]
    Float,
    /// `DepthVis` as 8-bit pixels (255 at the camera's range), as the paper's
    /// code base reads it: risks to within the quantisation step 1/255.
    Vis8,
}

/// How a step moves the vehicle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RemoteMotion {
    /// Our kinematics (Eq. 17), then `simSetVehiclePose` to the new pose, as
    /// the paper's code base does; the server's clock does not advance.
    #[default]
    Teleport,
    /// The server paused; `moveByVelocityBodyFrameAsync` for one control
    /// period, run by `simContinueForTime`: the server's own motion.
    Velocity,
}

fn default_host() -> String {
    "127.0.0.1".into()
}
fn default_port() -> u16 {
    41451
}
fn default_camera() -> String {
    "front_center".into()
}
fn default_timeout() -> f64 {
    30.0
}

impl AirSimServer {
    /// The first field that is not allowed: (field, value, what is allowed).
    pub fn invalid_field(&self) -> Option<(&'static str, String, &'static str)> {
        if self.host.trim().is_empty() {
            return Some(("airsim.host", format!("{:?}", self.host), "a host name or address"));
        }
        if self.port == 0 {
            return Some(("airsim.port", "0".into(), "a port in 1..=65535"));
        }
        if !(self.timeout.is_finite() && self.timeout > 0.0) {
            return Some(("airsim.timeout", self.timeout.to_string(), "seconds > 0"));
        }
        None
    }
}
