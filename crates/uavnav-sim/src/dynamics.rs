//! The simplified kinematics of Eq. 17 and the action rescaling of Eq. 36.

use crate::task::state::wrap_angle;
use crate::task::{Mode, TaskConfig};
use glam::DVec3;

/// A velocity command held for one step (Eq. 14, 18).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    pub v_xy: f64,
    pub v_z: f64,
    /// Yaw rate ω, rad/s.
    pub omega: f64,
}

/// Eq. 36: maps `a ∈ [−1, 1]` linearly onto `[lo, hi]`.
pub fn rescale(a: f64, lo: f64, hi: f64) -> f64 {
    lo + 0.5 * (a + 1.0) * (hi - lo)
}

/// The command of a policy output already clipped to [−1, 1]:
/// 2D `[v_xy, ω]`, 3D `[v_xy, v_z, ω]`.
pub fn command(cfg: &TaskConfig, a: &[f64]) -> Command {
    let w = cfg.yaw_rate_max();
    match cfg.mode {
        Mode::TwoD => Command { v_xy: rescale(a[0], 0.0, cfg.v_xy_max), v_z: 0.0, omega: rescale(a[1], -w, w) },
        Mode::ThreeD => Command {
            v_xy: rescale(a[0], 0.0, cfg.v_xy_max),
            v_z: rescale(a[1], -cfg.v_z_max, cfg.v_z_max),
            omega: rescale(a[2], -w, w),
        },
    }
}

/// The inverse of [`command`], for controllers that think in physical units.
pub fn action_of(cfg: &TaskConfig, c: Command, out: &mut [f32]) {
    let inv = |v: f64, lo: f64, hi: f64| ((2.0 * (v - lo) / (hi - lo)) - 1.0).clamp(-1.0, 1.0) as f32;
    let w = cfg.yaw_rate_max();
    match cfg.mode {
        Mode::TwoD => {
            out[0] = inv(c.v_xy, 0.0, cfg.v_xy_max);
            out[1] = inv(c.omega, -w, w);
        }
        Mode::ThreeD => {
            out[0] = inv(c.v_xy, 0.0, cfg.v_xy_max);
            out[1] = inv(c.v_z, -cfg.v_z_max, cfg.v_z_max);
            out[2] = inv(c.omega, -w, w);
        }
    }
}

/// Eq. 17: one step of `dt` seconds. Position moves along the heading held
/// during the step; the heading then turns by `ω dt`.
pub fn integrate(pos: DVec3, yaw: f64, c: Command, dt: f64) -> (DVec3, f64) {
    let (s, co) = yaw.sin_cos();
    let p = DVec3::new(pos.x + c.v_xy * co * dt, pos.y + c.v_xy * s * dt, pos.z + c.v_z * dt);
    (p, wrap_angle(yaw + c.omega * dt))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rescale_endpoints() {
        assert_eq!(rescale(-1.0, 0.0, 5.0), 0.0);
        assert_eq!(rescale(1.0, 0.0, 5.0), 5.0);
        assert_eq!(rescale(0.0, -2.0, 2.0), 0.0);
    }

    #[test]
    fn integrate_by_hand() {
        // 5 m/s heading 90 degrees for 0.1 s: 0.5 m north; turn 30 deg/s -> +3 deg.
        let c = Command { v_xy: 5.0, v_z: -2.0, omega: 30f64.to_radians() };
        let (p, y) = integrate(DVec3::new(1.0, 2.0, 5.0), std::f64::consts::FRAC_PI_2, c, 0.1);
        assert!((p - DVec3::new(1.0, 2.5, 4.8)).length() < 1e-12);
        assert!((y - 93f64.to_radians()).abs() < 1e-12);
    }
}
