//! `uavnav._native`: the Rust side of the Python package `uavnav`. The
//! Gymnasium classes themselves are thin Python (python/uavnav/envs.py) over
//! these types, so that the env API is Gymnasium's own base classes.
//!
//! Every call goes to `uavnav_app`, the layer the CLI calls too. Errors
//! cross as Python exceptions: bad input is `ValueError`, a file problem is
//! `OSError`, memory `MemoryError`, anything else `RuntimeError`; never a
//! panic.

mod env;
mod policy;
mod stop;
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

/// The application layer's error as the exception of its kind.
pub fn to_py(e: uavnav_app::AppError) -> PyErr {
    use uavnav_app::AppError::*;
    match e {
        Invalid(m) => pyo3::exceptions::PyValueError::new_err(m),
        File(m) => pyo3::exceptions::PyOSError::new_err(m),
        Memory(m) => pyo3::exceptions::PyMemoryError::new_err(m),
        Failed(m) => pyo3::exceptions::PyRuntimeError::new_err(m),
    }
}

/// A JSON value as the Python object `json.loads` makes of it.
pub fn json_to_py(py: Python<'_>, v: &serde_json::Value) -> PyResult<Py<PyAny>> {
    let text = serde_json::to_string(v).expect("json values serialise");
    Ok(py.import("json")?.call_method1("loads", (text,))?.unbind())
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
    m.add("METHODS", uavnav_app::methods())?;
    Ok(())
}
