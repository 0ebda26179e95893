//! What can stop a study, its report or a figure, in one line.

use std::path::{Path, PathBuf};
use uavnav_rl::config::ConfigError;
use uavnav_rl::file_error::FileError;
use uavnav_rl::trainer::TrainError;

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A study file or request that cannot run: what, which value, what is allowed.
    #[error("{0}")]
    Invalid(String),
    #[error("{}: {message}", path.display())]
    Io { path: PathBuf, message: String },
    #[error(transparent)]
    File(#[from] FileError),
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error(transparent)]
    Train(#[from] TrainError),
    #[error(transparent)]
    Scenario(#[from] uavnav_sim::ScenarioError),
    #[error("{0}")]
    Figure(String),
}

pub type Result<T, E = StudyError> = std::result::Result<T, E>;

pub fn io(path: &Path, message: impl Into<String>) -> StudyError {
    StudyError::Io { path: path.to_path_buf(), message: message.into() }
}
