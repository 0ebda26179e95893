//! AirSim's frame against ours. AirSim: NED (x north, y east, z down),
//! yaw clockwise seen from above, quaternions (w, x, y, z). Ours: x, y, z up,
//! yaw counter-clockwise seen from above. We map our x to north and our y to
//! west: `(n, e, d) = (x, −y, −z)`, `ψ_NED = −ψ` — a half turn about the x
//! axis, so both frames stay right-handed.

use crate::types::{Quaternionr, Vector3r};
use glam::DVec3;

pub fn to_ned(p: DVec3) -> Vector3r {
    Vector3r { x_val: p.x, y_val: -p.y, z_val: -p.z }
}

pub fn from_ned(v: Vector3r) -> DVec3 {
    DVec3::new(v.x_val, -v.y_val, -v.z_val)
}

/// The attitude of a level vehicle with our heading `yaw` (roll and pitch 0).
pub fn yaw_quaternion(yaw: f64) -> Quaternionr {
    let half = -0.5 * yaw; // NED yaw
    Quaternionr { w_val: half.cos(), x_val: 0.0, y_val: 0.0, z_val: half.sin() }
}

/// Our heading from an AirSim attitude (its yaw; roll and pitch dropped, as
/// our vehicle stays level).
pub fn yaw_of(q: Quaternionr) -> f64 {
    let (w, x, y, z) = (q.w_val, q.x_val, q.y_val, q.z_val);
    let ned_yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    -ned_yaw
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_and_headings_round_trip() {
        let p = DVec3::new(3.0, -4.0, 5.0);
        assert_eq!(to_ned(p), Vector3r { x_val: 3.0, y_val: 4.0, z_val: -5.0 });
        assert_eq!(from_ned(to_ned(p)), p);
        for yaw in [-3.0, -1.0, 0.0, 0.5, 2.9] {
            assert!((yaw_of(yaw_quaternion(yaw)) - yaw).abs() < 1e-12);
        }
        // Facing our +y (west, ψ = 90°) is AirSim's yaw −90°: q = (cos 45°, 0, 0, −sin 45°).
        let q = yaw_quaternion(std::f64::consts::FRAC_PI_2);
        assert!((q.w_val - 0.5f64.sqrt()).abs() < 1e-12 && (q.z_val + 0.5f64.sqrt()).abs() < 1e-12);
    }
}
