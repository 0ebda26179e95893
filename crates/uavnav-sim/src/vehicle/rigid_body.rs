//! The 6-DoF rigid body: position p and velocity v in the world frame
//! (ENU: z up), attitude q (body → world, body FLU) and body rates ω.
//!
//!   m v̇ = R(q)·(0, 0, ΣTᵢ) − m g ẑ − R(q)·(D ⊙ R(q)ᵀ v_a) − c |v_a| v_a,   v_a = v − w
//!   J ω̇ = τ − ω × Jω,                                                      q̇ = ½ q ⊗ (0, ω)
//!
//! integrated semi-implicitly (symplectic Euler: v, then p with the new v;
//! ω, then q by the exact rotation of ω over the step, `rotation`), which at the
//! physics rates used here (500 Hz and more) keeps hover and free fall
//! exact to rounding and the attitude a unit quaternion.

use super::airframe::{Airframe, GRAVITY};
use glam::{DMat3, DQuat, DVec3};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub p: DVec3,
    pub v: DVec3,
    pub q: DQuat,
    pub w: DVec3,
}

impl Body {
    /// At rest at `p`, level, heading `yaw` (about z, from x).
    pub fn at_rest(p: DVec3, yaw: f64) -> Body {
        Body { p, v: DVec3::ZERO, q: DQuat::from_rotation_z(yaw), w: DVec3::ZERO }
    }

    /// The heading ψ: the body x axis's angle in the horizontal plane.
    pub fn yaw(&self) -> f64 {
        let x = self.q * DVec3::X;
        x.y.atan2(x.x)
    }

    /// The force other than gravity per unit mass, world frame (m/s²): the
    /// thrust along body z and the drag — what an accelerometer measures.
    pub fn specific_force(&self, a: &Airframe, thrust: f64, wind: DVec3) -> DVec3 {
        self.force(a, thrust, wind) * (1.0 / a.mass) + DVec3::new(0.0, 0.0, GRAVITY)
    }

    /// The total force, N (world): m v̇ above.
    fn force(&self, a: &Airframe, thrust: f64, wind: DVec3) -> DVec3 {
        let v_air = self.v - wind;
        let r = DMat3::from_quat(self.q);
        let rotor_drag = r * (DVec3::from(a.drag.rotor) * (r.transpose() * v_air));
        r.z_axis * thrust - DVec3::new(0.0, 0.0, a.mass * GRAVITY) - rotor_drag - a.drag.body * v_air.length() * v_air
    }

    /// One step of `dt` under the rotor thrusts' sum `thrust` (N, along body
    /// z), the body torque `tau` (N·m) and the wind `wind` (m/s, world).
    pub fn step(&mut self, a: &Airframe, thrust: f64, tau: DVec3, wind: DVec3, dt: f64) {
        let force = self.force(a, thrust, wind);
        self.v += force * (dt / a.mass);
        self.p += self.v * dt;
        let j = DVec3::from(a.inertia);
        let w_dot = (tau - self.w.cross(j * self.w)) * j.recip();
        self.w += w_dot * dt;
        self.q = (self.q * rotation(self.w, dt)).normalize();
    }
}

/// exp(½ ω dt), the rotation by ω held over `dt`: (ω̂ sin(θ/2), cos(θ/2))
/// with θ = |ω| dt. Below θ/2 = 0.1 (ω < 100 rad/s at 500 Hz) by the
/// series of sin(x)/x and cos x to x⁸, whose next terms are below 3·10⁻¹⁷
/// (no square root, no sincos); above it, exactly.
fn rotation(w: DVec3, dt: f64) -> DQuat {
    let half = 0.5 * dt;
    let x2 = w.length_squared() * half * half;
    if x2 < 0.01 {
        // Horner's form, each 1/n a constant (a division would not fold).
        let f = |n: f64| x2 * (1.0 / n);
        let sinc = 1.0 - f(6.0) * (1.0 - f(20.0) * (1.0 - f(42.0) * (1.0 - f(72.0))));
        let cos = 1.0 - f(2.0) * (1.0 - f(12.0) * (1.0 - f(30.0) * (1.0 - f(56.0))));
        let v = w * (half * sinc);
        DQuat::from_xyzw(v.x, v.y, v.z, cos)
    } else {
        let angle = w.length() * dt;
        DQuat::from_axis_angle(w / w.length(), angle)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s500() -> Airframe {
        Airframe::resolve("s500").unwrap()
    }

    /// Motors off and no drag: free fall, v = −g t and z = z₀ − g t²/2
    /// (the symplectic step's position error is g·dt·t/2, below 3 mm at
    /// 1 kHz over 2 s).
    /// The series rotation equals glam's axis-angle one to rounding, on
    /// both sides of where it switches.
    #[test]
    fn the_series_rotation_is_the_exact_one() {
        for &(w, dt) in &[(1e-9, 0.002), (0.3, 0.002), (40.0, 0.002), (99.9, 0.002), (100.1, 0.002), (3.0, 0.1)] {
            let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
            let got = rotation(axis * w, dt);
            let want = DQuat::from_axis_angle(axis, w * dt);
            assert!((got - want).length() < 4e-16, "{w} rad/s: {got:?} vs {want:?}");
        }
        assert_eq!(rotation(DVec3::ZERO, 0.002), DQuat::IDENTITY);
    }

    #[test]
    fn free_fall_is_g_t_squared_over_two() {
        let mut a = s500();
        a.drag.rotor = [0.0; 3];
        a.drag.body = 0.0;
        let mut b = Body::at_rest(DVec3::new(0.0, 0.0, 100.0), 0.3);
        let dt = 1e-3;
        for _ in 0..2000 {
            b.step(&a, 0.0, DVec3::ZERO, DVec3::ZERO, dt);
        }
        let t = 2.0;
        assert!((b.v.z + GRAVITY * t).abs() < 1e-9, "{}", b.v.z);
        assert!((b.p.z - (100.0 - GRAVITY * t * t / 2.0)).abs() < GRAVITY * dt * t / 2.0 + 1e-9, "{}", b.p.z);
        assert!(b.p.truncate().length() < 1e-12 && (b.yaw() - 0.3).abs() < 1e-12);
    }

    /// Thrust m g along body z, level: it stays where it is.
    #[test]
    fn thrust_equal_to_weight_hovers() {
        let a = s500();
        let mut b = Body::at_rest(DVec3::new(1.0, 2.0, 5.0), -1.0);
        for _ in 0..60_000 {
            b.step(&a, a.mass * GRAVITY, DVec3::ZERO, DVec3::ZERO, 1e-3);
        }
        assert!((b.p - DVec3::new(1.0, 2.0, 5.0)).length() < 1e-9, "{:?}", b.p);
    }

    /// A torque about z alone spins the body at τ/J_zz·t, and the heading
    /// turns by τ t²/(2 J_zz) (the symplectic step's error aside).
    #[test]
    fn a_yaw_torque_turns_the_heading() {
        let a = s500();
        let mut b = Body::at_rest(DVec3::ZERO, 0.0);
        let tau = 0.01;
        let dt = 1e-3;
        for _ in 0..500 {
            b.step(&a, a.mass * GRAVITY, DVec3::new(0.0, 0.0, tau), DVec3::ZERO, dt);
        }
        let t = 0.5;
        assert!((b.w.z - tau / a.inertia[2] * t).abs() < 1e-9);
        let want = tau * t * t / (2.0 * a.inertia[2]);
        assert!((b.yaw() - want).abs() < tau / a.inertia[2] * dt * t, "{} vs {want}", b.yaw());
    }

    /// In a steady wind with no thrust change, drag accelerates the body
    /// toward the wind's velocity: the air-relative speed decays.
    #[test]
    fn drag_acts_on_the_air_relative_velocity() {
        let a = s500();
        let mut b = Body::at_rest(DVec3::new(0.0, 0.0, 50.0), 0.0);
        let wind = DVec3::new(3.0, 0.0, 0.0);
        b.step(&a, a.mass * GRAVITY, DVec3::ZERO, wind, 1e-3);
        // First step from rest: a = (D_x·3 + c·9)/m along +x.
        let want = (a.drag.rotor[0] * 3.0 + a.drag.body * 9.0) / a.mass * 1e-3;
        assert!((b.v.x - want).abs() < 1e-12, "{} vs {want}", b.v.x);
        for _ in 0..200_000 {
            b.step(&a, a.mass * GRAVITY, DVec3::ZERO, wind, 1e-3);
        }
        assert!((b.v.x - 3.0).abs() < 1e-3, "{}", b.v.x);
    }
}
