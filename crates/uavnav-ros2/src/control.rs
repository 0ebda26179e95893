//! One control step of the node: the observation of the latest image at
//! the latest estimate, the policy's action, the command it is (Eq. 36);
//! or a hover (zero velocity) when it must not fly — an input older than
//! the limit (the watchdog), no goal yet, or the goal reached. The
//! command in force is the state's last components (Eq. 9), as in training.

use crate::front_end::{Estimate, FrontEnd};
use crate::inputs::Odom;
use crate::msgs::sensor::Image;
use glam::DVec3;
use uavnav_sim::dynamics::{self, Command};
use uavnav_sim::rollout::Policy;
use uavnav_sim::task::TaskConfig;

/// What a step decided.
#[derive(Clone, Debug, PartialEq)]
pub enum Act {
    Fly(Command),
    /// Zero velocity, and why.
    Hover(String),
}

/// The goal being flown to, and d₀ (Eq. 10's scale): the horizontal
/// distance from where the vehicle was when the goal arrived.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Target {
    goal: DVec3,
    d0: Option<f64>,
}

pub struct Control {
    task: TaskConfig,
    target: Option<Target>,
    command: Command,
    obs: Vec<f32>,
    action: Vec<f32>,
}

impl Control {
    pub fn new(task: &TaskConfig, obs_dim: usize, act_dim: usize) -> Control {
        Control {
            task: task.clone(),
            target: None,
            command: Command::default(),
            obs: vec![0.0; obs_dim],
            action: vec![0.0; act_dim],
        }
    }

    /// A new goal: a new flight, from wherever the vehicle is.
    pub fn set_goal(&mut self, goal: DVec3) {
        self.target = Some(Target { goal, d0: None });
        self.command = Command::default();
    }

    pub fn observation(&self) -> &[f32] {
        &self.obs
    }

    /// The step on `image` at `odom`: fly the policy's command, or hover.
    pub fn step(&mut self, front: &mut FrontEnd, image: &Image, odom: &Odom, policy: &mut dyn Policy) -> Act {
        let Some(target) = &mut self.target else { return self.hover("no goal yet".into()) };
        let d_xy = (target.goal - odom.position).truncate().length();
        let d0 = *target.d0.get_or_insert(d_xy.max(self.task.accept_radius));
        if d_xy <= self.task.accept_radius {
            return self.hover(format!("goal reached ({d_xy:.2} m away)"));
        }
        let s = Estimate {
            position: odom.position,
            yaw: odom.yaw,
            goal: target.goal,
            d0,
            command: [self.command.v_xy, self.command.v_z],
        };
        if let Err(e) = front.observe(image, &s, &mut self.obs) {
            return self.hover(e.to_string());
        }
        policy.act(&self.obs, &mut self.action);
        let a: Option<Vec<f64>> =
            self.action.iter().map(|&x| x.is_finite().then(|| (x as f64).clamp(-1.0, 1.0))).collect();
        let Some(a) = a else { return self.hover(format!("the policy's action {:?} is not finite", self.action)) };
        self.command = dynamics::command(&self.task, &a);
        Act::Fly(self.command)
    }

    /// A hover, the command in force zero from here on.
    pub fn hover(&mut self, why: String) -> Act {
        self.command = Command::default();
        Act::Hover(why)
    }
}
