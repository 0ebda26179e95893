//! The imperfections of one env over an episode: their settings, their
//! random streams and the state they carry from step to step (gust, bias).
//! `UavEnv::step` asks it, in order, for the control period, the rates
//! flown, the wind, and the estimated pose the observation is made from.

use super::actuation::Actuation;
use super::depth::DepthNoise;
use super::estimate::{Bias, Estimate};
use super::wind::Wind;
use super::{Imperfections, SensorModel, DEFAULT_GUST_TAU};
use crate::dynamics::Command;
use crate::sensor::DepthCamera;
use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// One stream per perturbation: the episode seed's generator advanced by
/// 2^128 draws (`jump`) once per stream, so none overlaps another or the
/// env's own stream, and switching one on leaves the others' draws as they were.
const STREAMS: usize = 5;
/// In order: gust, GNSS, compass, jitter, depth (the estimate takes 1 and 2 by position).
const GUST: usize = 0;
const JITTER: usize = 3;
const DEPTH: usize = 4;

/// What changes while an episode runs (checkpoints keep it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerturbState {
    streams: [Xoshiro256PlusPlus; STREAMS],
    gust: [f64; 2],
    bias_position: [f64; 3],
    bias_heading: f64,
    /// The pose last told to the policy (x, y, z, ψ).
    told: [f64; 4],
    /// The band risks last told, and those waiting out the latency (oldest first).
    told_risks: Vec<f64>,
    delayed: VecDeque<Vec<f64>>,
}

#[derive(Clone, Debug)]
pub struct Perturber {
    actuation: Actuation,
    wind: Option<Wind>,
    estimate: Option<Estimate>,
    jitter: Option<f64>,
    depth: Option<DepthNoise>,
    /// Whether the depth errors act on a per-pixel image (`pixel`) or in
    /// their band form on the band minima (`band`).
    per_pixel: bool,
    latency: usize,
    state: PerturbState,
}

/// Stream `k` of an episode seed: its generator advanced by k jumps. The
/// perturbations take streams 1 to STREAMS; randomisation the next.
pub fn stream(seed: u64, k: usize) -> Xoshiro256PlusPlus {
    let mut g = Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..k).for_each(|_| g.jump());
    g
}

/// The stream the randomised settings are drawn from.
pub const RANDOMIZE_STREAM: usize = STREAMS + 1;
/// The stream a quadrotor's velocity noise is drawn from.
pub const VEHICLE_STREAM: usize = STREAMS + 2;

fn streams(seed: u64) -> [Xoshiro256PlusPlus; STREAMS] {
    let mut g = Xoshiro256PlusPlus::seed_from_u64(seed);
    std::array::from_fn(|_| {
        g.jump();
        g.clone()
    })
}

impl Perturber {
    /// `None` when every imperfection is off: the env then runs as without them.
    pub fn new(imp: &Imperfections) -> Option<Self> {
        // The sensor model is the env's choice, not a perturbation.
        if !(Imperfections { sensor_model: None, ..imp.clone() }).any() {
            return None;
        }
        let wind = (imp.wind_mean.is_some() || imp.gust_sigma.is_some()).then(|| Wind {
            mean: DVec3::from_array(imp.wind_mean.unwrap_or([0.0; 3])),
            gust_sigma: imp.gust_sigma.unwrap_or(0.0),
            gust_tau: imp.gust_tau.unwrap_or(DEFAULT_GUST_TAU),
        });
        let any_estimate = imp.gnss_sigma.is_some()
            || imp.gnss_bias_walk.is_some()
            || imp.compass_sigma_deg.is_some()
            || imp.compass_bias_walk_deg.is_some();
        let estimate = any_estimate.then(|| Estimate {
            gnss_sigma: imp.gnss_sigma.unwrap_or(0.0),
            gnss_bias_walk: imp.gnss_bias_walk.unwrap_or(0.0),
            compass_sigma: imp.compass_sigma_deg.unwrap_or(0.0).to_radians(),
            compass_bias_walk: imp.compass_bias_walk_deg.unwrap_or(0.0).to_radians(),
        });
        Some(Perturber {
            actuation: Actuation {
                tau_velocity: imp.tau_velocity,
                tau_yaw_rate: imp.tau_yaw_rate,
                accel_max_xy: imp.accel_max_xy,
                accel_max_z: imp.accel_max_z,
            },
            wind,
            estimate,
            jitter: imp.dt_jitter,
            depth: (imp.depth_noise_a.is_some()
                || imp.depth_noise_b.is_some()
                || imp.depth_dropout.is_some()
                || imp.depth_uint8 == Some(true))
            .then(|| DepthNoise {
                a: imp.depth_noise_a.unwrap_or(0.0),
                b: imp.depth_noise_b.unwrap_or(0.0),
                dropout: imp.depth_dropout.unwrap_or(0.0),
                uint8: imp.depth_uint8 == Some(true),
            }),
            per_pixel: imp.sensor_model == Some(SensorModel::Pixel),
            latency: imp.obs_latency.unwrap_or(0) as usize,
            state: PerturbState {
                streams: streams(0),
                gust: [0.0; 2],
                bias_position: [0.0; 3],
                bias_heading: 0.0,
                told: [0.0; 4],
                told_risks: Vec::new(),
                delayed: VecDeque::new(),
            },
        })
    }

    /// A new episode: fresh streams from its seed (`None`: they continue),
    /// a gust drawn from its stationary distribution, no bias yet.
    pub fn reset(&mut self, seed: Option<u64>) {
        if let Some(s) = seed {
            self.state.streams = streams(s);
        }
        self.state.gust = match &self.wind {
            Some(w) if w.gust_sigma > 0.0 => w.initial_gust(&mut self.state.streams[GUST]),
            _ => [0.0; 2],
        };
        self.state.bias_position = [0.0; 3];
        self.state.bias_heading = 0.0;
        self.state.delayed.clear();
    }

    /// Whether the image must be formed per pixel for these imperfections.
    pub fn acts_per_pixel(&self) -> bool {
        self.depth.is_some() && self.per_pixel
    }

    /// Whether the depth errors act in their band form (`band` sensor).
    pub fn acts_on_bands(&self) -> bool {
        self.depth.is_some() && !self.per_pixel
    }

    /// The camera's errors in their band form on this frame's band risks
    /// (`DepthNoise::corrupt_minima`).
    pub fn corrupt_bands(&mut self, risks: &mut [f64], cam: &DepthCamera) {
        if let Some(d) = &self.depth {
            let range = cam.range;
            risks.iter_mut().for_each(|p| *p = range * (1.0 - *p));
            d.corrupt_minima(risks, cam, &mut self.state.streams[DEPTH]);
            risks.iter_mut().for_each(|d| *d = 1.0 - d.min(range) / range);
        }
    }

    /// The camera's errors on this frame's depth image.
    pub fn corrupt(&mut self, image: &mut [f64], range: f64) {
        if let Some(d) = &self.depth {
            d.corrupt(image, range, &mut self.state.streams[DEPTH]);
        }
    }

    /// The band risks the policy is told this step: `seen` after the
    /// latency (at an episode's start, the first frame stands in for the
    /// older ones).
    pub fn delay(&mut self, seen: &[f64]) -> &[f64] {
        let q = &mut self.state.delayed;
        if q.is_empty() {
            q.extend(std::iter::repeat_n(seen.to_vec(), self.latency));
        }
        q.push_back(seen.to_vec());
        self.state.told_risks = q.pop_front().expect("one was pushed");
        &self.state.told_risks
    }

    /// The band risks last told, without sensing (a restored env).
    pub fn told_risks(&self) -> &[f64] {
        &self.state.told_risks
    }

    /// This step's control period: Δt·(1 + u), u ~ U[−j, j].
    pub fn period(&mut self, dt: f64) -> f64 {
        match self.jitter {
            Some(j) if j > 0.0 => dt * (1.0 + self.state.streams[JITTER].random_range(-j..=j)),
            _ => dt,
        }
    }

    /// The rates flown this step, from last step's and the command.
    pub fn fly(&self, flown: Command, command: Command, dt: f64) -> Command {
        self.actuation.respond(flown, command, dt)
    }

    /// The wind's velocity during this step; the gust then moves on by `dt`.
    pub fn wind(&mut self, dt: f64) -> DVec3 {
        let Some(w) = &self.wind else { return DVec3::ZERO };
        let v = w.velocity(self.state.gust);
        if w.gust_sigma > 0.0 {
            self.state.gust = w.next_gust(self.state.gust, dt, &mut self.state.streams[GUST]);
        }
        v
    }

    /// The pose the policy is told, after the biases drift by `dt`
    /// (0 at an episode's start).
    pub fn estimate(&mut self, pos: DVec3, yaw: f64, dt: f64) -> (DVec3, f64) {
        let (p, y) = match &self.estimate {
            None => (pos, yaw),
            Some(e) => {
                let [_, s_gnss, s_compass, _, _] = &mut self.state.streams;
                let b =
                    Bias { position: DVec3::from_array(self.state.bias_position), heading: self.state.bias_heading };
                let b = e.drift(b, dt, s_gnss, s_compass);
                self.state.bias_position = b.position.to_array();
                self.state.bias_heading = b.heading;
                e.of(pos, yaw, b, s_gnss, s_compass)
            }
        };
        self.state.told = [p.x, p.y, p.z, y];
        (p, y)
    }

    /// The pose last told, without drawing (an env restored from a checkpoint).
    pub fn told(&self) -> (DVec3, f64) {
        let [x, y, z, yaw] = self.state.told;
        (DVec3::new(x, y, z), yaw)
    }

    pub fn state(&self) -> &PerturbState {
        &self.state
    }

    pub fn restore(&mut self, s: &PerturbState) {
        self.state = s.clone();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_do_not_depend_on_which_perturbations_are_on() {
        // The jitter drawn for seed 7 is the same with and without wind.
        let jitter = Imperfections { dt_jitter: Some(0.2), ..Default::default() };
        let both = Imperfections { gust_sigma: Some(1.0), ..jitter.clone() };
        let draw = |imp: &Imperfections| {
            let mut p = Perturber::new(imp).expect("on");
            p.reset(Some(7));
            (0..50)
                .map(|_| {
                    p.wind(0.1);
                    p.period(0.1)
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(draw(&jitter), draw(&both));
    }
}
