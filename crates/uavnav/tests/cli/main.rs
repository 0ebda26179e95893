//! The `uavnav` binary end to end, every test in one test binary (one link
//! instead of ten): what users script against, bad input, damaged files,
//! kills and signals, locks, studies. `common` holds what they share.

mod common;

mod airsim;
mod bad_input;
mod betaflight;
mod commands;
mod damaged;
mod divergence;
mod experiment;
mod grid_study;
mod kill;
mod locks;
mod output_dir;
mod signals;
mod test_conditions;
