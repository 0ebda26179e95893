//! Our flight controller, with PX4's multicopter structure and its rates:
//! the velocity loop at 100 Hz (PX4's position controller on its
//! estimator's output), the attitude loop at 250 Hz, the body-rate loop and
//! the mixer at every physics step (PX4's at the gyro's rate); a slower
//! loop's output is held until its next update.
//!
//! 1. velocity PID: a_sp = K_v (v_sp − v̂) + K_i ∫(v_sp − v̂), the
//!    horizontal part cut to `accel_max_xy`; the integral stops growing on
//!    an axis while its output is cut (anti-windup);
//! 2. thrust vector f = m (a_sp + g ẑ), tilted at most `tilt_max_deg`
//!    (the vertical part kept, the horizontal scaled);
//! 3. attitude: the body z axis along f and the heading at the yaw
//!    setpoint ψ_sp (which the yaw-rate command integrates); the rate
//!    setpoint is 2·K_att·(the vector part of q⁻¹ q_sp, with w ≥ 0) plus
//!    the yaw rate fed forward, and the collective thrust f's projection on
//!    the body z axis;
//! 4. body-rate PI: τ = J (K_ω (ω_sp − ω) + K_iω ∫(ω_sp − ω)) + ω × Jω;
//! 5. the mixer (`mixer.rs`).
//!
//! The velocity it tracks and the heading it holds are the estimate's: the
//! estimate's compass offset of the control step held over its substeps,
//! and the velocity with its declared noise, drawn at each velocity update
//! (`quadrotor.rs`).

use super::airframe::{Airframe, GRAVITY};
use super::mixer::mix;
use super::rigid_body::Body;
use crate::dynamics::Command;
use glam::{DMat3, DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// The controller's own state: its integrals, the yaw setpoint, the
/// outer loops' held outputs and the physics step it is at.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    vel_integral: DVec3,
    rate_integral: DVec3,
    /// The yaw setpoint ψ_sp as its unit heading (cos ψ_sp, sin ψ_sp).
    heading: [f64; 2],
    /// The velocity loop's thrust vector f, N (world).
    f_sp: DVec3,
    /// The attitude loop's body-rate setpoint and collective thrust.
    w_sp: DVec3,
    thrust: f64,
    /// Physics steps since the flight began (which loops run in this one).
    tick: u64,
}

/// The velocity and attitude loops' rates, Hz.
pub const VELOCITY_HZ: f64 = 100.0;
pub const ATTITUDE_HZ: f64 = 250.0;

/// The largest body-rate integral, rad/s (a bound on its windup).
const RATE_INTEGRAL_MAX: f64 = 0.5;

/// Which physics steps the outer loops run in: every `velocity`-th and
/// every `attitude`-th (their rates rounded to whole physics steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schedule {
    velocity: u64,
    attitude: u64,
}

impl Schedule {
    pub fn at(physics_hz: f64) -> Schedule {
        let every = |hz: f64| ((physics_hz / hz).round() as u64).max(1);
        Schedule { velocity: every(VELOCITY_HZ), attitude: every(ATTITUDE_HZ) }
    }

    /// The velocity and attitude loops' periods, s, for physics steps of `h`.
    fn periods(&self, h: f64) -> (f64, f64) {
        (self.velocity as f64 * h, self.attitude as f64 * h)
    }
}

/// The policy's command as the loops read it over one control period: the
/// yaw setpoint turns by ω·Δt_att at each attitude update, a rotation by
/// the same angle all period long (one sincos a period, not one an update).
#[derive(Clone, Copy, Debug)]
pub struct Setpoint {
    c: Command,
    /// (cos, sin) of ω·Δt_att.
    turn: [f64; 2],
}

impl Setpoint {
    pub fn new(c: Command, s: Schedule, h: f64) -> Setpoint {
        let (sin, cos) = (c.omega * s.periods(h).1).sin_cos();
        Setpoint { c, turn: [cos, sin] }
    }
}

impl Controller {
    /// At the start of a flight, holding heading `yaw` at hover: its
    /// first physics step runs every loop.
    pub fn new(yaw: f64) -> Controller {
        Controller { heading: [yaw.cos(), yaw.sin()], ..Controller::default() }
    }

    /// One physics step of `h` on `body` as the estimate sees it (its
    /// heading turned by `compass`, the rotation by the compass's error;
    /// its velocity `v_hat`, read only when the velocity loop runs): the
    /// rotor speed commands that track the setpoint `sp` — the yaw
    /// setpoint turned by its ω, the world velocity (v_xy along the yaw
    /// setpoint, v_z) — with the tilt limit's tangent `tan_tilt`.
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        a: &Airframe,
        s: Schedule,
        body: &Body,
        compass: DQuat,
        v_hat: impl FnOnce() -> DVec3,
        sp: &Setpoint,
        tan_tilt: f64,
        h: f64,
    ) -> [f64; 4] {
        if self.tick.is_multiple_of(s.velocity) {
            self.f_sp = self.velocity_loop(a, v_hat(), sp.c, tan_tilt, s.periods(h).0);
        }
        if self.tick.is_multiple_of(s.attitude) {
            self.turn(sp.turn);
            (self.w_sp, self.thrust) = self.attitude_loop(a, compass * body.q, sp.c.omega);
        }
        self.tick += 1;
        // 4. Body-rate PI.
        let g = &a.gains;
        let w = body.w;
        let e_w = self.w_sp - w;
        let k_w = DVec3::new(g.rate_p, g.rate_p, g.rate_p_yaw);
        let j = DVec3::from(a.inertia);
        self.rate_integral = (self.rate_integral + e_w * h).clamp_length_max(RATE_INTEGRAL_MAX);
        let tau = j * (k_w * e_w + g.rate_i * self.rate_integral) + w.cross(j * w);
        // 5. Mixer.
        mix(self.thrust, tau, a)
    }

    /// The velocity loop alone, at its rate, with v_xy along `heading` (cos
    /// ψ, sin ψ) — the body's own, for a flight controller that flies yaw
    /// as a rate (Betaflight's ANGLE mode), so that the vehicle moves where
    /// it points, as in Eq. 17: the thrust vector f (N, world). Our yaw
    /// setpoint plays no part.
    #[allow(clippy::too_many_arguments)]
    pub fn velocity(
        &mut self,
        a: &Airframe,
        s: Schedule,
        v_hat: impl FnOnce() -> DVec3,
        c: Command,
        heading: [f64; 2],
        tan_tilt: f64,
        h: f64,
    ) -> DVec3 {
        if self.tick.is_multiple_of(s.velocity) {
            self.heading = heading;
            self.f_sp = self.velocity_loop(a, v_hat(), c, tan_tilt, s.periods(h).0);
        }
        self.tick += 1;
        self.f_sp
    }

    /// ψ_sp ← ψ_sp + ω·Δt_att, as a rotation of the unit heading by
    /// `turn` (and one Newton step back to unit length against rounding).
    fn turn(&mut self, [c, s]: [f64; 2]) {
        let [x, y] = self.heading;
        let (x, y) = (c * x - s * y, s * x + c * y);
        let k = 1.5 - 0.5 * (x * x + y * y);
        self.heading = [k * x, k * y];
    }

    /// Stages 1 and 2, over a period `dt`: the thrust vector.
    fn velocity_loop(&mut self, a: &Airframe, v_hat: DVec3, c: Command, tan_tilt: f64, dt: f64) -> DVec3 {
        let g = &a.gains;
        let [cos, sin] = self.heading;
        let v_sp = DVec3::new(c.v_xy * cos, c.v_xy * sin, c.v_z);
        // 1. Velocity PID, anti-windup by conditional integration.
        let e = v_sp - v_hat;
        let k_p = DVec3::new(g.vel_p_xy, g.vel_p_xy, g.vel_p_z);
        let k_i = DVec3::new(g.vel_i_xy, g.vel_i_xy, g.vel_i_z);
        let mut acc = k_p * e + k_i * self.vel_integral;
        let horizontal = acc.truncate().length();
        let cut_xy = horizontal > g.accel_max_xy;
        if cut_xy {
            let k = g.accel_max_xy / horizontal;
            acc.x *= k;
            acc.y *= k;
        }
        // 2. Thrust vector, tilt-limited with the vertical kept.
        let mut f = a.mass * (acc + DVec3::new(0.0, 0.0, GRAVITY));
        f.z = f.z.max(0.1 * a.mass * GRAVITY);
        let fh = f.truncate().length();
        let cut_tilt = fh > f.z * tan_tilt;
        if cut_tilt {
            let k = f.z * tan_tilt / fh;
            f.x *= k;
            f.y *= k;
        }
        let (sat_xy, sat_z) = (cut_xy || cut_tilt, f.z <= 0.1 * a.mass * GRAVITY);
        self.vel_integral.x += if sat_xy { 0.0 } else { e.x * dt };
        self.vel_integral.y += if sat_xy { 0.0 } else { e.y * dt };
        self.vel_integral.z += if sat_z { 0.0 } else { e.z * dt };
        f
    }

    /// Stage 3: the body-rate setpoint and the collective thrust that turn
    /// the estimated attitude `q` to the body z axis along f at heading
    /// ψ_sp, the yaw rate `yaw_rate` fed forward.
    fn attitude_loop(&self, a: &Airframe, q: DQuat, yaw_rate: f64) -> (DVec3, f64) {
        let g = &a.gains;
        let f = self.f_sp;
        let thrust = f.dot(q * DVec3::Z).max(0.0);
        let [cos, sin] = self.heading;
        let z_sp = f.normalize();
        let y_sp = z_sp.cross(DVec3::new(cos, sin, 0.0)).normalize();
        let x_sp = y_sp.cross(z_sp);
        let q_sp = DQuat::from_mat3(&DMat3::from_cols(x_sp, y_sp, z_sp));
        let mut q_e = q.inverse() * q_sp;
        if q_e.w < 0.0 {
            q_e = -q_e;
        }
        let k_att = DVec3::new(g.att_p, g.att_p, g.att_p_yaw);
        let w_sp = 2.0 * k_att * DVec3::new(q_e.x, q_e.y, q_e.z) + q.inverse() * DVec3::new(0.0, 0.0, yaw_rate);
        (w_sp, thrust)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At 500 Hz the velocity loop reads its estimate every 5th physics
    /// step and the attitude loop turns ψ_sp every 2nd; over one 0.1 s
    /// period of ω = 0.5 rad/s the heading turns by exactly 0.05 rad.
    #[test]
    fn the_loops_run_at_their_rates() {
        let a = Airframe::resolve("s500").unwrap();
        let s = Schedule::at(500.0);
        assert_eq!((s.velocity, s.attitude), (5, 2));
        assert_eq!(Schedule::at(1000.0), Schedule { velocity: 10, attitude: 4 });
        let body = Body::at_rest(DVec3::ZERO, 0.3);
        let mut c = Controller::new(0.3);
        let cmd = Command { v_xy: 1.0, v_z: 0.0, omega: 0.5 };
        let (h, mut reads) = (1.0 / 500.0, 0);
        let sp = Setpoint::new(cmd, s, h);
        for _ in 0..50 {
            c.update(
                &a,
                s,
                &body,
                DQuat::IDENTITY,
                || {
                    reads += 1;
                    body.v
                },
                &sp,
                1.0,
                h,
            );
        }
        assert_eq!(reads, 10);
        let [x, y] = c.heading;
        assert!((y.atan2(x) - 0.35).abs() < 1e-12 && ((x * x + y * y) - 1.0).abs() < 1e-15);
    }
}
