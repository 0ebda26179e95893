//! Reward-weight schedules over training progress.
pub mod arf;
pub use arf::RewardSchedule;
