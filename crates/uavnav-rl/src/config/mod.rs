//! The resolved configuration of a run, written to `RUN_DIR/config.toml`:
//! the method's four switches and one section per part of the system —
//! `[train]` (the loop and Table 1's shared settings), `[sac]`, `[td3]`
//! (also DDPG's), `[per]`, `[dpca]`, `[encoder]` (an image's), `[eval]`, `[arf]`, and `[env]` (options
//! of the environment). The defaults live in `configs/methods.toml` alone;
//! `Option` fields are the ones whose default is computed from the task.
//!
//! Runs written before the sections existed (one flat `[train]`) still load:
//! `legacy` moves their keys to where they live now. A config travels with
//! its scenario resolved (`ResolvedRun`).

mod error;
mod legacy;
mod request;
mod resolved;
mod run_config;
mod validate;

pub use error::ConfigError;
pub use request::{apply_set, env_options_with, merge, parse_set, RunRequest};
pub use resolved::ResolvedRun;
pub use run_config::{
    ArfConfig, DpcaSection, EncoderLayout, EncoderSection, EvalSection, PerSection, ReplayKind, RewardKind, RunConfig,
    SacSection, Td3Section, TrainConfig,
};
pub use validate::limits;
