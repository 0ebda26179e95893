//! `uavnav-study`: whole studies of the learners — every (arm, seed) run
//! of a study file (`study`, its `grid` of settings around the defaults,
//! `runner`), and the statistical report with its
//! figures, built from the run directories alone (`report`, with `metric`,
//! `stats`, `interval`, `compare`, `permutation`, `multiplicity`,
//! `equivalence`, `power` and `figures`). The CLI and the
//! Python package both drive studies through it.

#![deny(clippy::unwrap_used)]

pub mod bootstrap_test;
pub mod compare;
pub mod conditions;
pub mod contrasts;
pub mod controllers;
pub mod equivalence;
pub mod error;
pub mod factor_figure;
pub mod figures;
pub mod grid;
pub mod grid_report;
pub mod grid_summary;
pub mod improvement;
pub mod interval;
pub mod map_figures;
pub mod metric;
pub mod multiplicity;
pub mod permutation;
pub mod plan;
pub mod polyline;
pub mod power;
pub mod precision;
pub mod replay;
pub mod replay_page;
pub mod report;
pub mod results;
pub mod runner;
pub mod shared;
pub mod stats;
pub mod study;
pub mod summary;
pub mod tables;
pub mod test_condition;

pub use error::StudyError;
pub use plan::Plan;
pub use study::{Job, Study};
