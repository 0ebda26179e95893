//! What `uavnav ros2 sim` publishes of its env — the depth image (`32FC1`,
//! the camera's true planar depth in metres, capped at its range) with its
//! camera info, the odometry (pose in the world frame, ENU = ours; twist,
//! the velocity command in force, in the body's FLU), the goal — and what
//! it makes of a setpoint: the command along the heading (the vehicle
//! flies forward only, so a sideways component is not flown), checked
//! like every input before it is flown.

use crate::camera::Intrinsics;
use crate::inputs::Dropped;
use crate::msgs::builtin::{Header, Time};
use crate::msgs::geometry::{Point, Pose, PoseStamped, PoseWithCovariance, Quaternion, Twist, TwistStamped};
use crate::msgs::geometry::{TwistWithCovariance, Vector3};
use crate::msgs::nav::Odometry;
use crate::msgs::sensor::{CameraInfo, Image};
use glam::{DQuat, EulerRot};
use uavnav_sim::dynamics::Command;
use uavnav_sim::env::{DepthImage, Telemetry};
use uavnav_sim::sensor::DepthCamera;

/// The frames the world's messages are in (REP 105's names).
#[derive(Clone, Debug, PartialEq)]
pub struct Frames {
    pub world: String,
    pub body: String,
    pub camera: String,
}

impl Default for Frames {
    fn default() -> Self {
        Frames { world: "odom".into(), body: "base_link".into(), camera: "camera_depth_optical_frame".into() }
    }
}

fn header(stamp: Time, frame: &str) -> Header {
    Header { stamp, frame_id: frame.to_string() }
}

/// The camera's intrinsics: a rectified pinhole, P = [K | 0].
pub fn camera_info(cam: &DepthCamera, stamp: Time, frame: &str) -> CameraInfo {
    let i = Intrinsics::of_camera(cam);
    CameraInfo {
        header: header(stamp, frame),
        width: i.width as u32,
        height: i.height as u32,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: [i.fx, 0.0, i.cx, 0.0, i.fy, i.cy, 0.0, 0.0, 1.0],
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [i.fx, 0.0, i.cx, 0.0, 0.0, i.fy, i.cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        ..CameraInfo::default()
    }
}

/// The depth image as `32FC1` metres, row 0 at the top.
pub fn depth_image(img: &DepthImage, stamp: Time, frame: &str) -> Image {
    Image {
        header: header(stamp, frame),
        height: img.height as u32,
        width: img.width as u32,
        encoding: "32FC1".into(),
        is_bigendian: 0,
        step: 4 * img.width as u32,
        data: img.depth.iter().flat_map(|&d| (d as f32).to_le_bytes()).collect(),
    }
}

/// The vehicle's attitude: ψ alone on the kinematic vehicle, the whole
/// Z-Y-X attitude (ψ, θ, φ) on a rigid body.
fn attitude(t: &Telemetry) -> Quaternion {
    let (roll, pitch) = t.body.as_ref().map_or((0.0, 0.0), |b| (b.roll, b.pitch));
    let q = DQuat::from_euler(EulerRot::ZYX, t.yaw, pitch, roll);
    Quaternion { x: q.x, y: q.y, z: q.z, w: q.w }
}

pub fn odometry(t: &Telemetry, stamp: Time, frames: &Frames) -> Odometry {
    let [x, y, z] = t.position;
    let [v_xy, v_z, omega] = t.command;
    Odometry {
        header: header(stamp, &frames.world),
        child_frame_id: frames.body.clone(),
        pose: PoseWithCovariance {
            pose: Pose { position: Point { x, y, z }, orientation: attitude(t) },
            ..Default::default()
        },
        twist: TwistWithCovariance {
            twist: Twist { linear: Vector3 { x: v_xy, y: 0.0, z: v_z }, angular: Vector3 { x: 0.0, y: 0.0, z: omega } },
            ..Default::default()
        },
    }
}

pub fn goal(t: &Telemetry, stamp: Time, frame: &str) -> PoseStamped {
    let [x, y, z] = t.goal;
    PoseStamped { header: header(stamp, frame), pose: Pose { position: Point { x, y, z }, ..Pose::default() } }
}

/// The command of a setpoint for a vehicle at heading `yaw`: v_xy the
/// velocity's component along the heading, v_z its vertical one, ω its
/// yaw rate. Dropped unless every number is finite, the stamp a time and
/// the frame the world's.
pub fn command(sp: &TwistStamped, yaw: f64, world: &str) -> Result<Command, Dropped> {
    let drop = |why: String| Dropped { topic: "setpoint", why };
    let (l, a) = (&sp.twist.linear, &sp.twist.angular);
    if let Some(x) = [l.x, l.y, l.z, a.x, a.y, a.z].into_iter().find(|x| !x.is_finite()) {
        return Err(drop(format!("twist holds {x}: every number must be finite")));
    }
    if !sp.header.stamp.is_valid() {
        return Err(drop(format!("stamp nanosec = {} is not a time (expected below 10^9)", sp.header.stamp.nanosec)));
    }
    if sp.header.frame_id != world {
        return Err(drop(format!("frame_id {:?} is not the world's {world:?}", sp.header.frame_id)));
    }
    let (s, c) = yaw.sin_cos();
    Ok(Command { v_xy: l.x * c + l.y * s, v_z: l.z, omega: a.z })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setpoint;

    /// By hand: the node's setpoint for a command at a heading gives the
    /// command back; a sideways velocity is not flown; bad ones are dropped.
    #[test]
    fn a_setpoint_is_the_command_it_was_made_from() {
        let c = Command { v_xy: 1.5, v_z: -0.25, omega: 0.4 };
        for yaw in [0.0, 1.0, -2.5, 3.1] {
            let sp = setpoint::twist(c, yaw, Time { sec: 1, nanosec: 2 }, "odom");
            let back = command(&sp, yaw, "odom").unwrap();
            assert!((back.v_xy - 1.5).abs() < 1e-15 && back.v_z == -0.25 && back.omega == 0.4, "{yaw}: {back:?}");
        }
        let mut sideways = setpoint::twist(Command::default(), 0.0, Time::default(), "odom");
        sideways.twist.linear.y = 2.0;
        assert_eq!(command(&sideways, 0.0, "odom").unwrap().v_xy, 0.0);
        let mut nan = sideways.clone();
        nan.twist.angular.z = f64::NAN;
        assert!(command(&nan, 0.0, "odom").unwrap_err().why.contains("NaN"));
        assert!(command(&sideways, 0.0, "map").unwrap_err().why.contains("\"map\""));
        let mut late = sideways;
        late.header.stamp.nanosec = 1_000_000_000;
        assert!(command(&late, 0.0, "odom").unwrap_err().why.contains("not a time"));
    }
}
