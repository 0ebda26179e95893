//! The world's ends: its DDS node — the publishers of what it senses, the
//! subscriptions to setpoints, goal echoes and resets — and its recording,
//! and one step's messages as they are sent (`world.rs` runs the loop).

use crate::bag::{Bag, BagError, ChannelId};
use crate::dds::{self, dds, DdsError};
use crate::msgs::builtin::{Clock, Empty, Time};
use crate::msgs::geometry::{PoseStamped, TwistStamped};
use crate::msgs::nav::Odometry;
use crate::msgs::sensor::{CameraInfo, Image};
use crate::msgs::Message;
use crate::topics::{self, Topics};
use crate::world::WorldConfig;
use mio::{Events, Poll, PollOpt, Ready, Token};
use ros2_client::{Publisher, Subscription};
use std::path::PathBuf;
use std::time::Duration;

#[derive(Debug, thiserror::Error)]
pub enum WorldError {
    #[error(transparent)]
    Dds(#[from] DdsError),
    #[error(transparent)]
    Bag(#[from] BagError),
    #[error("{0}")]
    NoAnswer(String),
    #[error("the simulator: {0}")]
    Env(String),
}

pub(crate) struct Io {
    /// Kept alive: its publishers and subscriptions live in it.
    _node: ros2_client::Node,
    clock: Publisher<Clock>,
    info: Publisher<CameraInfo>,
    image: Publisher<Image>,
    odom: Publisher<Odometry>,
    goal: Publisher<PoseStamped>,
    pub(crate) setpoints: Subscription<TwistStamped>,
    pub(crate) accepted: Subscription<PoseStamped>,
    pub(crate) resets: Subscription<Empty>,
    poll: Poll,
    bag: Option<Recording>,
}

/// The bag and its channels.
struct Recording {
    bag: Bag,
    clock: ChannelId,
    info: ChannelId,
    image: ChannelId,
    odom: ChannelId,
    goal: ChannelId,
    setpoint: ChannelId,
    reset: ChannelId,
}

impl Recording {
    fn new(mut bag: Bag, t: &Topics) -> Result<Recording, BagError> {
        Ok(Recording {
            clock: bag.channel::<Clock>(&t.clock)?,
            info: bag.channel::<CameraInfo>(&t.camera_info)?,
            image: bag.channel::<Image>(&t.image)?,
            odom: bag.channel::<Odometry>(&t.odometry)?,
            goal: bag.channel::<PoseStamped>(&t.goal)?,
            setpoint: bag.channel::<TwistStamped>(&t.setpoint)?,
            reset: bag.channel::<Empty>(&t.reset)?,
            bag,
        })
    }
}

pub(crate) fn ns(t: Time) -> u64 {
    t.sec.max(0) as u64 * 1_000_000_000 + t.nanosec as u64
}

/// One step's messages, made once and sent as often as needed.
pub(crate) struct Step {
    pub(crate) stamp: Time,
    pub(crate) yaw: f64,
    pub(crate) clock: Clock,
    pub(crate) info: CameraInfo,
    pub(crate) image: Image,
    pub(crate) odom: Odometry,
    pub(crate) goal: PoseStamped,
}

impl Io {
    /// The world's node, its publishers and subscriptions, and the bag if one is recorded.
    pub(crate) fn open(cfg: &WorldConfig) -> Result<Io, WorldError> {
        let bag = match &cfg.record {
            Some(dir) => Some(Recording::new(Bag::create(dir)?, &cfg.topics)?),
            None => None,
        };
        let mut node = dds::node("uavnav_world", cfg.domain_id)?;
        let t = &cfg.topics;
        let sensors = if cfg.lockstep { topics::reliable(10) } else { topics::sensor_data() };
        let io = Io {
            clock: dds::publisher(&mut node, &t.clock, &topics::clock())?,
            info: dds::publisher(&mut node, &t.camera_info, &sensors)?,
            image: dds::publisher(&mut node, &t.image, &sensors)?,
            odom: dds::publisher(&mut node, &t.odometry, &sensors)?,
            goal: dds::publisher(&mut node, &t.goal, &topics::reliable(10))?,
            setpoints: dds::subscribe(&mut node, &t.setpoint, &sensors)?,
            accepted: dds::subscribe(&mut node, &t.goal_accepted, &topics::reliable(10))?,
            resets: dds::subscribe(&mut node, &t.reset, &topics::reliable(10))?,
            poll: Poll::new().map_err(dds)?,
            _node: node,
            bag,
        };
        io.poll.register(&io.setpoints, Token(0), Ready::readable(), PollOpt::edge()).map_err(dds)?;
        io.poll.register(&io.accepted, Token(1), Ready::readable(), PollOpt::edge()).map_err(dds)?;
        io.poll.register(&io.resets, Token(2), Ready::readable(), PollOpt::edge()).map_err(dds)?;
        Ok(io)
    }

    pub(crate) fn send<M: Message + Clone>(p: &Publisher<M>, m: &M) -> Result<(), WorldError> {
        p.publish(m.clone()).map_err(|e| WorldError::Dds(dds(e)))
    }

    fn record<M: Message>(
        &mut self,
        which: impl Fn(&Recording) -> ChannelId,
        m: &M,
        at: Time,
    ) -> Result<(), WorldError> {
        if let Some(r) = &mut self.bag {
            let c = which(r);
            r.bag.write(c, m, ns(at))?;
        }
        Ok(())
    }

    /// The goal, with the state it is given at (so that the node can check its frame).
    pub(crate) fn offer_goal(&mut self, s: &Step, first: bool) -> Result<(), WorldError> {
        Self::send(&self.clock, &s.clock)?;
        Self::send(&self.info, &s.info)?;
        Self::send(&self.odom, &s.odom)?;
        Self::send(&self.goal, &s.goal)?;
        if first {
            self.record(|r| r.goal, &s.goal, s.stamp)?;
        }
        Ok(())
    }

    /// The step's clock, camera info, odometry and image.
    pub(crate) fn send_step(&mut self, s: &Step, first: bool) -> Result<(), WorldError> {
        Self::send(&self.clock, &s.clock)?;
        Self::send(&self.info, &s.info)?;
        Self::send(&self.odom, &s.odom)?;
        Self::send(&self.image, &s.image)?;
        if first {
            self.record(|r| r.clock, &s.clock, s.stamp)?;
            self.record(|r| r.info, &s.info, s.stamp)?;
            self.record(|r| r.odom, &s.odom, s.stamp)?;
            self.record(|r| r.image, &s.image, s.stamp)?;
        }
        Ok(())
    }

    pub(crate) fn wait(&self, events: &mut Events, d: Duration) -> Result<(), WorldError> {
        self.poll.poll(events, Some(d)).map_err(|e| WorldError::Dds(dds(e)))?;
        Ok(())
    }

    /// A setpoint and a reset as they arrived, recorded at `at`.
    pub(crate) fn record_setpoint(&mut self, m: &TwistStamped, at: Time) -> Result<(), WorldError> {
        self.record(|r| r.setpoint, m, at)
    }

    pub(crate) fn record_reset(&mut self, m: &Empty, at: Time) -> Result<(), WorldError> {
        self.record(|r| r.reset, m, at)
    }

    /// Ends the recording, if there is one: the bag's directory.
    pub(crate) fn finish(self) -> Result<Option<PathBuf>, WorldError> {
        Ok(match self.bag {
            Some(r) => Some(r.bag.finish()?),
            None => None,
        })
    }
}
