//! A trained policy as a Python callable: observations in, greedy actions
//! out (the deterministic action, `tanh(μ)` for SAC), as onboard inference
//! would run it.

use crate::{to_py, value_error};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Mutex;
use uavnav_app::policy::Policy;

#[pyclass(module = "uavnav._native")]
pub struct NativePolicy {
    policy: Mutex<Policy>,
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
    let policy = Policy::load(&run_dir).map_err(to_py)?;
    Ok(NativePolicy {
        out: Vec::new(),
        obs_dim: policy.obs_dim,
        act_dim: policy.act_dim,
        method: policy.method.clone(),
        scenario: policy.scenario.clone(),
        policy: Mutex::new(policy),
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
        let policy = self.policy.get_mut().unwrap_or_else(|p| p.into_inner());
        policy.act(n, obs.as_slice()?, &mut self.out).map_err(to_py)?;
        let a = PyArray1::from_slice(py, &self.out[..n * self.act_dim]);
        Ok(if shape.len() == 1 { a.into_any() } else { a.reshape([n, self.act_dim])?.into_any() })
    }
}

/// Flies a run's policy on another scenario or with other env options
/// (`uavnav eval RUN_DIR --scenario S --set env.K=V`) on a worker thread;
/// returns the results' directory and `transfer.json` as JSON.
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
    let target = uavnav_app::Target { scenario, set, name, episodes };
    let flown = crate::stop::stoppable(py, None, |stop, _| uavnav_app::evaluate::transfer(&run_dir, &target, stop))?
        .map_err(to_py)?;
    let Some((dir, result)) = flown else {
        return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted; nothing written"));
    };
    Ok((dir.display().to_string(), serde_json::to_string(&result).expect("results serialise")))
}
