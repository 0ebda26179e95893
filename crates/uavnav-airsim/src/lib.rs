//! `uavnav-airsim`: AirSim's RPC protocol (msgpack-RPC, as the official
//! `airsim` Python client 1.8.1 speaks it) answered by our simulator, so
//! that code written against AirSim runs headless against our scenes.
//!
//! - `rpc`: the msgpack-RPC messages on a stream (`rmpv` values).
//! - `args`: a call's arguments as typed values, and answer records.
//! - `types`: AirSim's records (`Vector3r`, `Pose`, `CollisionInfo`, ...)
//!   with AirSim's own field names.
//! - `frames`: AirSim's NED frame and quaternions against ours.
//! - `vehicle`: one multirotor under AirSim's command semantics over a
//!   `World`, on a simulated clock.
//! - `scene_image`: the shaded `Scene` image and PNG encoding.
//! - `images`: the images `simGetImages` answers.
//! - `limits`: what one request may ask (bytes, images, seconds, finite
//!   numbers), so hostile clients are refused, not served.
//! - `server`: the calls, and the TCP server.
//! - `client`: our msgpack-RPC client of an AirSim server.
//! - `airsim_env`: the paper's task flown in a running AirSim (the `airsim`
//!   env backend of a scenario with an `[airsim]` table).

#![deny(clippy::unwrap_used)]

pub mod airsim_env;
pub mod args;
pub mod client;
pub mod frames;
pub mod images;
pub mod limits;
pub mod rpc;
pub mod scene_image;
pub mod server;
pub mod types;
pub mod vehicle;
