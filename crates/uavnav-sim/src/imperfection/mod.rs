//! What separates the simulator from flight: actuation that lags and is
//! limited in acceleration, wind that drifts the vehicle, a noisy and
//! biased state estimate, and a control period that jitters. Each is a key
//! of a scenario's `[imperfections]` table (and of a run's `[env]`, and of
//! the Python envs' keyword arguments), off when absent, so the paper's
//! scenarios stay as they are. Each draws from its own random stream
//! (`streams`), seeded from the episode seed, so switching one on changes
//! nothing the others draw, and with all off every run is bit-identical to
//! a build without them.

pub mod actuation;
pub mod band_fit;
pub mod depth;
pub mod estimate;
pub mod perturber;
pub mod randomize;
pub mod wind;

use randomize::Ranges;
use serde::{Deserialize, Serialize};

/// The imperfections in force; `None` is off.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Imperfections {
    /// Time constant τ_v (s) of the first-order lag of v_xy and v_z behind
    /// their commands.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_velocity: Option<f64>,
    /// Time constant τ_ω (s) of the lag of the yaw rate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_yaw_rate: Option<f64>,
    /// Largest change of v_xy per second, m/s² (the paper's code base: 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accel_max_xy: Option<f64>,
    /// Largest change of v_z per second, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accel_max_z: Option<f64>,
    /// Steady wind in the world frame (x, y, z), m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_mean: Option<[f64; 3]>,
    /// Stationary standard deviation of each horizontal gust component, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gust_sigma: Option<f64>,
    /// Correlation time of the gusts (first-order Gauss–Markov), s; 2 s when
    /// `gust_sigma` is set without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gust_tau: Option<f64>,
    /// White noise on each axis of the position estimate (GNSS), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_sigma: Option<f64>,
    /// Random walk of the position bias, m/√s per axis (the bias starts at 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_bias_walk: Option<f64>,
    /// White noise on the heading estimate (compass), degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compass_sigma_deg: Option<f64>,
    /// Random walk of the heading bias, degrees/√s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compass_bias_walk_deg: Option<f64>,
    /// Each control period is Δt·(1 + u), u uniform on [−j, j]; j < 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_jitter: Option<f64>,
    /// How the depth camera is simulated: `band` (the closed-form band
    /// minima, the default) or `pixel` (every pixel ray-cast, then the band
    /// minima: the same risks to rounding, at a fraction of the speed; what
    /// per-pixel depth imperfections act on).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_model: Option<SensorModel>,
    /// Depth noise σ = a + b·d per pixel: a in m (with the `band` sensor,
    /// its fitted band form, `depth.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_noise_a: Option<f64>,
    /// b, per metre of depth.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_noise_b: Option<f64>,
    /// The share of pixels that read invalid, reported as the maximum range
    /// (`sensor_model = "pixel"`; the band form leaves a band's minimum as
    /// it is, `depth.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_dropout: Option<f64>,
    /// Depth quantised to 8 bits over [0, range] (exact in the band form too).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_uint8: Option<bool>,
    /// The band risks the policy sees are this many steps old.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obs_latency: Option<u32>,
    /// Ranges the scalar settings are drawn from at each episode's start
    /// (`randomize.rs`): `randomize = { tau_velocity = [0.1, 0.5] }`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub randomize: Option<Ranges>,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorModel {
    #[default]
    Band,
    Pixel,
}

/// The most steps an observation may lag (`obs_latency`): the frames
/// kept are this many plus one, and 1 000 steps is 100 s at the paper's Δt.
pub const MAX_OBS_LATENCY: u32 = 1000;

/// Gust correlation time when only `gust_sigma` is given, s.
pub const DEFAULT_GUST_TAU: f64 = 2.0;

impl Imperfections {
    /// Whether any imperfection is on.
    pub fn any(&self) -> bool {
        !self.is_off()
    }

    pub fn is_off(&self) -> bool {
        *self == Imperfections::default()
    }

    /// The first actuation setting in force (lags and acceleration limits,
    /// set or randomised), which only the kinematic vehicle has.
    pub fn actuation_key(&self) -> Option<&'static str> {
        const KEYS: [&str; 4] = ["tau_velocity", "tau_yaw_rate", "accel_max_xy", "accel_max_z"];
        let set = [self.tau_velocity, self.tau_yaw_rate, self.accel_max_xy, self.accel_max_z];
        let randomized = |k: &str| self.randomize.as_ref().is_some_and(|r| r.0.contains_key(k));
        KEYS.iter().zip(set).find(|(k, v)| v.is_some() || randomized(k)).map(|(k, _)| *k)
    }

    /// The first setting of the camera's errors in force (the sensor model,
    /// depth noise, dropout, quantisation, latency; set or randomised),
    /// which act on band risks and pixels, not on a grid's cells.
    pub fn sensor_key(&self) -> Option<&'static str> {
        const KEYS: [&str; 6] =
            ["sensor_model", "depth_noise_a", "depth_noise_b", "depth_dropout", "depth_uint8", "obs_latency"];
        let set = [
            self.sensor_model.is_some_and(|m| m == SensorModel::Pixel),
            self.depth_noise_a.is_some(),
            self.depth_noise_b.is_some(),
            self.depth_dropout.is_some(),
            self.depth_uint8.is_some(),
            self.obs_latency.is_some(),
        ];
        let randomized = |k: &str| self.randomize.as_ref().is_some_and(|r| r.0.contains_key(k));
        KEYS.iter().zip(set).find(|(k, v)| *v || randomized(k)).map(|(k, _)| *k)
    }

    /// `other`'s settings over these (the run's `[env]` over the scenario's).
    pub fn overridden_by(&self, other: &Imperfections) -> Imperfections {
        let pick = |a: Option<f64>, b: Option<f64>| b.or(a);
        Imperfections {
            tau_velocity: pick(self.tau_velocity, other.tau_velocity),
            tau_yaw_rate: pick(self.tau_yaw_rate, other.tau_yaw_rate),
            accel_max_xy: pick(self.accel_max_xy, other.accel_max_xy),
            accel_max_z: pick(self.accel_max_z, other.accel_max_z),
            wind_mean: other.wind_mean.or(self.wind_mean),
            gust_sigma: pick(self.gust_sigma, other.gust_sigma),
            gust_tau: pick(self.gust_tau, other.gust_tau),
            gnss_sigma: pick(self.gnss_sigma, other.gnss_sigma),
            gnss_bias_walk: pick(self.gnss_bias_walk, other.gnss_bias_walk),
            compass_sigma_deg: pick(self.compass_sigma_deg, other.compass_sigma_deg),
            compass_bias_walk_deg: pick(self.compass_bias_walk_deg, other.compass_bias_walk_deg),
            dt_jitter: pick(self.dt_jitter, other.dt_jitter),
            sensor_model: other.sensor_model.or(self.sensor_model),
            depth_noise_a: pick(self.depth_noise_a, other.depth_noise_a),
            depth_noise_b: pick(self.depth_noise_b, other.depth_noise_b),
            depth_dropout: pick(self.depth_dropout, other.depth_dropout),
            depth_uint8: other.depth_uint8.or(self.depth_uint8),
            obs_latency: other.obs_latency.or(self.obs_latency),
            randomize: other.randomize.clone().or_else(|| self.randomize.clone()),
        }
    }

    /// The first setting out of range: (key, value, what is allowed).
    pub fn invalid_field(&self) -> Option<(String, String, &'static str)> {
        let positive = [
            ("tau_velocity", self.tau_velocity),
            ("tau_yaw_rate", self.tau_yaw_rate),
            ("accel_max_xy", self.accel_max_xy),
            ("accel_max_z", self.accel_max_z),
            ("gust_tau", self.gust_tau),
        ];
        for (k, v) in positive {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Some((k.into(), v.to_string(), "a finite number > 0"));
            }
        }
        let non_negative = [
            ("gust_sigma", self.gust_sigma),
            ("gnss_sigma", self.gnss_sigma),
            ("gnss_bias_walk", self.gnss_bias_walk),
            ("compass_sigma_deg", self.compass_sigma_deg),
            ("compass_bias_walk_deg", self.compass_bias_walk_deg),
            ("depth_noise_a", self.depth_noise_a),
            ("depth_noise_b", self.depth_noise_b),
        ];
        for (k, v) in non_negative {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v >= 0.0)) {
                return Some((k.into(), v.to_string(), "a finite number >= 0"));
            }
        }
        if let Some(j) = self.dt_jitter.filter(|j| !(j.is_finite() && (0.0..1.0).contains(j))) {
            return Some(("dt_jitter".into(), j.to_string(), "a number in [0, 1)"));
        }
        if let Some(q) = self.depth_dropout.filter(|q| !(0.0..=1.0).contains(q)) {
            return Some(("depth_dropout".into(), q.to_string(), "a fraction in [0, 1]"));
        }
        if let Some(k) = self.obs_latency.filter(|k| *k > MAX_OBS_LATENCY) {
            return Some(("obs_latency".into(), k.to_string(), "a whole number of steps in [0, 1000]"));
        }
        if let Some(w) = self.wind_mean.filter(|w| !w.iter().all(|x| x.is_finite())) {
            return Some(("wind_mean".into(), format!("{w:?}"), "three finite numbers, m/s"));
        }
        None
    }

    /// As `invalid_field`, the ranges included (their ends checked as settings).
    pub fn invalid_setting(&self) -> Option<(String, String, String)> {
        if let Some((k, v, a)) = self.invalid_field() {
            return Some((k, v, a.to_string()));
        }
        self.randomize.as_ref().and_then(|r| r.invalid_field(self))
    }
}
