//! `uavnav ros2 node`: the loop. It subscribes to the depth image, its
//! camera info, the odometry and the goal; checks and keeps the latest of
//! each (`inputs.rs`, `depth_image.rs`); on a new image, at most once a
//! control period Δt (the rate the policy was trained at), runs a control
//! step (`control.rs`) and publishes its setpoint (`setpoint.rs`) stamped
//! with the image's stamp — and PX4's offboard pair with it, if asked.
//! Each goal it accepts is echoed on `goal_accepted`.
//! The watchdog: when no setpoint has gone out for a period because an
//! input is missing or older than the limit (its age is the time since it
//! arrived), a hover setpoint goes out and a warning (at most one a
//! second). The first camera info decides whether the camera can stand in
//! for the trained one; one that cannot ends the node with the reason.
//!
//! In lockstep (a world that waits on each setpoint, `uavnav ros2 sim
//! --lockstep`) every topic is reliable, and a control step runs on each
//! image once the odometry of the same stamp has arrived: one world step,
//! one setpoint. An image of a stamp already answered (the world sent it
//! again) gets the same setpoint again; there is no watchdog, since the
//! world's time stands still while it waits.

use crate::camera::{CameraError, Intrinsics};
use crate::control::{Act, Control};
use crate::dds::{self, dds, DdsError, Drops};
use crate::depth_image;
use crate::front_end::FrontEnd;
use crate::inputs::{self, Odom};
use crate::msgs::builtin::Time;
use crate::msgs::geometry::{PoseStamped, TwistStamped};
use crate::msgs::nav::Odometry;
use crate::msgs::px4::{OffboardControlMode, TrajectorySetpoint};
use crate::msgs::sensor::{CameraInfo, Image};
use crate::setpoint;
use crate::topics::{self, Topics};
use mio::{Events, Poll, PollOpt, Ready, Token};
use ros2_client::Publisher;
use std::time::{Duration, Instant, SystemTime};
use uavnav_sim::dynamics::Command;
use uavnav_sim::rollout::Policy;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::task::TaskConfig;
use uavnav_sim::Stop;

#[derive(Debug, thiserror::Error)]
pub enum NodeError {
    #[error(transparent)]
    Dds(#[from] DdsError),
    #[error(transparent)]
    Camera(#[from] CameraError),
}

/// The node's settings (`uavnav ros2 node` flags).
#[derive(Clone, Debug, PartialEq)]
pub struct NodeConfig {
    pub topics: Topics,
    /// The oldest an image or odometry may be, seconds.
    pub max_age: f64,
    /// The control period, seconds (the trained Δt by default).
    pub period: f64,
    /// Also publish PX4's offboard pair.
    pub px4: bool,
    /// Step with a world that waits on each setpoint (the module's header).
    pub lockstep: bool,
    pub domain_id: u16,
}

/// What the node did, for its last line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    pub setpoints: u64,
    pub hovers: u64,
    pub dropped: u64,
    /// Image in → setpoint out of each control step that flew, ms: from
    /// the wake at which the image was taken from DDS (its fragments
    /// reassembled) to the setpoint's publication; the first `MAX_TIMED`.
    pub latencies_ms: Vec<f64>,
}

/// How many control steps' latencies a report keeps (a 3-hour flight at 10 Hz).
pub const MAX_TIMED: usize = 100_000;

impl Report {
    /// The median and the 99th percentile of the latencies, ms.
    pub fn latency(&self) -> Option<(f64, f64)> {
        let mut v = self.latencies_ms.clone();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let at = |q: f64| v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
        Some((at(0.5), at(0.99)))
    }
}

/// What the policy was trained on: the task (Δt, limits), the camera, the
/// observation and action sizes.
pub struct Trained<'a> {
    pub task: &'a TaskConfig,
    pub camera: &'a DepthCamera,
    pub obs_dim: usize,
    pub act_dim: usize,
}

struct Outputs {
    setpoint: Publisher<TwistStamped>,
    goal_accepted: Publisher<PoseStamped>,
    px4: Option<(Publisher<OffboardControlMode>, Publisher<TrajectorySetpoint>)>,
}

impl Outputs {
    fn send(&self, c: Command, yaw: f64, stamp: Time, frame: &str) -> Result<(), NodeError> {
        self.setpoint.publish(setpoint::twist(c, yaw, stamp, frame)).map_err(dds)?;
        if let Some((mode, sp)) = &self.px4 {
            let micros = SystemTime::now().duration_since(SystemTime::UNIX_EPOCH).map_or(0, |d| d.as_micros() as u64);
            let (m, s) = setpoint::px4(c, yaw, micros);
            mode.publish(m).map_err(dds)?;
            sp.publish(s).map_err(dds)?;
        }
        Ok(())
    }
}

/// Runs the node until `stop` is requested; a hover setpoint goes out last.
pub fn run(
    trained: Trained,
    policy: &mut dyn Policy,
    cfg: &NodeConfig,
    stop: &Stop,
    log: &mut dyn FnMut(&str),
) -> Result<Report, NodeError> {
    let mut node = dds::node("uavnav_policy", cfg.domain_id)?;
    let t = &cfg.topics;
    let input = if cfg.lockstep { topics::reliable(10) } else { topics::sensor_data() };
    let images = dds::subscribe::<Image>(&mut node, &t.image, &input)?;
    let infos = dds::subscribe::<CameraInfo>(&mut node, &t.camera_info, &input)?;
    let odoms = dds::subscribe::<Odometry>(&mut node, &t.odometry, &input)?;
    // Best effort matches publishers of either reliability (RViz's is reliable).
    let goals = dds::subscribe::<PoseStamped>(&mut node, &t.goal, &input)?;
    let qos = if cfg.lockstep { topics::reliable(10) } else { topics::sensor_data() };
    let out = Outputs {
        setpoint: dds::publisher(&mut node, &t.setpoint, &qos)?,
        goal_accepted: dds::publisher(&mut node, &t.goal_accepted, &topics::reliable(10))?,
        px4: match cfg.px4 {
            true => Some((
                dds::publisher(&mut node, &t.px4_mode, &topics::reliable(10))?,
                dds::publisher(&mut node, &t.px4_setpoint, &topics::reliable(10))?,
            )),
            false => None,
        },
    };
    let poll = Poll::new().map_err(dds)?;
    poll.register(&images, Token(0), Ready::readable(), PollOpt::edge()).map_err(dds)?;
    poll.register(&infos, Token(1), Ready::readable(), PollOpt::edge()).map_err(dds)?;
    poll.register(&odoms, Token(2), Ready::readable(), PollOpt::edge()).map_err(dds)?;
    poll.register(&goals, Token(3), Ready::readable(), PollOpt::edge()).map_err(dds)?;
    log(&format!(
        "ros2 node: listening on {}, {}, {}, {}; setpoints on {}{} {}",
        t.image,
        t.camera_info,
        t.odometry,
        t.goal,
        t.setpoint,
        if cfg.px4 { format!(" and PX4's {}, {}", t.px4_mode, t.px4_setpoint) } else { String::new() },
        if cfg.lockstep { "in lockstep, one per world step".to_string() } else { format!("every {:.3} s", cfg.period) }
    ));

    let (period, max_age) = (Duration::from_secs_f64(cfg.period), Duration::from_secs_f64(cfg.max_age));
    let mut control = Control::new(trained.task, trained.obs_dim, trained.act_dim);
    let mut latest = Latest::new();
    let (mut last_sent, mut last_warned) = (None::<Instant>, None::<Instant>);
    let mut events = Events::with_capacity(16);
    // The watchdog's period: the control period, or 0.1 s when every image is stepped on.
    let watch = if period.is_zero() { Duration::from_millis(100) } else { period };
    let tick = watch.min(Duration::from_millis(50)) / 2;
    while !stop.requested() {
        poll.poll(&mut events, Some(tick)).map_err(dds)?;
        latest.drops.tick(log);
        let now = Instant::now();
        if let Some(info) = dds::latest(&infos, &mut latest.drops, log) {
            latest.camera(&trained, &info, log)?;
        }
        if let Some(m) = dds::latest(&odoms, &mut latest.drops, log) {
            match inputs::odometry(&m) {
                Ok(o) => latest.odom = Some((o, now)),
                Err(e) => latest.drops.dropped(e.to_string(), log),
            }
        }
        for m in dds::take(&goals, &mut latest.drops, log) {
            latest.goal(&m, &mut control, log);
            if latest.goal.as_ref() == Some(&m) {
                out.goal_accepted.publish(m).map_err(dds)?;
            }
        }
        if let Some(m) = dds::latest(&images, &mut latest.drops, log) {
            match latest.front.as_ref().map(|f| depth_image::check(&m, f.camera())) {
                Some(Ok(_)) => latest.image = Some((m, now)),
                Some(Err(e)) => latest.drops.dropped(e.to_string(), log),
                None => latest.drops.dropped("image dropped: no camera info yet".into(), log),
            }
        }
        let act = if cfg.lockstep {
            latest.lockstep(&mut control, policy)
        } else {
            let since_sent = last_sent.map(|t| now - t);
            match latest.not_ready(now, max_age) {
                // A fresh image, at most once a period: a control step on it.
                None if since_sent.is_none_or(|d| d >= period.mul_f64(0.9)) => latest.step(&mut control, policy),
                // The watchdog: nothing has gone out for a period.
                Some(why) if since_sent.is_none_or(|d| d >= watch) => Some((control.hover(why), Time::default(), None)),
                _ => None,
            }
        };
        let Some((act, stamp, arrived)) = act else { continue };
        let c = match act {
            Act::Fly(c) => c,
            Act::Hover(why) => {
                latest.report.hovers += 1;
                if last_warned.is_none_or(|t| now - t >= Duration::from_secs(1)) {
                    log(&format!("ros2 node: hover: {why}"));
                    last_warned = Some(now);
                }
                Command::default()
            }
        };
        let (yaw, frame) = latest.heading();
        out.send(c, yaw, stamp, &frame)?;
        latest.answered = Some((stamp, c));
        latest.report.setpoints += 1;
        if let (Some(t), true) = (arrived, latest.report.latencies_ms.len() < MAX_TIMED) {
            latest.report.latencies_ms.push(1e3 * t.elapsed().as_secs_f64());
        }
        last_sent = Some(now);
    }
    let (yaw, frame) = latest.heading();
    out.send(Command::default(), yaw, Time::default(), &frame)?;
    latest.drops.flush(log);
    latest.report.dropped = latest.drops.count();
    Ok(latest.report)
}

/// The latest inputs, each with when it arrived, and the counts so far.
struct Latest {
    front: Option<FrontEnd>,
    image: Option<(Image, Instant)>,
    odom: Option<(Odom, Instant)>,
    /// The goal message of the flight in progress.
    goal: Option<PoseStamped>,
    /// The image a control step last used (its arrival), so each is used once.
    used: Option<Instant>,
    /// The last setpoint's stamp and command (lockstep answers a repeated image with it).
    answered: Option<(Time, Command)>,
    report: Report,
    drops: Drops,
}

impl Latest {
    fn new() -> Latest {
        Latest {
            front: None,
            image: None,
            odom: None,
            goal: None,
            used: None,
            answered: None,
            report: Report::default(),
            drops: Drops::new("ros2 node"),
        }
    }

    /// A camera info: the front end for it, unless it is the one in use.
    /// The first one that cannot stand in for the trained camera ends the
    /// node (there is nothing to fly with); a later one is dropped, and
    /// the camera in use stays.
    fn camera(&mut self, trained: &Trained, info: &CameraInfo, log: &mut dyn FnMut(&str)) -> Result<(), NodeError> {
        let same =
            self.front.as_ref().is_some_and(|f| Intrinsics::from_camera_info(info).is_ok_and(|i| i == *f.camera()));
        if same {
            return Ok(());
        }
        match (FrontEnd::new(trained.task, trained.camera, info), &self.front) {
            (Ok(f), _) => {
                log(&format!("ros2 node: camera {:?}", f.camera()));
                self.front = Some(f);
            }
            (Err(e), None) => return Err(e.into()),
            (Err(e), Some(_)) => self.drops.dropped(format!("camera info dropped (the camera in use stays): {e}"), log),
        }
        Ok(())
    }

    /// A goal message: a new flight, if it is valid in the odometry's
    /// frame and not the flight's own goal message again.
    fn goal(&mut self, m: &PoseStamped, control: &mut Control, log: &mut dyn FnMut(&str)) {
        if self.goal.as_ref() == Some(m) {
            return;
        }
        match self.odom.as_ref().map(|(o, _)| inputs::goal(m, &o.frame_id)) {
            Some(Ok(g)) => {
                control.set_goal(g);
                self.goal = Some(m.clone());
                log(&format!("ros2 node: goal ({:.2}, {:.2}, {:.2})", g.x, g.y, g.z));
            }
            Some(Err(e)) => self.drops.dropped(e.to_string(), log),
            None => self.drops.dropped("goal dropped: no odometry yet, so its frame cannot be checked".into(), log),
        }
    }

    /// Why no control step can run now, if one cannot: an input missing
    /// or older than `max_age`.
    fn not_ready(&self, now: Instant, max_age: Duration) -> Option<String> {
        let stale = |what: &str, at: Option<Instant>| match at {
            None => Some(format!("no {what} yet")),
            Some(t) if now - t > max_age => {
                Some(format!("{what} is {:.2} s old (limit {:.2} s)", (now - t).as_secs_f64(), max_age.as_secs_f64()))
            }
            Some(_) => None,
        };
        stale("image", self.image.as_ref().map(|i| i.1))
            .or_else(|| stale("odometry", self.odom.as_ref().map(|o| o.1)))
            .or_else(|| self.front.is_none().then(|| "no camera info yet".to_string()))
    }

    /// A control step on the latest image, if no step has used it yet;
    /// its setpoint carries the image's stamp.
    /// Also when the image arrived, for the latency.
    fn step(&mut self, control: &mut Control, policy: &mut dyn Policy) -> Option<(Act, Time, Option<Instant>)> {
        let (Some((img, at)), Some((o, _)), Some(f)) = (&self.image, &self.odom, &mut self.front) else {
            return None;
        };
        if self.used == Some(*at) {
            return None;
        }
        self.used = Some(*at);
        Some((control.step(f, img, o, policy), img.header.stamp, Some(*at)))
    }

    /// Lockstep: a control step on the latest image once the odometry of
    /// its stamp is here; the same setpoint again for a stamp answered.
    fn lockstep(&mut self, control: &mut Control, policy: &mut dyn Policy) -> Option<(Act, Time, Option<Instant>)> {
        let (Some((img, at)), Some((o, _))) = (&self.image, &self.odom) else { return None };
        let stamp = img.header.stamp;
        if self.used == Some(*at) || o.stamp != stamp {
            return None;
        }
        match self.answered {
            Some((t, c)) if t == stamp => {
                self.used = Some(*at);
                Some((Act::Fly(c), stamp, None))
            }
            _ => self.step(control, policy),
        }
    }

    /// The heading and world frame a setpoint is expressed in.
    fn heading(&self) -> (f64, String) {
        self.odom.as_ref().map_or((0.0, String::new()), |(o, _)| (o.yaw, o.frame_id.clone()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: of 1..=100 ms the median is the 50th, the 99th percentile the 99th.
    #[test]
    fn latency_quantiles() {
        let r = Report { latencies_ms: (1..=100).rev().map(f64::from).collect(), ..Report::default() };
        assert_eq!(r.latency(), Some((50.0, 99.0)));
        assert_eq!(Report::default().latency(), None);
    }
}
