//! Our flight controller, with PX4's multicopter structure, run at every
//! physics step on the state estimate:
//!
//! 1. velocity PID: a_sp = K_v (v_sp − v̂) + K_i ∫(v_sp − v̂), the
//!    horizontal part cut to `accel_max_xy`; the integral stops growing on
//!    an axis while its output is cut (anti-windup);
//! 2. thrust vector f = m (a_sp + g ẑ), tilted at most `tilt_max_deg`
//!    (the vertical part kept, the horizontal scaled), and the collective
//!    thrust its projection on the body z axis;
//! 3. attitude: the body z axis along f and the heading at the yaw
//!    setpoint ψ_sp (which the yaw-rate command integrates); the rate
//!    setpoint is 2·K_att·(the vector part of q⁻¹ q_sp, with w ≥ 0) plus
//!    the yaw rate fed forward;
//! 4. body-rate PI: τ = J (K_ω (ω_sp − ω) + K_iω ∫(ω_sp − ω)) + ω × Jω;
//! 5. the mixer (`mixer.rs`).
//!
//! The velocity it tracks and the heading it holds are the estimate's: the
//! estimate's compass offset of the control step held over its substeps,
//! and the velocity with its declared noise (`quadrotor.rs`).

use super::airframe::{Airframe, GRAVITY};
use super::mixer::mix;
use super::rigid_body::Body;
use crate::dynamics::Command;
use glam::{DMat3, DQuat, DVec3};
use serde::{Deserialize, Serialize};

/// The controller's own state: its integrals and the yaw setpoint.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    vel_integral: DVec3,
    rate_integral: DVec3,
    yaw_sp: f64,
}

/// The largest body-rate integral, rad/s (a bound on its windup).
const RATE_INTEGRAL_MAX: f64 = 0.5;

/// What the controller sees of the vehicle.
#[derive(Clone, Copy, Debug)]
pub struct Estimate {
    pub v: DVec3,
    pub q: DQuat,
    pub w: DVec3,
}

impl Controller {
    /// At the start of a flight, holding heading `yaw`.
    pub fn new(yaw: f64) -> Controller {
        Controller { yaw_sp: yaw, ..Controller::default() }
    }

    /// One control update of `dt`: the rotor speed commands that track the
    /// policy's command `c` — the yaw setpoint turned by its ω, the world
    /// velocity setpoint (v_xy along the new yaw setpoint, v_z) — with the
    /// tilt limit's tangent `tan_tilt`.
    pub fn update(&mut self, a: &Airframe, est: &Estimate, c: Command, tan_tilt: f64, dt: f64) -> [f64; 4] {
        let g = &a.gains;
        let yaw_rate = c.omega;
        self.yaw_sp = crate::task::state::wrap_angle(self.yaw_sp + yaw_rate * dt);
        let (sin, cos) = self.yaw_sp.sin_cos();
        let heading = DVec3::new(cos, sin, 0.0);
        let v_sp = DVec3::new(c.v_xy * cos, c.v_xy * sin, c.v_z);
        // 1. Velocity PID, anti-windup by conditional integration.
        let e = v_sp - est.v;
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
        let body_z = est.q * DVec3::Z;
        let thrust = f.dot(body_z).max(0.0);
        // 3. Attitude: z along f, heading at ψ_sp.
        let z_sp = f.normalize();
        let y_sp = z_sp.cross(heading).normalize();
        let x_sp = y_sp.cross(z_sp);
        let q_sp = DQuat::from_mat3(&DMat3::from_cols(x_sp, y_sp, z_sp));
        let mut q_e = est.q.inverse() * q_sp;
        if q_e.w < 0.0 {
            q_e = -q_e;
        }
        let k_att = DVec3::new(g.att_p, g.att_p, g.att_p_yaw);
        let w_sp = 2.0 * k_att * DVec3::new(q_e.x, q_e.y, q_e.z) + est.q.inverse() * DVec3::new(0.0, 0.0, yaw_rate);
        // 4. Body-rate PI.
        let e_w = w_sp - est.w;
        let k_w = DVec3::new(g.rate_p, g.rate_p, g.rate_p_yaw);
        let j = DVec3::from(a.inertia);
        self.rate_integral = (self.rate_integral + e_w * dt).clamp_length_max(RATE_INTEGRAL_MAX);
        let tau = j * (k_w * e_w + g.rate_i * self.rate_integral) + est.w.cross(j * est.w);
        // 5. Mixer.
        mix(thrust, tau, a)
    }
}

/// The estimate a controller gets from the true body, its heading turned
/// by `compass` (the rotation by the compass's error) and its velocity
/// offset by `v_noise`.
pub fn estimate(body: &Body, compass: DQuat, v_noise: DVec3) -> Estimate {
    Estimate { v: body.v + v_noise, q: compass * body.q, w: body.w }
}
