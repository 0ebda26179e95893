//! The one error every record file of a run gives: which file (and line, in
//! a log), and what is wrong with it, in one line.

use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error, PartialEq)]
#[error("{}{}: {message}", path.display(), line.map_or(String::new(), |n| format!(" line {n}")))]
pub struct FileError {
    pub path: PathBuf,
    /// The 1-based line of a JSON-lines log.
    pub line: Option<usize>,
    pub message: String,
}

pub fn err(path: &Path, message: impl Into<String>) -> FileError {
    FileError { path: path.to_path_buf(), line: None, message: message.into() }
}

/// A TensorBoard file is one of a run's record files too.
impl From<uavnav_tensorboard::EventError> for FileError {
    fn from(e: uavnav_tensorboard::EventError) -> Self {
        FileError { path: e.path, line: None, message: e.message }
    }
}
