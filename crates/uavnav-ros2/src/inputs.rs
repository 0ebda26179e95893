//! The node's inputs as it keeps them: each message checked before it is
//! stored — every number finite, the quaternion a rotation, the stamp a
//! time, the goal in the odometry's frame (there is no TF here) — and a
//! message that fails is dropped with the reason, never stored or flown.

use crate::frames::heading;
use crate::msgs::builtin::Time;
use crate::msgs::geometry::{Point, PoseStamped};
use crate::msgs::nav::Odometry;
use glam::DVec3;

/// Why a message was dropped (one line for the node's log).
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("{topic} dropped: {why}")]
pub struct Dropped {
    pub topic: &'static str,
    pub why: String,
}

/// The state estimate of an odometry message.
#[derive(Clone, Debug, PartialEq)]
pub struct Odom {
    pub position: DVec3,
    /// ψ of the body (FLU) in the world frame.
    pub yaw: f64,
    /// The world frame (`header.frame_id`).
    pub frame_id: String,
    pub stamp: Time,
}

fn point(p: &Point) -> DVec3 {
    DVec3::new(p.x, p.y, p.z)
}

fn not_finite(topic: &'static str, what: &str, xs: &[f64]) -> Result<(), Dropped> {
    match xs.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(Dropped { topic, why: format!("{what} holds {x}: every number must be finite") }),
        None => Ok(()),
    }
}

fn stamp(topic: &'static str, t: &Time) -> Result<(), Dropped> {
    if t.is_valid() {
        Ok(())
    } else {
        Err(Dropped { topic, why: format!("stamp nanosec = {} is not a time (expected below 10^9)", t.nanosec) })
    }
}

/// The estimate of `m`, if every number in it is finite and its
/// orientation a rotation.
pub fn odometry(m: &Odometry) -> Result<Odom, Dropped> {
    const T: &str = "odometry";
    let (p, q, tw) = (&m.pose.pose.position, &m.pose.pose.orientation, &m.twist.twist);
    not_finite(T, "pose", &[p.x, p.y, p.z, q.x, q.y, q.z, q.w])?;
    let (l, a) = (&tw.linear, &tw.angular);
    not_finite(T, "twist", &[l.x, l.y, l.z, a.x, a.y, a.z])?;
    not_finite(T, "covariance", &m.pose.covariance.0)?;
    not_finite(T, "covariance", &m.twist.covariance.0)?;
    stamp(T, &m.header.stamp)?;
    let yaw =
        heading(q).ok_or_else(|| Dropped { topic: T, why: format!("orientation {q:?} is not a unit quaternion") })?;
    Ok(Odom { position: point(p), yaw, frame_id: m.header.frame_id.clone(), stamp: m.header.stamp })
}

/// The goal of `m`, if finite and given in `world` (the odometry's frame).
pub fn goal(m: &PoseStamped, world: &str) -> Result<DVec3, Dropped> {
    const T: &str = "goal";
    let p = &m.pose.position;
    not_finite(T, "position", &[p.x, p.y, p.z])?;
    stamp(T, &m.header.stamp)?;
    if m.header.frame_id != world {
        return Err(Dropped {
            topic: T,
            why: format!(
                "frame_id {:?} is not the odometry's {world:?} (there is no TF here: send the goal in the odometry's frame)",
                m.header.frame_id
            ),
        });
    }
    Ok(point(p))
}
