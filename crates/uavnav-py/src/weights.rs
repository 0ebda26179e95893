//! A run's trained tensors under their names, with its config, for moving a
//! policy into another framework (`uavnav.sb3.export_sb3`). The names are
//! PyTorch's (`actor.latent_pi.0.weight`, ...; `Agent::visit_state`); each
//! tensor is flat, in PyTorch's row-major `[out, in]` order. Our files keep
//! one reader: this one.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use uavnav_rl::checkpoint::PolicySource;

/// `(config_json, source, tensors)`: the run's resolved config (as JSON), where the
/// networks were read from (`"checkpoint"`: every network with its target
/// and the optimizer moments; `"model"`: the networks and SAC's
/// temperature only, as `model.safetensors` keeps them), and the tensors.
#[pyfunction]
pub fn run_tensors(py: Python<'_>, run_dir: PathBuf) -> PyResult<(String, String, Bound<'_, PyDict>)> {
    let (cfg, mut agent, source) = uavnav_rl::trainer::load_policy(&run_dir).map_err(crate::train::to_py)?;
    let tensors = PyDict::new(py);
    let mut failure = None;
    let mut put = |name: &str, v: &mut Vec<f32>| {
        if let Err(e) = tensors.set_item(name, PyArray1::from_slice(py, v)) {
            failure.get_or_insert(e);
        }
    };
    let kind = match source {
        PolicySource::Checkpoint(_) => {
            agent.visit_state(&mut put);
            "checkpoint"
        }
        PolicySource::Model(_) => {
            agent.visit_model(&mut put);
            "model"
        }
    };
    match failure {
        Some(e) => Err(e),
        None => Ok((serde_json::to_string(&cfg).map_err(crate::value_error)?, kind.to_string(), tensors)),
    }
}
