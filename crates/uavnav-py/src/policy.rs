//! A trained policy as a Python callable: observations in, greedy actions
//! out (the deterministic action, `tanh(μ)` for SAC), as onboard inference
//! would run it.

use crate::value_error;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Mutex;
use uavnav_rl::agent::Agent;

#[pyclass(module = "uavnav._native")]
pub struct NativePolicy {
    agent: Mutex<Agent<f32>>,
    out: Vec<f32>,
    #[pyo3(get)]
    obs_dim: usize,
    #[pyo3(get)]
    act_dim: usize,
    #[pyo3(get)]
    method: String,
    #[pyo3(get)]
    scenario: String,
}

/// Loads a run's trained networks: its newest complete checkpoint, or
/// `model.safetensors` where it keeps none (published runs).
#[pyfunction]
pub fn load_policy(run_dir: PathBuf) -> PyResult<NativePolicy> {
    let (cfg, agent, _) = uavnav_rl::trainer::load_policy(&run_dir).map_err(crate::train::to_py)?;
    let spec = uavnav_sim::registry::env_spec(&cfg.scenario).map_err(value_error)?;
    let (obs_dim, act_dim) = (spec.obs_dim, agent.act_dim());
    Ok(NativePolicy {
        agent: Mutex::new(agent),
        out: Vec::new(),
        obs_dim,
        act_dim,
        method: cfg.method,
        scenario: cfg.scenario,
    })
}

#[pymethods]
impl NativePolicy {
    /// `obs`: float32, shape `(obs_dim,)` or `(n, obs_dim)`; returns actions
    /// of shape `(act_dim,)` or `(n, act_dim)`.
    fn __call__<'py>(&mut self, py: Python<'py>, obs: PyReadonlyArrayDyn<'py, f32>) -> PyResult<Bound<'py, PyAny>> {
        let shape = obs.shape().to_vec();
        let (n, d) = match shape[..] {
            [d] => (1, d),
            [n, d] => (n, d),
            _ => (0, 0),
        };
        if d != self.obs_dim || n == 0 {
            return Err(value_error(format!(
                "observations have shape {shape:?}: expected ({},) or (n, {}) with n >= 1",
                self.obs_dim, self.obs_dim
            )));
        }
        let x = obs.as_slice()?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(value_error(format!("observation value {} at flat index {i} is not finite", x[i])));
        }
        let agent = self.agent.get_mut().unwrap_or_else(|p| p.into_inner());
        agent.act_greedy(n, x, &mut self.out);
        let a = PyArray1::from_slice(py, &self.out[..n * self.act_dim]);
        Ok(if shape.len() == 1 { a.into_any() } else { a.reshape([n, self.act_dim])?.into_any() })
    }
}

/// Flies a run's policy on another scenario or with other env options
/// (`uavnav eval RUN_DIR --scenario S --set env.K=V`), with the GIL
/// released; returns the results' directory and `transfer.json` as JSON.
#[pyfunction]
#[pyo3(signature = (run_dir, scenario=None, set=Vec::new(), name=None, episodes=50))]
pub fn transfer(
    py: Python<'_>,
    run_dir: PathBuf,
    scenario: Option<String>,
    set: Vec<String>,
    name: Option<String>,
    episodes: usize,
) -> PyResult<(String, String)> {
    use uavnav_rl::transfer::{run, Target, TransferError};
    let target = Target { scenario, set, name, episodes };
    let (dir, result) = py.detach(|| run(&run_dir, &target)).map_err(|e| match e {
        TransferError::Train(t) => crate::train::to_py(t),
        TransferError::File(_) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        TransferError::Invalid(_) => value_error(e),
    })?;
    Ok((dir.display().to_string(), serde_json::to_string(&result).expect("results serialise")))
}
