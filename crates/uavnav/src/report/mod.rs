//! The statistical report of an experiment, built from run directories alone.
pub mod stats;
