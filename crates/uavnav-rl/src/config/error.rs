//! What is wrong with a configuration, in one line.

use crate::method::UnknownMethod;

/// A configuration that cannot run, in one line.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ConfigError {
    #[error(transparent)]
    UnknownMethod(#[from] UnknownMethod),
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    Invalid { field: String, value: String, allowed: String },
    #[error("--set {0}: expected key=value, e.g. train.lr=1e-3")]
    BadSet(String),
    #[error("--config {path}: {message}")]
    ConfigFile { path: String, message: String },
    #[error("--scenario: {0}")]
    Scenario(String),
}
