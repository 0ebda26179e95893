//! A run's trained tensors under their names, with its config, for moving a
//! policy into another framework (`uavnav.sb3.export_sb3`). The names are
//! PyTorch's (`actor.latent_pi.0.weight`, ...; `Agent::visit_state`); each
//! tensor is flat, in PyTorch's row-major `[out, in]` order. Our files keep
//! one reader: this one.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// `(config_json, source, tensors)`: the run's resolved config (as JSON), where the
/// networks were read from (`"checkpoint"`: every network with its target
/// and the optimizer moments; `"model"`: the networks and SAC's
/// temperature only, as `model.safetensors` keeps them), and the tensors.
#[pyfunction]
pub fn run_tensors(py: Python<'_>, run_dir: PathBuf) -> PyResult<(String, String, Bound<'_, PyDict>)> {
    let t = uavnav_app::policy::tensors(&run_dir).map_err(crate::to_py)?;
    let tensors = PyDict::new(py);
    for (name, v) in t.named {
        tensors.set_item(name, PyArray1::from_vec(py, v))?;
    }
    Ok((t.config, t.source.to_string(), tensors))
}
