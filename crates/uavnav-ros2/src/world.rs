//! `uavnav ros2 sim`: our simulator as a ROS 2 world. Each step it
//! publishes `/clock` (simulated time), the depth image with its camera
//! info and the odometry, all stamped with the step's simulated time, and
//! each episode's goal; it flies the setpoints it receives (`world_msgs`)
//! and starts an episode again on a reset message. The episodes are the
//! test set's (seeds `TEST_SEED_BASE + i`) and are recorded as
//! `uavnav eval` records them (`rollout::Recorder`).
//!
//! Lockstep (`--lockstep`, with `uavnav ros2 node --lockstep`): every
//! topic reliable; an episode begins once the node has echoed its goal on
//! `goal_accepted`; the world then advances one step only on the setpoint
//! stamped with the image it answers, sending the step again while none
//! comes — so a node and a world together fly the in-process evaluation's
//! episodes. Otherwise the world runs in real time (times `rate`), flying
//! the newest setpoint each period, or a hover when none is newer than
//! `max_age`.

use crate::dds::{self, Drops};
use crate::msgs::builtin::{Clock, Time};
use crate::topics::Topics;
pub use crate::world_io::WorldError;
use crate::world_io::{Io, Step};
use crate::world_msgs::{self, Frames};
use mio::Events;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use uavnav_sim::dynamics::{self, Command};
use uavnav_sim::env::Env;
use uavnav_sim::rollout::{Episode, Recorder};
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::task::TaskConfig;
use uavnav_sim::Stop;

/// The world's settings (`uavnav ros2 sim` flags).
#[derive(Clone, Debug, PartialEq)]
pub struct WorldConfig {
    pub topics: Topics,
    pub frames: Frames,
    pub lockstep: bool,
    /// The episodes' seeds, in order.
    pub seeds: Vec<u64>,
    /// Real time: the oldest setpoint still flown, seconds.
    pub max_age: f64,
    /// Real time: simulated seconds per wall-clock second.
    pub rate: f64,
    /// Lockstep: how long to wait for a setpoint before giving up, seconds.
    pub max_wait: f64,
    /// Where to record the flight as a rosbag2.
    pub record: Option<PathBuf>,
    pub domain_id: u16,
}

/// What the world flew.
#[derive(Debug, Default)]
pub struct Flown {
    pub episodes: Vec<Episode>,
    pub setpoints: u64,
    pub dropped: u64,
    pub resets: u64,
    pub bag: Option<PathBuf>,
}

/// The env the world flies and what the policy side must be told of it.
pub struct Vehicle<'a> {
    pub env: &'a mut dyn Env,
    pub task: &'a TaskConfig,
    pub camera: &'a DepthCamera,
}

/// Flies `cfg.seeds`' episodes (or until `stop`), recording the bag if asked.
pub fn run(v: Vehicle, cfg: &WorldConfig, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Flown, WorldError> {
    if v.env.telemetry().is_none() || v.env.depth_image().is_none() {
        return Err(WorldError::Env("the env has no vehicle with a depth camera to publish".into()));
    }
    let io = Io::open(cfg)?;
    let t = &cfg.topics;
    log(&format!(
        "ros2 sim: publishing {}, {}, {}, {}, {}; flying {}{}",
        t.clock,
        t.image,
        t.camera_info,
        t.odometry,
        t.goal,
        t.setpoint,
        if cfg.lockstep { " in lockstep".to_string() } else { format!(" in real time ×{}", cfg.rate) }
    ));
    let mut w = World {
        v,
        cfg,
        io,
        drops: Drops::new("ros2 sim"),
        flown: Flown::default(),
        clock: 0.0,
        timing: Timing::default(),
    };
    let mut i = 0;
    while i < cfg.seeds.len() && !stop.requested() {
        match w.episode(cfg.seeds[i], stop, log)? {
            Some(e) => {
                log(&format!(
                    "ros2 sim: episode {} (seed {}): {} after {} steps",
                    i,
                    e.seed,
                    e.outcome.as_str(),
                    e.length
                ));
                w.flown.episodes.push(e);
                i += 1;
            }
            None if stop.requested() => break,
            None => {
                w.flown.resets += 1;
                log(&format!("ros2 sim: reset: episode {i} (seed {}) starts again", cfg.seeds[i]));
            }
        }
    }
    let World { io, mut flown, mut drops, .. } = w;
    drops.flush(log);
    flown.dropped = drops.count();
    flown.bag = io.finish()?;
    Ok(flown)
}

struct World<'a, 'c> {
    v: Vehicle<'a>,
    cfg: &'c WorldConfig,
    io: Io,
    drops: Drops,
    flown: Flown,
    /// Simulated time, s: Δt a step, and Δt between episodes, so every
    /// step's stamp is its own over the whole run.
    clock: f64,
    timing: Timing,
}

impl World<'_, '_> {
    /// The messages of the env's state now.
    fn state(&self) -> Step {
        let stamp = Time::from_seconds(self.clock);
        // Both exist: `run` checked the env has them.
        let t = self.v.env.telemetry().expect("checked in run");
        let img = self.v.env.depth_image().expect("checked in run");
        let f = &self.cfg.frames;
        Step {
            stamp,
            yaw: t.yaw,
            clock: Clock { clock: stamp },
            info: world_msgs::camera_info(self.v.camera, stamp, &f.camera),
            image: world_msgs::depth_image(&img, stamp, &f.camera),
            odom: world_msgs::odometry(&t, stamp, f),
            goal: world_msgs::goal(&t, stamp, &f.world),
        }
    }

    /// Whether a reset was asked for (each message is recorded).
    fn reset_asked(&mut self, log: &mut dyn FnMut(&str)) -> Result<bool, WorldError> {
        let asked = dds::take(&self.io.resets, &mut self.drops, log);
        let at = Time::from_seconds(self.clock);
        for m in &asked {
            self.io.record_reset(m, at)?;
        }
        Ok(!asked.is_empty())
    }

    /// The setpoints that arrived, checked (each recorded): the command of
    /// the last valid one stamped `want` (any stamp if `None`; the others
    /// answer earlier steps).
    fn setpoints(
        &mut self,
        yaw: f64,
        want: Option<Time>,
        log: &mut dyn FnMut(&str),
    ) -> Result<Option<Command>, WorldError> {
        let mut last = None;
        let at = Time::from_seconds(self.clock);
        for m in dds::take(&self.io.setpoints, &mut self.drops, log) {
            self.io.record_setpoint(&m, at)?;
            match world_msgs::command(&m, yaw, &self.cfg.frames.world) {
                Ok(c) if want.is_none_or(|t| t == m.header.stamp) => last = Some(c),
                Ok(_) => {}
                Err(e) => self.drops.dropped(e.to_string(), log),
            }
        }
        Ok(last)
    }

    /// One episode from `seed`: `None` if a reset (or `stop`) ended it first.
    fn episode(&mut self, seed: u64, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Option<Episode>, WorldError> {
        if self.flown.episodes.len() + self.flown.resets as usize > 0 {
            self.clock += self.v.task.dt;
        }
        self.v.env.reset(Some(seed));
        let mut rec = Recorder::begin(&*self.v.env, seed, true);
        let s = self.state();
        if self.cfg.lockstep && !self.goal_accepted(&s, stop, log)? {
            return Ok(None);
        }
        self.timing = Timing::default();
        let mut action = vec![0.0f32; self.v.env.spec().act_dim];
        let mut s = s;
        loop {
            let c = match self.cfg.lockstep {
                true => self.answer(&s, stop, log)?,
                false => self.in_real_time(&s, stop, log)?,
            };
            let Some(c) = c else { return Ok(None) };
            self.flown.setpoints += 1;
            dynamics::action_of(self.v.task, c, &mut action);
            let step = self.v.env.step(&action).map_err(|e| WorldError::Env(e.to_string()))?;
            self.clock += self.v.task.dt;
            if let Some(e) = rec.step(&*self.v.env, &action, &step) {
                return Ok(Some(e));
            }
            s = self.state();
        }
    }

    /// Lockstep: offers the episode's goal until the node echoes it (`true`),
    /// or a reset or `stop` comes first (`false`).
    fn goal_accepted(&mut self, s: &Step, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<bool, WorldError> {
        let late = format!(
            "no node accepted the goal within {} s (is `uavnav ros2 node RUN_DIR --lockstep` running on domain {}?)",
            self.cfg.max_wait, self.cfg.domain_id
        );
        let accepted = self.until_answered(
            |io, first| io.offer_goal(s, first),
            |w, log| {
                let echoed = dds::take(&w.io.accepted, &mut w.drops, log).contains(&s.goal);
                w.setpoints(s.yaw, None, log)?; // answers to nothing yet: recorded, not flown
                Ok(echoed.then_some(()))
            },
            late,
            stop,
            log,
        )?;
        Ok(accepted.is_some())
    }

    /// Lockstep: sends the step until the setpoint stamped with it comes;
    /// its command, or `None` on a reset or `stop`.
    fn answer(&mut self, s: &Step, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Option<Command>, WorldError> {
        let late =
            format!("no setpoint answered the step at {:.3} s within {} s", s.stamp.seconds(), self.cfg.max_wait);
        self.until_answered(
            |io, first| io.send_step(s, first),
            |w, log| w.setpoints(s.yaw, Some(s.stamp), log),
            late,
            stop,
            log,
        )
    }

    /// Sends (`send`, told whether it is the first time) every `RESEND`
    /// until `answered` has the answer; `None` on a reset or `stop`; the
    /// error `late` after `max_wait` without one.
    fn until_answered<T>(
        &mut self,
        send: impl Fn(&mut Io, bool) -> Result<(), WorldError>,
        mut answered: impl FnMut(&mut Self, &mut dyn FnMut(&str)) -> Result<Option<T>, WorldError>,
        late: String,
        stop: &Stop,
        log: &mut dyn FnMut(&str),
    ) -> Result<Option<T>, WorldError> {
        let deadline = Instant::now() + Duration::from_secs_f64(self.cfg.max_wait);
        let mut events = Events::with_capacity(8);
        for n in 0.. {
            send(&mut self.io, n == 0)?;
            let resend = Instant::now() + RESEND;
            while Instant::now() < resend {
                if stop.requested() || self.reset_asked(log)? {
                    return Ok(None);
                }
                if let Some(t) = answered(self, log)? {
                    return Ok(Some(t));
                }
                self.io.wait(&mut events, TICK)?;
                self.drops.tick(log);
            }
            if Instant::now() > deadline {
                return Err(WorldError::NoAnswer(late));
            }
        }
        unreachable!("the loop returns")
    }

    /// Real time: sends the step, waits out the period and returns the
    /// newest setpoint's command, or a hover if none is newer than
    /// `max_age`; `None` on a reset or `stop`.
    fn in_real_time(
        &mut self,
        s: &Step,
        stop: &Stop,
        log: &mut dyn FnMut(&str),
    ) -> Result<Option<Command>, WorldError> {
        self.io.send_step(s, true)?;
        let now = Instant::now();
        if self.timing.goal_offered.is_none_or(|t| now - t >= Duration::from_secs(1)) {
            let first = self.timing.goal_offered.is_none();
            self.io.offer_goal(s, first)?;
            self.timing.goal_offered = Some(now);
        }
        let period = Duration::from_secs_f64(self.v.task.dt / self.cfg.rate);
        let until = *self.timing.next_tick.get_or_insert(now) + period;
        let mut events = Events::with_capacity(8);
        loop {
            if stop.requested() || self.reset_asked(log)? {
                return Ok(None);
            }
            if let Some(c) = self.setpoints(s.yaw, None, log)? {
                self.timing.held = Some((c, Instant::now()));
            }
            let now = Instant::now();
            if now >= until {
                break;
            }
            self.io.wait(&mut events, (until - now).min(TICK))?;
            self.drops.tick(log);
        }
        // Behind by more than a period (a slow machine): start timing afresh.
        self.timing.next_tick = Some(if Instant::now() - until > period { Instant::now() } else { until });
        let max_age = Duration::from_secs_f64(self.cfg.max_age);
        match self.timing.held {
            Some((c, at)) if at.elapsed() <= max_age => Ok(Some(c)),
            held => {
                let now = Instant::now();
                if self.timing.warned.is_none_or(|t| now - t >= Duration::from_secs(1)) {
                    let why = held.map_or("no setpoint yet".to_string(), |(_, at)| {
                        format!(
                            "the last setpoint is {:.2} s old (limit {:.2} s)",
                            at.elapsed().as_secs_f64(),
                            self.cfg.max_age
                        )
                    });
                    log(&format!("ros2 sim: hover: {why}"));
                    self.timing.warned = Some(now);
                }
                Ok(Some(Command::default()))
            }
        }
    }
}

/// How often a step (or a goal) is sent again while no answer comes, and
/// how long one wait for messages lasts.
const RESEND: Duration = Duration::from_millis(500);
const TICK: Duration = Duration::from_millis(20);

/// Real time's clock: the next period's end, the setpoint in force and
/// when it arrived, when the goal was last offered and a hover last said.
#[derive(Default)]
struct Timing {
    next_tick: Option<Instant>,
    held: Option<(Command, Instant)>,
    goal_offered: Option<Instant>,
    warned: Option<Instant>,
}
