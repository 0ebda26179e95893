//! `uavnav.train` and `uavnav.resume`: the Rust trainer, run with the GIL
//! released. Every 1 000 steps the trainer briefly takes the GIL back to
//! check for Ctrl-C; on one it saves a checkpoint and raises
//! `KeyboardInterrupt`, so `uavnav.resume(run_dir)` continues the run.

use crate::value_error;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use uavnav_rl::config::RunRequest;
use uavnav_rl::trainer::{Progress, RunOutcome, TrainError, Trainer};

pub fn to_py(e: TrainError) -> PyErr {
    match e {
        TrainError::File(_) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        TrainError::Scenario(_) | TrainError::Exists(_) => value_error(e),
        TrainError::Diverged { .. } => pyo3::exceptions::PyRuntimeError::new_err(e.to_string()),
        TrainError::Memory(_) => pyo3::exceptions::PyMemoryError::new_err(e.to_string()),
    }
}

/// Stops the trainer when Python has a pending signal (Ctrl-C; SIGTERM and
/// SIGHUP through the handlers `uavnav.train` sets).
struct Signals<'a> {
    stop: &'a AtomicBool,
    raised: Option<PyErr>,
}

impl Progress for Signals<'_> {
    fn step(&mut self, _step: u64, _total: u64) {
        if self.raised.is_none() {
            if let Err(e) = Python::attach(|py| py.check_signals()) {
                self.raised = Some(e);
                self.stop.store(true, Ordering::SeqCst);
            }
        }
    }
}

/// Runs `trainer` to the end and returns its test metrics as a dict.
fn drive(py: Python<'_>, mut trainer: Trainer) -> PyResult<Py<PyAny>> {
    let stop = AtomicBool::new(false);
    let mut signals = Signals { stop: &stop, raised: None };
    let outcome = py.detach(|| trainer.run(&stop, &mut signals));
    if let Some(e) = signals.raised {
        return Err(e);
    }
    match outcome.map_err(to_py)? {
        RunOutcome::Finished(summary) => {
            let mut v = serde_json::to_value(summary).expect("summaries serialise");
            v["run_dir"] = serde_json::Value::String(trainer.dir().display().to_string());
            let text = serde_json::to_string(&v).expect("json");
            Ok(py.import("json")?.call_method1("loads", (text,))?.unbind())
        }
        RunOutcome::Interrupted { step } => {
            Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(format!("interrupted at step {step}; checkpoint saved")))
        }
    }
}

/// Trains one run, like `uavnav train`, and returns the final test's
/// metrics (success_rate, collision_rate, avg_episode_length,
/// normalized_return, ...) plus `run_dir`.
#[pyfunction]
#[pyo3(signature = (method, scenario, steps=None, seed=0, out=None, set=Vec::new(), config=None, force=false))]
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
) -> PyResult<Py<PyAny>> {
    let cfg = RunRequest { method, scenario, seed, steps, config, set }.resolve().map_err(value_error)?;
    let dir = out.unwrap_or_else(|| cfg.default_dir());
    let trainer = Trainer::create(cfg, &dir, force).map_err(to_py)?;
    drive(py, trainer)
}

/// Continues an interrupted run from its last checkpoint, bit-exactly.
#[pyfunction]
pub fn resume(py: Python<'_>, run_dir: PathBuf) -> PyResult<Py<PyAny>> {
    if Trainer::is_finished(&run_dir) {
        return Err(value_error(format!("{} is finished (test.json exists); nothing to resume", run_dir.display())));
    }
    let trainer = Trainer::resume(&run_dir).map_err(to_py)?;
    drive(py, trainer)
}
