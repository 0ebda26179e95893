//! Frames, and the conversions between them. ROS (REP 103, REP 105): the
//! world ENU (x east, y north, z up), the body FLU (x forward, y left, z
//! up), a camera's optical frame (x right, y down, z forward). Ours: a
//! right-handed world with z up and ψ counter-clockwise from +x, the body
//! FLU — taken as ENU as it is, so that a pose in an `odom` or `map` frame
//! is ours unchanged. PX4: the world NED (x north, y east, z down), the
//! body FRD, yaw clockwise from north.
//!
//! (`uavnav airsim-server` maps ours to AirSim's NED by a half turn about
//! x instead, since AirSim's world is not geographic; a policy sees only
//! relative quantities, so either is exact for it.)

use crate::msgs::geometry::Quaternion;
use glam::DVec3;
use std::f64::consts::FRAC_PI_2;
use uavnav_sim::task::state::wrap_angle;

/// A world vector in ENU as NED (and back: the map is its own inverse).
pub fn enu_to_ned(v: DVec3) -> DVec3 {
    DVec3::new(v.y, v.x, -v.z)
}

/// A heading ψ in ENU (from east, counter-clockwise) as PX4's yaw (from
/// north, clockwise), in (−π, π]; and back.
pub fn yaw_enu_to_ned(psi: f64) -> f64 {
    wrap_angle(FRAC_PI_2 - psi)
}

/// A body vector in FLU as FRD (its own inverse too).
pub fn flu_to_frd(v: DVec3) -> DVec3 {
    DVec3::new(v.x, -v.y, -v.z)
}

/// The heading ψ of a body whose attitude is `q` (body to world, FLU in
/// ENU): the angle of its x axis in the horizontal plane, Z-Y-X Euler
/// angles' first; `None` for a quaternion that is not one (norm far from 1,
/// or not finite).
pub fn heading(q: &Quaternion) -> Option<f64> {
    let n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    if !n2.is_finite() || (n2 - 1.0).abs() > 1e-3 {
        return None;
    }
    Some((2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Worked out by hand: east in ENU is (0, 1, 0) in NED, up is −z; a
    /// heading due east (ψ = 0) is PX4's yaw π/2, due north (ψ = π/2) is 0,
    /// north-west (3π/4) is −π/4; a quaternion turning FLU by θ about z has
    /// heading θ, and one tilted besides keeps it.
    #[test]
    fn conversions_by_hand() {
        assert_eq!(enu_to_ned(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(2.0, 1.0, -3.0));
        assert_eq!(enu_to_ned(enu_to_ned(DVec3::new(1.0, 2.0, 3.0))), DVec3::new(1.0, 2.0, 3.0));
        assert!((yaw_enu_to_ned(0.0) - FRAC_PI_2).abs() < 1e-15);
        assert!(yaw_enu_to_ned(FRAC_PI_2).abs() < 1e-15);
        assert!((yaw_enu_to_ned(0.75 * PI) + 0.25 * PI).abs() < 1e-15);
        assert!((yaw_enu_to_ned(yaw_enu_to_ned(0.3)) - 0.3).abs() < 1e-15);
        assert_eq!(flu_to_frd(DVec3::new(1.0, 1.0, 1.0)), DVec3::new(1.0, -1.0, -1.0));
        for theta in [0.0, 0.5, -2.0, 3.0] {
            let (s, c) = (0.5f64 * theta).sin_cos();
            let q = Quaternion { x: 0.0, y: 0.0, z: s, w: c };
            assert!((heading(&q).unwrap() - theta).abs() < 1e-12, "{theta}");
            // Then pitched nose down by 0.2 about the body's y: the same heading.
            let g = glam::DQuat::from_rotation_z(theta) * glam::DQuat::from_rotation_y(0.2);
            let tilted = Quaternion { x: g.x, y: g.y, z: g.z, w: g.w };
            assert!((heading(&tilted).unwrap() - theta).abs() < 1e-12, "{theta}");
        }
        assert_eq!(heading(&Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }), None);
        assert_eq!(heading(&Quaternion { x: f64::NAN, y: 0.0, z: 0.0, w: 1.0 }), None);
    }
}
