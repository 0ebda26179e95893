//! One episode's state on the paper's task, apart from the world it is
//! flown in: the pose, the rates flown, the goal, the distances the goal
//! reward differences (Eq. 20), the step count, the clock and the outcome.
//! Our env (`UavEnv`) and the AirSim one (`uavnav-airsim`) each keep one,
//! begin it, show it and save it the same way.

use crate::dynamics::Command;
use crate::env::{Outcome, Telemetry};
use crate::render::{self, Image};
use crate::scenario::ScenarioConfig;
use crate::snapshot::UavSnapshot;
use crate::start_goal::draw_goal;
use crate::task::variant::StartYaw;
use crate::world::{Scratch, World};
use glam::DVec3;
use rand::RngExt;

/// Plain state: the envs step it.
#[derive(Clone, Debug, PartialEq)]
pub struct Episode {
    pub pos: DVec3,
    /// ψ, radians.
    pub yaw: f64,
    /// The rates flown (the state of Eq. 9/13 reads v_xy and v_z).
    pub cmd: Command,
    pub goal: DVec3,
    /// The horizontal goal distance at the start (d_0) and after the last step.
    pub d0: f64,
    pub d_prev: f64,
    pub steps: usize,
    /// Episode time, s: the sum of the control periods flown.
    pub time: f64,
    pub outcome: Outcome,
}

impl Default for Episode {
    fn default() -> Self {
        Episode {
            pos: DVec3::ZERO,
            yaw: 0.0,
            cmd: Command::default(),
            goal: DVec3::ZERO,
            d0: 1.0,
            d_prev: 1.0,
            steps: 0,
            time: 0.0,
            outcome: Outcome::Running,
        }
    }
}

impl Episode {
    /// A fresh episode at the scene's start, its goal drawn (and, with
    /// `StartYaw::Uniform`, its heading), from `rng` in that order.
    pub fn begin(world: &World, cfg: &ScenarioConfig, rng: &mut impl RngExt, scratch: &mut Scratch) -> Self {
        let scene = &world.scene;
        let (pos, mut yaw) = (scene.start, scene.start_yaw);
        let goal = draw_goal(world, cfg, rng, scratch);
        if cfg.task.start_yaw == StartYaw::Uniform {
            yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        }
        let d0 = (goal - pos).truncate().length().max(1e-9);
        Episode { pos, yaw, goal, d0, d_prev: d0, ..Episode::default() }
    }

    /// What a replay shows, with the sensor's true `risks`.
    pub fn telemetry(&self, risks: &[f64], start: DVec3) -> Telemetry {
        Telemetry {
            position: self.pos.to_array(),
            yaw: self.yaw,
            risks: risks.to_vec(),
            start: start.to_array(),
            goal: self.goal.to_array(),
            command: [self.cmd.v_xy, self.cmd.v_z, self.cmd.omega],
            body: None,
        }
    }

    /// A top view of the episode on `world` (`rgb_array` rendering).
    pub fn top_view(&self, world: &World, accept_radius: f64, width: usize, height: usize) -> Image {
        render::top_view(world, self.time, self.pos, self.yaw, self.goal, accept_radius, width, height)
    }

    /// The episode's part of a snapshot (the env adds its streams).
    pub fn snapshot(&self, rng: rand_xoshiro::Xoshiro256PlusPlus) -> UavSnapshot {
        UavSnapshot {
            rng,
            map_seed: None,
            pos: self.pos.to_array(),
            yaw: self.yaw,
            cmd: [self.cmd.v_xy, self.cmd.v_z, self.cmd.omega],
            goal: self.goal.to_array(),
            d0: self.d0,
            d_prev: self.d_prev,
            steps: self.steps,
            time: self.time,
            outcome: self.outcome,
            perturbations: None,
            randomized: None,
            quadrotor: None,
        }
    }

    pub fn of_snapshot(s: &UavSnapshot) -> Self {
        Episode {
            pos: DVec3::from_array(s.pos),
            yaw: s.yaw,
            cmd: Command { v_xy: s.cmd[0], v_z: s.cmd[1], omega: s.cmd[2] },
            goal: DVec3::from_array(s.goal),
            d0: s.d0,
            d_prev: s.d_prev,
            steps: s.steps,
            time: s.time,
            outcome: s.outcome,
        }
    }
}
