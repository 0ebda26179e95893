//! The mixer: from a collective thrust T and a body torque τ to the four
//! rotor speeds, with PX4's saturation priorities — roll and pitch first
//! (scaled down only when they alone exceed the motors' range), then the
//! collective (shifted to fit, so that a thrust demand beyond the motors
//! gives up thrust, not attitude), yaw last (cut to what is left).
//!
//! The allocation of `motors::wrench` is A·t = (T, τx, τy, τz) with rows
//! (1, 1, 1, 1), d·(yᵢ), −d·(xᵢ) and −κ·(sᵢ) (d = arm/√2, κ = k_m/k_f);
//! its rows are orthogonal, so A⁻¹ = Aᵀ·diag(1/4, 1/4d², 1/4d², 1/4κ²).

use super::airframe::Airframe;
use super::motors::{POSITIONS, SPIN};
use glam::DVec3;

/// The speed commands for thrust `thrust` (N) and torque `tau` (N·m).
pub fn mix(thrust: f64, tau: DVec3, a: &Airframe) -> [f64; 4] {
    let m = &a.motor;
    let d = a.arm / std::f64::consts::SQRT_2;
    let (k_rp, k_yaw_t) = (0.25 / d, 0.25 * m.k_f / m.k_m);
    let (t_min, t_max) = (m.k_f * m.omega_min * m.omega_min, m.k_f * m.omega_max * m.omega_max);
    let (mut rp, mut yaw) = ([0.0; 4], [0.0; 4]);
    for i in 0..4 {
        let [x, y] = POSITIONS[i];
        rp[i] = (y * tau.x - x * tau.y) * k_rp;
        yaw[i] = -SPIN[i] * tau.z * k_yaw_t;
    }
    let (lo, hi) = rp.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let spread = hi - lo;
    if spread > t_max - t_min {
        let k = (t_max - t_min) / spread;
        rp.iter_mut().for_each(|v| *v *= k);
    }
    let (lo, hi) = rp.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    // The collective, shifted into what roll and pitch leave.
    let base = (thrust / 4.0).clamp(t_min - lo, (t_max - hi).max(t_min - lo));
    // Yaw: the largest share of it that keeps every motor in range.
    let mut k_yaw: f64 = 1.0;
    for i in 0..4 {
        let t = base + rp[i];
        if yaw[i] > 0.0 {
            k_yaw = k_yaw.min(((t_max - t) / yaw[i]).max(0.0));
        } else if yaw[i] < 0.0 {
            k_yaw = k_yaw.min(((t_min - t) / yaw[i]).max(0.0));
        }
    }
    let (mut out, inv_k_f) = ([0.0; 4], 1.0 / m.k_f);
    for i in 0..4 {
        let t = (base + rp[i] + k_yaw * yaw[i]).clamp(t_min, t_max);
        out[i] = (t * inv_k_f).sqrt();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::motors::wrench;

    /// Within the motors' range the mixer inverts the allocation exactly.
    #[test]
    fn mix_inverts_the_allocation() {
        let a = Airframe::resolve("s500").unwrap();
        let (t, tau) = (16.0, DVec3::new(0.3, -0.2, 0.05));
        let (t2, tau2) = wrench(&mix(t, tau, &a), &a);
        assert!((t2 - t).abs() < 1e-9 && (tau2 - tau).length() < 1e-9, "{t2} {tau2:?}");
    }

    /// A positive yaw torque demand (counter-clockwise seen from above)
    /// speeds up the clockwise rotors 2 and 3.
    #[test]
    fn yaw_torque_through_the_mixer_has_its_sign() {
        let a = Airframe::resolve("s500").unwrap();
        let w = mix(a.mass * 9.81, DVec3::new(0.0, 0.0, 0.1), &a);
        assert!(w[2] > w[0] && w[3] > w[1] && (w[0] - w[1]).abs() < 1e-9);
        assert!(wrench(&w, &a).1.z > 0.0);
    }

    /// A thrust demand beyond the motors keeps the roll and pitch torques
    /// and gives up collective thrust and, last, yaw.
    #[test]
    fn saturation_keeps_attitude_before_thrust_and_yaw() {
        let a = Airframe::resolve("s500").unwrap();
        let tau = DVec3::new(0.5, 0.3, 0.2);
        let w = mix(1000.0, tau, &a);
        let (t, got) = wrench(&w, &a);
        let t_max = 4.0 * a.motor.k_f * a.motor.omega_max.powi(2);
        assert!(t < t_max && t > 0.8 * t_max, "{t}");
        assert!((got.x - tau.x).abs() < 1e-9 && (got.y - tau.y).abs() < 1e-9, "{got:?}");
        assert!(got.z.abs() <= tau.z + 1e-12);
        assert!(w.iter().any(|&v| (v - a.motor.omega_max).abs() < 1e-9));
    }
}
