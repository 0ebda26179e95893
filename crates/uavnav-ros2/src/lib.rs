//! `uavnav-ros2`: a ROS 2 node that flies a trained policy, and our
//! simulator as a ROS 2 world, over a pure-Rust DDS (`ros2-client` on RustDDS): no ROS installation.
//!
//! - `msgs`: the ROS 2 messages as serde records (CDR on the wire), and
//!   their `.msg` definitions for bags.
//! - `frames`: REP 103/105's ENU and FLU, ours, PX4's NED.
//! - `camera`: a depth camera's image resampled onto the trained pinhole.
//! - `depth_image`: an `Image` message as metres, checked against its header.
//! - `front_end`: the node's inputs as the policy's observation.
//! - `inputs`: odometry and goal messages checked before they are kept.
//! - `control`: one control step — fly the policy's command, or hover.
//! - `setpoint`: a command as a `TwistStamped` (ENU) and PX4's pair (NED).
//! - `topics`: topic names and QoS profiles.
//! - `dds`: topics, readers and writers over `ros2-client`; the drop log.
//! - `node`: the node's loop over DDS, with its watchdog and lockstep.
//! - `world_msgs`: an env's state as the world's messages; a setpoint as a command.
//! - `bag`: a rosbag2 recording (MCAP and its metadata).
//! - `world`: `uavnav ros2 sim`, our simulator as a ROS 2 world.

#![deny(clippy::unwrap_used)]

pub mod bag;
pub mod camera;
pub mod control;
pub mod dds;
pub mod depth_image;
pub mod frames;
pub mod front_end;
pub mod inputs;
pub mod msgs;
pub mod node;
pub mod setpoint;
pub mod topics;
pub mod world;
mod world_io;
pub mod world_msgs;
