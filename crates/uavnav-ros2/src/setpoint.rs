//! What the node publishes for a command (v_xy along the heading ψ, v_z,
//! ω: Eq. 14–16 and 18): a `TwistStamped` in the odometry's world frame
//! (ENU: the velocity v_xy·(cos ψ, sin ψ) horizontally and v_z up, the yaw
//! rate ω about up, counter-clockwise positive — the form MAVROS's
//! `setpoint_velocity/cmd_vel` takes), and PX4's offboard pair in NED
//! (velocity, and yaw rate clockwise positive about down; the position,
//! acceleration, jerk and yaw fields NaN, so PX4 controls velocity only).

use crate::frames::enu_to_ned;
use crate::msgs::builtin::{Header, Time};
use crate::msgs::geometry::{Twist, TwistStamped, Vector3};
use crate::msgs::px4::{OffboardControlMode, TrajectorySetpoint};
use glam::DVec3;
use uavnav_sim::dynamics::Command;

/// The world velocity of `c` flown at heading `yaw` (ENU).
pub fn world_velocity(c: Command, yaw: f64) -> DVec3 {
    let (s, co) = yaw.sin_cos();
    DVec3::new(c.v_xy * co, c.v_xy * s, c.v_z)
}

/// The setpoint of `c` at heading `yaw`, stamped `stamp` in `frame_id`.
pub fn twist(c: Command, yaw: f64, stamp: Time, frame_id: &str) -> TwistStamped {
    let v = world_velocity(c, yaw);
    TwistStamped {
        header: Header { stamp, frame_id: frame_id.to_string() },
        twist: Twist { linear: Vector3 { x: v.x, y: v.y, z: v.z }, angular: Vector3 { x: 0.0, y: 0.0, z: c.omega } },
    }
}

/// PX4's offboard pair for `c` at heading `yaw`, at `micros` µs.
pub fn px4(c: Command, yaw: f64, micros: u64) -> (OffboardControlMode, TrajectorySetpoint) {
    let mode = OffboardControlMode { timestamp: micros, velocity: true, ..OffboardControlMode::default() };
    let v = enu_to_ned(world_velocity(c, yaw));
    let nan = [f32::NAN; 3];
    let sp = TrajectorySetpoint {
        timestamp: micros,
        position: nan,
        velocity: [v.x as f32, v.y as f32, v.z as f32],
        acceleration: nan,
        jerk: nan,
        yaw: f32::NAN,
        yawspeed: -c.omega as f32,
    };
    (mode, sp)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: 2 m/s at ψ = 90° (north) climbing 0.5 m/s, turning left at
    /// 0.3 rad/s, is ENU (0, 2, 0.5) with ω = 0.3 about up, and NED
    /// (2, 0, −0.5) with yaw rate −0.3 about down.
    #[test]
    fn setpoints_by_hand() {
        let c = Command { v_xy: 2.0, v_z: 0.5, omega: 0.3 };
        let t = twist(c, std::f64::consts::FRAC_PI_2, Time { sec: 3, nanosec: 7 }, "odom");
        let l = t.twist.linear;
        assert!(l.x.abs() < 1e-15 && (l.y - 2.0).abs() < 1e-15 && l.z == 0.5 && t.twist.angular.z == 0.3);
        assert_eq!((t.header.frame_id.as_str(), t.header.stamp.sec), ("odom", 3));
        let (mode, sp) = px4(c, std::f64::consts::FRAC_PI_2, 42);
        assert!(mode.velocity && !mode.position && !mode.attitude && mode.timestamp == 42);
        assert!((sp.velocity[0] - 2.0).abs() < 1e-6 && sp.velocity[1].abs() < 1e-6 && sp.velocity[2] == -0.5);
        assert_eq!(sp.yawspeed, -0.3);
        assert!(sp.position.iter().chain(&sp.acceleration).chain(&sp.jerk).all(|x| x.is_nan()) && sp.yaw.is_nan());
    }
}
