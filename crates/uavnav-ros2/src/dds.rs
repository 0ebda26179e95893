//! The DDS plumbing the node and the world share: topics, subscriptions
//! and publishers of our messages over `ros2-client`, taking the latest
//! samples of a subscription, and a log of dropped messages that a flood
//! cannot fill.

use crate::msgs::Message;
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher, Subscription,
};
use rustdds::QosPolicies;
use std::time::{Duration, Instant};

/// A DDS failure (creating a participant, a topic, a reader or writer; a write).
#[derive(Debug, thiserror::Error)]
#[error("ROS 2: {0}")]
pub struct DdsError(pub String);

pub fn dds(e: impl std::fmt::Display) -> DdsError {
    DdsError(e.to_string())
}

/// A ROS 2 node named `name` on DDS domain `domain_id` (no rosout).
pub fn node(name: &str, domain_id: u16) -> Result<Node, DdsError> {
    let ctx = Context::with_options(ContextOptions::new().domain_id(domain_id)).map_err(dds)?;
    let name = NodeName::new("/", name).map_err(|e| DdsError(format!("{e:?}")))?;
    ctx.new_node(name, NodeOptions::new().enable_rosout(false)).map_err(dds)
}

fn topic<M: Message>(node: &mut Node, name: &str, qos: &QosPolicies) -> Result<rustdds::Topic, DdsError> {
    let n = Name::parse(name).map_err(|e| DdsError(format!("topic name {name:?}: {e:?}")))?;
    node.create_topic(&n, MessageTypeName::new(M::PACKAGE, M::NAME), qos).map_err(dds)
}

pub fn subscribe<M: Message>(node: &mut Node, name: &str, qos: &QosPolicies) -> Result<Subscription<M>, DdsError> {
    let t = topic::<M>(node, name, qos)?;
    node.create_subscription::<M>(&t, None).map_err(dds)
}

pub fn publisher<M: Message>(node: &mut Node, name: &str, qos: &QosPolicies) -> Result<Publisher<M>, DdsError> {
    let t = topic::<M>(node, name, qos)?;
    node.create_publisher::<M>(&t, None).map_err(dds)
}

/// The samples waiting on a subscription, oldest first (at most `MAX_TAKE`
/// a call, so one flooded topic cannot starve the others); a sample that
/// does not decode is dropped with its reason.
pub fn take<M: Message>(s: &Subscription<M>, drops: &mut Drops, log: &mut dyn FnMut(&str)) -> Vec<M> {
    const MAX_TAKE: usize = 64;
    let mut out = Vec::new();
    for _ in 0..MAX_TAKE {
        match s.take() {
            Ok(Some((m, _))) => out.push(m),
            Ok(None) => break,
            Err(e) => drops.dropped(format!("{}/{} dropped: cannot decode: {e:?}", M::PACKAGE, M::NAME), log),
        }
    }
    out
}

/// The newest of the samples waiting (`take`'s last).
pub fn latest<M: Message>(s: &Subscription<M>, drops: &mut Drops, log: &mut dyn FnMut(&str)) -> Option<M> {
    take(s, drops, log).pop()
}

/// Dropped messages: how many, and their lines — at most `LINES` a
/// second, then how many more were dropped in it, so that a flood cannot
/// fill a log.
#[derive(Debug)]
pub struct Drops {
    who: &'static str,
    count: u64,
    second: Option<Instant>,
    lines: u32,
    silenced: u64,
}

impl Drops {
    const LINES: u32 = 10;

    /// `who` starts the summary lines (`ros2 node`).
    pub fn new(who: &'static str) -> Drops {
        Drops { who, count: 0, second: None, lines: 0, silenced: 0 }
    }

    pub fn count(&self) -> u64 {
        self.count
    }

    pub fn dropped(&mut self, why: String, log: &mut dyn FnMut(&str)) {
        self.count += 1;
        let now = Instant::now();
        if self.second.is_none_or(|t| now - t >= Duration::from_secs(1)) {
            self.flush(log);
            (self.second, self.lines) = (Some(now), 0);
        }
        if self.lines < Self::LINES {
            self.lines += 1;
            log(&why);
        } else {
            self.silenced += 1;
        }
    }

    /// Says how many drops went unsaid in a second that is over (called
    /// on every wake, so a flood's count is said even if it stops).
    pub fn tick(&mut self, log: &mut dyn FnMut(&str)) {
        if self.second.is_some_and(|t| t.elapsed() >= Duration::from_secs(1)) {
            self.flush(log);
        }
    }

    /// Says how many drops went unsaid, if any (at the end, too).
    pub fn flush(&mut self, log: &mut dyn FnMut(&str)) {
        if self.silenced > 0 {
            log(&format!("{}: {} more messages dropped in the last second", self.who, self.silenced));
            self.silenced = 0;
        }
    }
}
