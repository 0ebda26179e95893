//! `uavnav-rl`: the learners, over the networks of `uavnav-nn`: the policies
//! (`policy`), replay buffers (`replay`), the ARF reward-weight schedule
//! (`schedule`), SAC / TD3 / DDPG (`algo`), the method table (`method`) and
//! a run's config (`config`), the training loop (`trainer`), what a run
//! needs from the machine (`resources`), and what a run writes: its directory (`run_dir`), records (`records`, `provenance`) and
//! checkpoints (`checkpoint`). No CLI code; docs/architecture.md maps it.

#![deny(clippy::unwrap_used)]

pub mod agent;
pub mod algo;
pub mod checkpoint;
pub mod config;
pub mod evaluate;
pub mod file_error;
pub mod flight_journal;
pub mod jsonl;
pub mod lock;
pub mod method;
pub mod policy;
pub mod provenance;
pub mod records;
pub mod replay;
pub mod resources;
pub mod run_dir;
pub mod schedule;
pub mod tensor_file;
pub mod trainer;
pub mod transfer;
