//! N environments stepped in Rust per call, for Gymnasium's vector API:
//! one call steps all of them (with the GIL released) and returns whole
//! arrays, so there is no per-env Python loop.

use crate::env::{check_size, image, reward, term_values};
use crate::{outcome_code, value_error};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::sync::Mutex;
use uavnav_sim::vec_env::VecEnv;
use uavnav_sim::Env;

/// The most envs one vector env may hold (each UAV env is a few KB beside
/// their shared world; a typo should not allocate the machine).
const MAX_ENVS: usize = 4096;

#[pyclass(module = "uavnav._native")]
pub struct NativeVecEnv {
    v: Mutex<VecEnv<Box<dyn Env>>>,
    obs_dim: usize,
    act_dim: usize,
}

type StepArrays<'py> = (
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<u8>>,
    Bound<'py, PyArray2<f64>>,
);

fn rows<'py, T: numpy::Element + Copy>(
    py: Python<'py>,
    data: &[T],
    n: usize,
    d: usize,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    PyArray1::from_slice(py, data).reshape([n, d])
}

impl NativeVecEnv {
    fn v(&mut self) -> &mut VecEnv<Box<dyn Env>> {
        self.v.get_mut().unwrap_or_else(|p| p.into_inner())
    }
}

#[pymethods]
impl NativeVecEnv {
    /// `num_envs` copies of `scenario` (UAV envs share one world).
    #[new]
    #[pyo3(signature = (scenario, num_envs, seed=0, options="{}"))]
    fn new(scenario: &str, num_envs: usize, seed: u64, options: &str) -> PyResult<Self> {
        if num_envs == 0 || num_envs > MAX_ENVS {
            return Err(value_error(format!(
                "num_envs = {num_envs} is not allowed: expected a whole number in [1, {MAX_ENVS}]"
            )));
        }
        let options = crate::env::env_options(options)?;
        let envs = uavnav_app::make_envs(scenario, &options, num_envs).map_err(value_error)?;
        let (obs_dim, act_dim) = (envs[0].spec().obs_dim, envs[0].spec().act_dim);
        Ok(NativeVecEnv { v: Mutex::new(VecEnv::new(envs, seed)), obs_dim, act_dim })
    }

    #[getter]
    fn num_envs(&mut self) -> usize {
        self.v().len()
    }

    /// Seeds `seed, seed + 1, ...`, or each env's own stream for `None`.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let (n, d) = (self.v().len(), self.obs_dim);
        let v = self.v();
        v.reset(seed);
        rows(py, v.observations(), n, d)
    }

    /// Steps every env with its row of `actions` (shape `num_envs × act_dim`);
    /// finished envs reset at once (Gymnasium's same-step autoreset).
    /// Returns `(obs, rewards, terminated, truncated, final_obs, outcome
    /// codes, reward terms)`.
    fn step<'py>(&mut self, py: Python<'py>, actions: PyReadonlyArray2<'py, f32>) -> PyResult<StepArrays<'py>> {
        let (n, d, k) = (self.v().len(), self.obs_dim, self.act_dim);
        let shape = actions.shape();
        if shape != [n, k] {
            return Err(value_error(format!("actions have shape {shape:?}, the vector env expects [{n}, {k}]")));
        }
        let a = actions.as_slice()?;
        let v = self.v();
        py.detach(|| v.step(a)).map_err(value_error)?;
        let rewards: Vec<f64> = v.terms.iter().map(reward).collect();
        let codes: Vec<u8> = v.outcomes.iter().map(|&o| outcome_code(o)).collect();
        let terms: Vec<f64> = v.terms.iter().flat_map(term_values).collect();
        Ok((
            rows(py, v.observations(), n, d)?,
            PyArray1::from_vec(py, rewards),
            PyArray1::from_slice(py, &v.terminated),
            PyArray1::from_slice(py, &v.truncated),
            rows(py, v.final_observations(), n, d)?,
            PyArray1::from_vec(py, codes),
            rows(py, &terms, n, 5)?,
        ))
    }

    /// The top view of env `index`.
    fn render<'py>(
        &mut self,
        py: Python<'py>,
        index: usize,
        width: usize,
        height: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        check_size(width, height)?;
        let n = self.v().len();
        let Some(env) = self.v().envs().get(index) else {
            return Err(value_error(format!("env index {index}: the vector env has {n} envs")));
        };
        let img = env.render(width, height);
        image(py, img)
    }
}
