//! `uavnav-study`: whole studies of the learners — every (method, seed) run
//! of a study file (`study`, `runner`), and the statistical report with its
//! figures, built from the run directories alone (`report`, `stats`,
//! `figures`). The CLI and the Python package both drive studies through it.

#![deny(clippy::unwrap_used)]

pub mod error;
pub mod figures;
pub mod report;
pub mod runner;
pub mod stats;
pub mod study;

pub use error::StudyError;
pub use study::{Job, Study};
