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
//! - `server`: the calls, and the TCP server.

#![deny(clippy::unwrap_used)]

pub mod args;
pub mod frames;
pub mod rpc;
pub mod server;
pub mod types;
pub mod vehicle;
