//! The state vector of Eq. 9 (3D) and Eq. 13 (2D), each component mapped to
//! [0, 1] as the public code does (`configs/scenarios/*.toml` has the scales).

use super::{Mode, TaskConfig};
use glam::DVec3;
use std::f64::consts::PI;

/// `wrap` of Eq. 12: an angle into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let mut w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w -= 2.0 * PI;
    }
    w
}

/// The geometric quantities the state and reward are made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Relative {
    /// Eq. 10: horizontal distance to the goal.
    pub d_xy: f64,
    /// Eq. 11: `z − z_g` (positive when above the goal).
    pub dz: f64,
    /// Eq. 12: heading error to the goal, in (−π, π].
    pub dpsi: f64,
}

impl Relative {
    pub fn new(pos: DVec3, yaw: f64, goal: DVec3) -> Self {
        let d = goal - pos;
        Relative { d_xy: d.truncate().length(), dz: pos.z - goal.z, dpsi: wrap_angle(d.y.atan2(d.x) - yaw) }
    }
}

/// Writes the normalised state into `out` (length `bands + 3` in 2D, `+ 5` in 3D).
pub fn write_state(cfg: &TaskConfig, risks: &[f64], rel: &Relative, d0: f64, v_xy: f64, v_z: f64, out: &mut [f32]) {
    let unit = |x: f64| x.clamp(0.0, 1.0) as f32;
    let n = risks.len();
    for (o, p) in out.iter_mut().zip(risks) {
        *o = unit(*p);
    }
    out[n] = unit(rel.d_xy / d0);
    match cfg.mode {
        Mode::TwoD => {
            out[n + 1] = unit(rel.dpsi / (2.0 * PI) + 0.5);
            out[n + 2] = unit(v_xy / cfg.v_xy_max);
        }
        Mode::ThreeD => {
            out[n + 1] = unit(rel.dz / (2.0 * cfg.dz_scale) + 0.5);
            out[n + 2] = unit(rel.dpsi / (2.0 * PI) + 0.5);
            out[n + 3] = unit(v_xy / cfg.v_xy_max);
            out[n + 4] = unit(v_z / (2.0 * cfg.v_z_max) + 0.5);
        }
    }
}

/// Names of the state components, in order (for logs and the gate display).
/// The state's components' names: the image's (`visual`, e.g. p1..p5),
/// then Eq. 9/13's others.
pub fn state_names(mode: Mode, visual: Vec<String>) -> Vec<String> {
    let mut names = visual;
    let rest: &[&str] = match mode {
        Mode::TwoD => &["d_xy", "dpsi", "v_xy"],
        Mode::ThreeD => &["d_xy", "dz", "dpsi", "v_xy", "v_z"],
    };
    names.extend(rest.iter().map(|s| s.to_string()));
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_half_open() {
        assert!((wrap_angle(PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-0.25) + 0.25).abs() < 1e-15);
    }

    #[test]
    fn relative_by_hand() {
        // Goal 3 m east and 4 m north, 2 m below; heading north.
        let r = Relative::new(DVec3::new(0.0, 0.0, 7.0), PI / 2.0, DVec3::new(3.0, 4.0, 5.0));
        assert!((r.d_xy - 5.0).abs() < 1e-12);
        assert!((r.dz - 2.0).abs() < 1e-12);
        assert!((r.dpsi - ((4.0f64).atan2(3.0) - PI / 2.0)).abs() < 1e-12);
    }
}
