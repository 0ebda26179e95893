//! One environment, stepped from Python. Everything a Gymnasium env needs
//! in one call per step: the observation as a fresh float32 array, the
//! reward, the two end flags, the outcome and the reward terms.

use crate::value_error;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use std::sync::Mutex;
use uavnav_sim::render::Image;
use uavnav_sim::{Env, RewardTerms, RewardWeights};

pub const TERM_NAMES: [&str; 5] = ["goal", "obstacle", "altitude", "heading", "terminal"];

pub fn term_values(t: &RewardTerms) -> [f64; 5] {
    [t.goal, t.obstacle, t.altitude, t.heading, t.terminal]
}

/// The scalar reward a Gymnasium user sees: Eq. 19 with every λ = 1, the
/// fixed reward of the non-ARF methods. ARF reweights `info["reward_terms"]`.
pub fn reward(t: &RewardTerms) -> f64 {
    t.total(&RewardWeights::REFERENCE)
}

pub fn image<'py>(py: Python<'py>, img: Image) -> PyResult<Bound<'py, PyAny>> {
    let (h, w) = (img.height, img.width);
    Ok(PyArray1::from_vec(py, img.rgb).reshape([h, w, 3])?.into_any())
}

pub fn check_size(width: usize, height: usize) -> PyResult<()> {
    if width == 0 || height == 0 || width > 4096 || height > 4096 {
        return Err(value_error(format!("render size {width}x{height}: width and height must be in 1..=4096")));
    }
    Ok(())
}

/// Env options from the JSON object Python passes (its keyword arguments).
pub(crate) fn env_options(json: &str) -> PyResult<uavnav_sim::registry::EnvOptions> {
    serde_json::from_str(json).map_err(|e| value_error(format!("env options {json}: {e}")))
}

#[pyclass(module = "uavnav._native")]
pub struct NativeEnv {
    // A Mutex makes the class Sync for Python; `&mut self` methods reach it
    // with `get_mut`, which takes no lock.
    env: Mutex<Box<dyn Env>>,
}

impl NativeEnv {
    fn env(&mut self) -> &mut Box<dyn Env> {
        self.env.get_mut().unwrap_or_else(|p| p.into_inner())
    }
}

#[pymethods]
impl NativeEnv {
    /// `scenario`: `simple-avoid`, `nh-center`, `pendulum`, or a scenario
    /// `.toml` / scene `.json` path; `options`: the env options (a run
    /// config's `[env]` section) as a JSON object.
    #[new]
    #[pyo3(signature = (scenario, options="{}"))]
    fn new(scenario: &str, options: &str) -> PyResult<Self> {
        let options = env_options(options)?;
        let env = uavnav_app::make_envs(scenario, &options, 1).map_err(value_error)?.remove(0);
        Ok(NativeEnv { env: Mutex::new(env) })
    }

    /// `(name, obs_low, obs_high, act_low, act_high, max_steps, obs_names)`.
    #[allow(clippy::type_complexity)]
    fn spec(&mut self) -> (String, Vec<f32>, Vec<f32>, Vec<f32>, Vec<f32>, usize, Vec<String>) {
        let s = self.env().spec().clone();
        (s.name, s.obs_low, s.obs_high, s.act_low, s.act_high, s.max_steps, s.obs_names)
    }

    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> Bound<'py, PyArray1<f32>> {
        PyArray1::from_slice(py, self.env().reset(seed))
    }

    /// `(obs, reward, terminated, truncated, outcome, reward_terms)`.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'py, f32>,
    ) -> PyResult<(Bound<'py, PyArray1<f32>>, f64, bool, bool, &'static str, [f64; 5])> {
        let env = self.env();
        let s = env.step(action.as_slice()?).map_err(value_error)?;
        let obs = PyArray1::from_slice(py, env.observation());
        Ok((obs, reward(&s.terms), s.terminated, s.truncated, s.outcome.as_str(), term_values(&s.terms)))
    }

    /// The vehicle's position (x, y, z in metres); `None` without a vehicle (the pendulum).
    fn position(&mut self) -> Option<[f64; 3]> {
        self.env().telemetry().map(|t| t.position)
    }

    /// `(position, yaw, start, goal, command)` of the vehicle (metres,
    /// radians; the command in force as v_xy, v_z in m/s and ω in rad/s);
    /// `None` without a vehicle.
    #[allow(clippy::type_complexity)]
    fn telemetry(&mut self) -> Option<([f64; 3], f64, [f64; 3], [f64; 3], [f64; 3])> {
        self.env().telemetry().map(|t| (t.position, t.yaw, t.start, t.goal, t.command))
    }

    /// The camera's exact per-pixel planar depth now, `height × width`
    /// float64 in metres (row 0 at the top); `None` without a vehicle.
    fn depth_image<'py>(&mut self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(img) = self.env().depth_image() else { return Ok(None) };
        let a = PyArray1::from_vec(py, img.depth).reshape([img.height, img.width])?;
        Ok(Some(a.into_any()))
    }

    /// The reference return `R_goal + c_g·d_0` that normalises returns
    /// (docs/architecture.md, "Metrics"); `None` for tasks without one.
    fn return_scale(&mut self) -> Option<f64> {
        self.env().spec().return_scale
    }

    /// An RGB top view, `height × width × 3` uint8.
    fn render<'py>(&mut self, py: Python<'py>, width: usize, height: usize) -> PyResult<Bound<'py, PyAny>> {
        check_size(width, height)?;
        let img = self.env().render(width, height);
        image(py, img)
    }
}
