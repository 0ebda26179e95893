//! `uavnav._native`: the Rust side of the Python package `uavnav`. The
//! Gymnasium classes themselves are thin Python (python/uavnav/envs.py) over
//! these types, so that the env API is Gymnasium's own base classes.
//!
//! Errors cross as Python exceptions: bad input is `ValueError`, a file
//! problem is `OSError`, anything else `RuntimeError`; never a panic.

mod env;
mod policy;
mod study;
mod train;
mod vec_env;
mod weights;

use pyo3::prelude::*;

/// The outcome codes that `NativeVecEnv.step` returns, in code order.
pub const OUTCOMES: [uavnav_sim::Outcome; 5] = {
    use uavnav_sim::Outcome::*;
    [Running, Success, Collision, OutOfBounds, Timeout]
};

pub fn outcome_code(o: uavnav_sim::Outcome) -> u8 {
    OUTCOMES.iter().position(|&x| x == o).expect("every outcome has a code") as u8
}

pub fn value_error(e: impl std::fmt::Display) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(e.to_string())
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<env::NativeEnv>()?;
    m.add_class::<vec_env::NativeVecEnv>()?;
    m.add_class::<policy::NativePolicy>()?;
    m.add_function(wrap_pyfunction!(train::train, m)?)?;
    m.add_function(wrap_pyfunction!(train::resume, m)?)?;
    m.add_function(wrap_pyfunction!(policy::load_policy, m)?)?;
    m.add_function(wrap_pyfunction!(study::studies, m)?)?;
    m.add_function(wrap_pyfunction!(study::run_study, m)?)?;
    m.add_function(wrap_pyfunction!(study::report, m)?)?;
    m.add_function(wrap_pyfunction!(study::view, m)?)?;
    m.add_function(wrap_pyfunction!(policy::transfer, m)?)?;
    m.add_function(wrap_pyfunction!(study::list_jobs, m)?)?;
    m.add_function(wrap_pyfunction!(study::run_job, m)?)?;
    m.add_function(wrap_pyfunction!(study::prepare_study, m)?)?;
    m.add_function(wrap_pyfunction!(weights::run_tensors, m)?)?;
    m.add("OUTCOMES", OUTCOMES.iter().map(|o| o.as_str()).collect::<Vec<_>>())?;
    m.add("REWARD_TERMS", env::TERM_NAMES.to_vec())?;
    m.add("METHODS", uavnav_rl::method::names())?;
    Ok(())
}
