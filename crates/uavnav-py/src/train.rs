//! `uavnav.train` and `uavnav.resume`: `uavnav_app::train` on a worker
//! thread (`stop.rs`). A signal saves a checkpoint and raises its
//! exception (`KeyboardInterrupt`), so `uavnav.resume(run_dir)` continues
//! the run; resuming a finished run returns its test result.

use crate::{json_to_py, to_py};
use pyo3::prelude::*;
use std::path::PathBuf;
use uavnav_app::train::{TrainRequest, Trained};
use uavnav_app::RunRequest;

/// The test metrics as a dict with `run_dir` (and `already_finished` for a
/// finished run resumed).
fn result(py: Python<'_>, trained: Trained) -> PyResult<Py<PyAny>> {
    let Some(summary) = trained.summary() else {
        let Trained::Interrupted { step, .. } = trained else { unreachable!("only an interrupted run has no summary") };
        return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(format!(
            "interrupted at step {step}; checkpoint saved"
        )));
    };
    let mut v = serde_json::to_value(summary).expect("summaries serialise");
    v["run_dir"] = serde_json::Value::String(trained.dir().display().to_string());
    v["already_finished"] = serde_json::Value::Bool(matches!(trained, Trained::AlreadyFinished { .. }));
    json_to_py(py, &v)
}

/// Trains one run, like `uavnav train`, and returns the final test's
/// metrics (success_rate, collision_rate, avg_episode_length,
/// normalized_return, ...) plus `run_dir`.
#[pyfunction]
#[pyo3(signature = (method, scenario, steps=None, seed=0, out=None, set=Vec::new(), config=None, force=false, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn train(
    py: Python<'_>,
    method: String,
    scenario: String,
    steps: Option<u64>,
    seed: u64,
    out: Option<PathBuf>,
    set: Vec<String>,
    config: Option<PathBuf>,
    force: bool,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let request = TrainRequest { run: RunRequest { method, scenario, seed, steps, config, set }, out, force };
    let trained =
        crate::stop::stoppable(py, progress.as_ref(), |stop, events| uavnav_app::train::train(&request, stop, events))?;
    result(py, trained.map_err(to_py)?)
}

/// Continues an interrupted run from its last checkpoint, bit-exactly; a
/// finished run's test result as it is.
#[pyfunction]
#[pyo3(signature = (run_dir, progress=None))]
pub fn resume(py: Python<'_>, run_dir: PathBuf, progress: Option<Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
    let trained = crate::stop::stoppable(py, progress.as_ref(), |stop, events| {
        uavnav_app::train::resume(&run_dir, stop, events)
    })?;
    result(py, trained.map_err(to_py)?)
}
