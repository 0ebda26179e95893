//! `uavnav-rl`: the learners. Hand-written networks (`nn`), the policies
//! (`policy`), replay buffers (`replay`), the ARF reward-weight schedule
//! (`schedule`), SAC / TD3 / DDPG (`algo`), the method table (`method`), the
//! training loop (`trainer`), evaluation and checkpoints. No CLI code.

pub mod agent;
pub mod algo;
pub mod checkpoint;
pub mod evaluate;
pub mod method;
pub mod nn;
pub mod policy;
pub mod replay;
pub mod schedule;
pub mod trainer;
