//! `uavnav-study`: whole studies of the learners — every (method, seed) run
//! of a study file (`study`, `runner`), and the statistical report with its
//! figures, built from the run directories alone (`report`, with `metric`,
//! `stats`, `interval`, `compare`, `power` and `figures`). The CLI and the
//! Python package both drive studies through it.

#![deny(clippy::unwrap_used)]

pub mod compare;
pub mod error;
pub mod figures;
pub mod interval;
pub mod metric;
pub mod power;
pub mod report;
pub mod runner;
pub mod stats;
pub mod study;
pub mod summary;
pub mod tables;

pub use error::StudyError;
pub use study::{Job, Study};
