//! `uavnav-app`: the application layer — train, resume, evaluate, transfer,
//! run a study, export, view, benchmark — that the `uavnav` CLI and the
//! Python package both call, so each behaves one way whichever front end
//! asks. Each function takes its stop request and its progress sink as
//! handles (no globals: the CLI's signal handler and Python's signal checks
//! set the same `uavnav_sim::Stop`), and every env comes from
//! `uavnav_envs::Backends`.

#![deny(clippy::unwrap_used)]

pub mod airsim;
pub mod bench;
pub mod error;
pub mod evaluate;
pub mod export;
pub mod policy;
#[cfg(feature = "ros2")]
pub mod ros2;
pub mod scene;
pub mod study;
pub mod train;
pub mod view;

pub use error::{AppError, Result};
pub use uavnav_envs::make as make_envs;

/// What the front ends pass in and get back, so that they need no other crate.
pub use uavnav_rl::config::{RunConfig, RunRequest};
pub use uavnav_rl::trainer::{Progress, Quiet};
pub use uavnav_rl::transfer::{Target, TransferResult};
pub use uavnav_sim::rollout::Summary;
pub use uavnav_sim::Stop;
pub use uavnav_study::runner::{Done, Silent, StudyProgress, Tally};

/// The names of the methods (`configs/methods.toml`).
pub fn methods() -> Vec<String> {
    uavnav_rl::method::names()
}
