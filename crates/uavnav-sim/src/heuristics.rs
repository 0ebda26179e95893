//! Classical controllers users can compare learned policies against. All
//! read only the observation (plus the scenario's constants):
//! - `straight`: turn to the goal and fly at it at the goal's altitude;
//! - `straight-high`: climb to just under the ceiling first, then the same
//!   (in 2D, where altitude is held, it is `straight`);
//! - `apf`: an artificial potential field, attracted by the goal bearing and
//!   repelled by the band risks.

use crate::dynamics::{action_of, Command};
use crate::rollout::Policy;
use crate::scenario::ScenarioConfig;
use crate::task::{Mode, TaskConfig};
use std::f64::consts::PI;

pub const NAMES: [&str; 3] = ["straight", "straight-high", "apf"];

/// The controller called `name`, or `None`.
/// Why controller `name` cannot fly `cfg`, if it cannot: APF pushes away
/// from band risks, which a grid observation does not carry.
pub fn unfit(name: &str, cfg: &ScenarioConfig) -> Option<String> {
    (name == "apf" && cfg.camera.observation != crate::sensor::Observation::Bands)
        .then(|| "apf reads band risks: fly it with camera.observation = bands".to_string())
}

pub fn by_name(name: &str, cfg: &ScenarioConfig) -> Option<Box<dyn Policy>> {
    let obs = ObsLayout::of(cfg);
    let task = cfg.task.clone();
    match name {
        "straight" => Some(Box::new(Straight { task, obs, climb_steps: 0, step: 0 })),
        "straight-high" => {
            let climb_steps = match cfg.task.mode {
                Mode::TwoD => 0,
                Mode::ThreeD => {
                    // From the start altitude to 1 m under the ceiling at full climb rate.
                    let scene = cfg.scene(cfg.map.seed).ok()?;
                    let climb = (scene.workspace.z[1] - 1.0 - scene.start.z).max(0.0);
                    (climb / (cfg.task.v_z_max * cfg.task.dt)).round() as usize
                }
            };
            Some(Box::new(Straight { task, obs, climb_steps, step: 0 }))
        }
        "apf" => Some(Box::new(Apf { task, obs })),
        _ => None,
    }
}

/// Where things are in the state vector.
#[derive(Clone, Copy, Debug)]
struct ObsLayout {
    bands: usize,
    dz: Option<usize>,
    dpsi: usize,
    dz_scale: f64,
}

impl ObsLayout {
    fn of(cfg: &ScenarioConfig) -> Self {
        let b = cfg.camera.features();
        match cfg.task.mode {
            Mode::TwoD => ObsLayout { bands: b, dz: None, dpsi: b + 1, dz_scale: cfg.task.dz_scale },
            Mode::ThreeD => ObsLayout { bands: b, dz: Some(b + 1), dpsi: b + 2, dz_scale: cfg.task.dz_scale },
        }
    }
    fn dpsi(&self, obs: &[f32]) -> f64 {
        (obs[self.dpsi] as f64 - 0.5) * 2.0 * PI
    }
    fn dz(&self, obs: &[f32]) -> f64 {
        self.dz.map_or(0.0, |i| (obs[i] as f64 - 0.5) * 2.0 * self.dz_scale)
    }
}

/// Yaw rate that removes `dpsi` as fast as allowed.
fn turn_towards(task: &TaskConfig, dpsi: f64) -> f64 {
    let w = task.yaw_rate_max();
    (dpsi / task.dt).clamp(-w, w)
}

struct Straight {
    task: TaskConfig,
    obs: ObsLayout,
    climb_steps: usize,
    step: usize,
}

impl Policy for Straight {
    fn reset(&mut self) {
        self.step = 0;
    }
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        let dpsi = self.obs.dpsi(obs);
        let climbing = self.step < self.climb_steps;
        self.step += 1;
        let v_z = if climbing {
            self.task.v_z_max
        } else if self.climb_steps > 0 {
            0.0 // hold the altitude reached
        } else {
            (-self.obs.dz(obs) / self.task.dt).clamp(-self.task.v_z_max, self.task.v_z_max)
        };
        let v_xy = if climbing { 0.0 } else { self.task.v_xy_max * dpsi.cos().max(0.0) };
        action_of(&self.task, Command { v_xy, v_z, omega: turn_towards(&self.task, dpsi) }, action);
    }
}

struct Apf {
    task: TaskConfig,
    obs: ObsLayout,
}

/// Risks below this are the ground and far clutter: no push.
const APF_THRESHOLD: f64 = 0.55;

impl Policy for Apf {
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        let b = self.obs.bands;
        let push: Vec<f64> =
            obs[..b].iter().map(|&p| ((p as f64 - APF_THRESHOLD) / (1.0 - APF_THRESHOLD)).max(0.0)).collect();
        // Lateral position of each band, −1 (left) .. 1 (right).
        let lateral = |i: usize| {
            if b == 1 {
                0.0
            } else {
                2.0 * i as f64 / (b - 1) as f64 - 1.0
            }
        };
        // Obstacles on the right push to the left (positive yaw rate) and v.v.;
        // straight ahead pushes towards the freer side.
        let mut repulse = 0.0;
        for (i, q) in push.iter().enumerate() {
            repulse += q * lateral(i);
        }
        let centre = push[b / 2];
        if centre > 0.0 && repulse.abs() < 0.1 * centre {
            let left: f64 = push[..b / 2].iter().sum();
            let right: f64 = push[b / 2 + 1..].iter().sum();
            repulse += if left <= right { centre } else { -centre };
        }
        let dpsi = self.obs.dpsi(obs);
        let w = self.task.yaw_rate_max();
        let omega = (turn_towards(&self.task, dpsi) / w * (1.0 - centre).max(0.2) + 2.0 * repulse).clamp(-1.0, 1.0) * w;
        let v_xy = self.task.v_xy_max * dpsi.cos().max(0.0) * (1.0 - 0.8 * centre);
        let v_z = (-self.obs.dz(obs) / self.task.dt).clamp(-self.task.v_z_max, self.task.v_z_max);
        action_of(&self.task, Command { v_xy, v_z, omega }, action);
    }
}
