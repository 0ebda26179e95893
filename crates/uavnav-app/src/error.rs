//! What can stop a command, in one line, by kind: the CLI prints the line
//! and exits 2 for every kind; Python raises the kind's exception
//! (`ValueError`, `OSError`, `MemoryError`, `RuntimeError`).

use uavnav_onnx::ExportError;
use uavnav_rl::config::ConfigError;
use uavnav_rl::file_error::FileError;
use uavnav_rl::trainer::TrainError;
use uavnav_rl::transfer::TransferError;
use uavnav_study::StudyError;

#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// Bad input: what, which value, what is allowed.
    #[error("{0}")]
    Invalid(String),
    /// A file that cannot be read or written, or is damaged.
    #[error("{0}")]
    File(String),
    /// Not enough memory for what the settings ask.
    #[error("{0}")]
    Memory(String),
    /// A run whose numbers stopped being finite, a failed figure, a job
    /// that failed.
    #[error("{0}")]
    Failed(String),
}

pub type Result<T, E = AppError> = std::result::Result<T, E>;

impl From<FileError> for AppError {
    fn from(e: FileError) -> Self {
        AppError::File(e.to_string())
    }
}

impl From<ConfigError> for AppError {
    fn from(e: ConfigError) -> Self {
        AppError::Invalid(e.to_string())
    }
}

impl From<uavnav_sim::ScenarioError> for AppError {
    fn from(e: uavnav_sim::ScenarioError) -> Self {
        AppError::Invalid(e.to_string())
    }
}

impl From<TrainError> for AppError {
    fn from(e: TrainError) -> Self {
        let line = e.to_string();
        match e {
            TrainError::File(_) => AppError::File(line),
            TrainError::Scenario(_) | TrainError::Exists(_) | TrainError::Config(_) => AppError::Invalid(line),
            TrainError::Diverged { .. } => AppError::Failed(line),
            TrainError::Memory(_) => AppError::Memory(line),
        }
    }
}

impl From<TransferError> for AppError {
    fn from(e: TransferError) -> Self {
        match e {
            TransferError::Train(t) => t.into(),
            TransferError::File(f) => f.into(),
            TransferError::Invalid(m) => AppError::Invalid(m),
        }
    }
}

impl From<StudyError> for AppError {
    fn from(e: StudyError) -> Self {
        let line = e.to_string();
        match e {
            StudyError::Io { .. } | StudyError::File(_) => AppError::File(line),
            StudyError::Train(t) => t.into(),
            StudyError::Figure(_) => AppError::Failed(line),
            StudyError::Invalid(_) | StudyError::Config(_) | StudyError::Scenario(_) => AppError::Invalid(line),
        }
    }
}

impl From<ExportError> for AppError {
    fn from(e: ExportError) -> Self {
        match e {
            ExportError::Load(t) => t.into(),
            ExportError::Invalid(m) => AppError::Invalid(m),
        }
    }
}
