//! One multirotor under AirSim's command semantics, flown over a `World` on
//! a simulated clock. Kinematic, as our envs are (Eq. 17): the commanded
//! velocity is the velocity, the vehicle stays level, and a yaw mode sets
//! the heading's rate or angle. A command runs until its duration has passed
//! (velocity commands) or its target is reached (position and altitude
//! commands), or a newer command replaces it; then the vehicle hovers.
//! Touching an obstacle (closer than the task's crash distance) stops it and
//! is latched in `collision` until the next `reset` or pose set, as AirSim's
//! `simGetCollisionInfo` reports it.

use crate::frames;
use crate::types::{CollisionInfo, YawMode};
use glam::{DVec2, DVec3};
use uavnav_sim::geometry::query;
use uavnav_sim::world::{Scratch, View};
use uavnav_sim::World;

/// The integration step, seconds: fine enough that a 5 m/s vehicle moves
/// 5 cm between collision tests.
pub const SUBSTEP: f64 = 0.01;
/// The altitude `takeoffAsync` climbs to, metres above the ground (AirSim's
/// own default is 3 m; ours is the paper's scenarios' flight altitude).
pub const TAKEOFF_ALTITUDE: f64 = 5.0;
/// Climb and descent speed of `takeoffAsync` and `landAsync`, m/s.
pub const TAKEOFF_SPEED: f64 = 1.0;
/// A position command ends within this distance of its target, metres.
const ARRIVED: f64 = 0.01;
/// The longest a command without a duration may run, seconds.
const MAX_COMMAND: f64 = crate::limits::MAX_SECONDS;

/// How the heading moves while a command runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Heading {
    /// Our yaw rate, rad/s (counter-clockwise).
    Rate(f64),
    /// Turn to our yaw angle, rad, at `max_rate`.
    Angle(f64),
    /// `DrivetrainType.ForwardOnly`: face the horizontal velocity.
    Forward,
}

impl Heading {
    /// AirSim's drivetrain (0 MaxDegreeOfFreedom, 1 ForwardOnly) and yaw mode
    /// (degrees, clockwise in NED) as ours.
    pub fn of_airsim(drivetrain: i64, yaw: YawMode) -> Self {
        if drivetrain == 1 {
            return Heading::Forward;
        }
        let rad = -yaw.yaw_or_rate.to_radians();
        if yaw.is_rate {
            Heading::Rate(rad)
        } else {
            Heading::Angle(rad)
        }
    }
}

/// What the vehicle is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    Hover,
    /// World-frame velocity (ours) until `until`.
    Velocity {
        v: DVec3,
        heading: Heading,
        until: f64,
    },
    /// Velocity in the body frame (forward, left, up) until `until`.
    BodyVelocity {
        v: DVec3,
        heading: Heading,
        until: f64,
    },
    /// Horizontal velocity, holding altitude `z` (ours, up), until `until`.
    VelocityZ {
        v: DVec2,
        z: f64,
        heading: Heading,
        until: f64,
    },
    /// A straight line to `target` at `speed`.
    ToPosition {
        target: DVec3,
        speed: f64,
        heading: Heading,
        until: f64,
    },
}

pub struct Vehicle {
    world: World,
    crash_distance: f64,
    max_yaw_rate: f64,
    start: (DVec3, f64),
    pub pos: DVec3,
    pub yaw: f64,
    pub vel: DVec3,
    pub yaw_rate: f64,
    /// Simulated time since the start, seconds.
    pub t: f64,
    motion: Motion,
    /// Counts commands; a command is finished when it is no longer `current`.
    command: u64,
    finished: u64,
    pub collision: CollisionInfo,
    pub landed: bool,
    scratch: Scratch,
}

impl Vehicle {
    pub fn new(world: World, start: DVec3, start_yaw: f64, crash_distance: f64, max_yaw_rate: f64) -> Self {
        let mut v = Vehicle {
            world,
            crash_distance,
            max_yaw_rate,
            start: (start, start_yaw),
            pos: start,
            yaw: start_yaw,
            vel: DVec3::ZERO,
            yaw_rate: 0.0,
            t: 0.0,
            motion: Motion::Hover,
            command: 0,
            finished: 0,
            collision: CollisionInfo::default(),
            landed: false,
            scratch: Scratch::default(),
        };
        v.reset();
        v
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    /// Back to the start, hovering, the clock at 0, no collision.
    pub fn reset(&mut self) {
        (self.pos, self.yaw) = self.start;
        self.vel = DVec3::ZERO;
        self.yaw_rate = 0.0;
        self.t = 0.0;
        self.finish_command();
        self.motion = Motion::Hover;
        self.collision = CollisionInfo::default();
        self.landed = self.pos.z <= 0.0;
    }

    /// Teleports (AirSim's `simSetVehiclePose`). With `ignore_collision`
    /// the new place is not tested; otherwise touching an obstacle there is
    /// a collision. The running command ends.
    pub fn set_pose(&mut self, pos: DVec3, yaw: f64, ignore_collision: bool) {
        self.pos = pos;
        self.yaw = yaw;
        self.vel = DVec3::ZERO;
        self.finish_command();
        self.motion = Motion::Hover;
        self.collision = CollisionInfo::default();
        if !ignore_collision {
            self.test_collision();
        }
    }

    /// Starts `m`, replacing the running command; returns its id.
    pub fn command(&mut self, m: Motion) -> u64 {
        self.finish_command();
        self.command += 1;
        self.motion = m;
        if m == Motion::Hover {
            self.vel = DVec3::ZERO;
            self.finished = self.command;
        }
        self.command
    }

    fn finish_command(&mut self) {
        self.finished = self.command;
    }

    /// Whether command `id` has ended (run out, arrived, or replaced).
    pub fn is_finished(&self, id: u64) -> bool {
        id <= self.finished
    }

    /// When the running command ends if nothing interrupts it (`None` hovering).
    pub fn ends_at(&self) -> Option<f64> {
        match self.motion {
            Motion::Hover => None,
            Motion::Velocity { until, .. }
            | Motion::BodyVelocity { until, .. }
            | Motion::VelocityZ { until, .. }
            | Motion::ToPosition { until, .. } => Some(until),
        }
    }

    /// Advances the clock by `dt` seconds.
    pub fn advance(&mut self, dt: f64) {
        let end = self.t + dt.max(0.0);
        while self.t < end - 1e-12 {
            let h = SUBSTEP.min(end - self.t);
            self.substep(h);
        }
    }

    /// Runs the current command to its end (or `MAX_COMMAND`), as an
    /// unpaused simulation does for a client waiting on it.
    pub fn run_command(&mut self, id: u64) {
        let limit = self.t + MAX_COMMAND;
        while !self.is_finished(id) && self.t < limit {
            let h = match self.ends_at() {
                Some(u) if u > self.t => SUBSTEP.min(u - self.t),
                _ => SUBSTEP,
            };
            self.substep(h);
        }
    }

    fn substep(&mut self, h: f64) {
        let (v, heading, until) = match self.motion {
            Motion::Hover => (DVec3::ZERO, Heading::Rate(0.0), f64::INFINITY),
            Motion::Velocity { v, heading, until } => (v, heading, until),
            Motion::BodyVelocity { v, heading, until } => {
                let (s, c) = self.yaw.sin_cos();
                (DVec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z), heading, until)
            }
            Motion::VelocityZ { v, z, heading, until } => {
                let vz = ((z - self.pos.z) / h).clamp(-v.length().max(1.0), v.length().max(1.0));
                (v.extend(vz), heading, until)
            }
            Motion::ToPosition { target, speed, heading, until } => {
                let d = target - self.pos;
                let step = speed * h;
                if d.length() <= step.max(ARRIVED) {
                    (d / h, heading, until)
                } else {
                    (d.normalize() * speed, heading, until)
                }
            }
        };
        self.vel = v;
        self.yaw_rate = match heading {
            Heading::Rate(r) => r,
            Heading::Angle(a) => (wrap(a - self.yaw) / h).clamp(-self.max_yaw_rate, self.max_yaw_rate),
            Heading::Forward if v.truncate().length() > 1e-9 => {
                (wrap(v.y.atan2(v.x) - self.yaw) / h).clamp(-self.max_yaw_rate, self.max_yaw_rate)
            }
            Heading::Forward => 0.0,
        };
        if !self.collision.has_collided {
            self.pos += v * h;
            self.yaw = wrap(self.yaw + self.yaw_rate * h);
            // On the ground (to rounding): landed, and no lower.
            if self.pos.z <= 1e-9 {
                self.pos.z = 0.0;
                self.landed = true;
            } else {
                self.landed = false;
            }
            self.test_collision();
        }
        self.t += h;
        let arrived =
            matches!(self.motion, Motion::ToPosition { target, .. } if (target - self.pos).length() <= ARRIVED);
        if self.t >= until - 1e-12 || arrived || self.collision.has_collided {
            if self.motion != Motion::Hover {
                self.finish_command();
                self.motion = Motion::Hover;
            }
            if self.collision.has_collided {
                self.vel = DVec3::ZERO;
            }
        }
    }

    /// Distance from the vehicle to the nearest obstacle (fixed or moving,
    /// at the current time), not counting the ground.
    pub fn obstacle_clearance(&mut self) -> f64 {
        let fixed = self.world.obstacle_clearance(self.pos, 2.0 * self.crash_distance, &mut self.scratch);
        self.world.scene.movers.iter().map(|m| query::signed_distance(self.pos, &m.at(self.t))).fold(fixed, f64::min)
    }

    fn test_collision(&mut self) {
        if self.obstacle_clearance() < self.crash_distance {
            let p = frames::to_ned(self.pos);
            self.collision = CollisionInfo {
                has_collided: true,
                position: p,
                impact_point: p,
                penetration_depth: 0.0,
                time_stamp: nanos(self.t),
                object_name: "obstacle".into(),
                object_id: 0,
                ..CollisionInfo::default()
            };
        }
    }

    /// The camera's per-pixel planar depth from the vehicle now.
    pub fn depth_image(&mut self, camera: &uavnav_sim::sensor::DepthCamera, out: &mut [f64]) {
        let view = View { pos: self.pos, yaw: self.yaw, t: self.t };
        self.world.depth_image(camera, view, &mut self.scratch, out);
    }
}

/// Seconds of simulated time as AirSim's nanosecond time stamps.
pub fn nanos(t: f64) -> u64 {
    (t * 1e9).round() as u64
}

fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    (a + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI
}
