//! The quadrotor vehicle: the rigid body, its motors and our flight
//! controller, flown for one control period of the policy in physics
//! substeps of 1/`physics_hz`. The policy's command is the controller's
//! setpoint: the world velocity (v_xy along the yaw setpoint ψ_sp, v_z)
//! and the yaw rate ω, ψ_sp turning by ω at every substep, as Eq. 17's
//! heading does over the period.

use super::airframe::Airframe;
use super::controller::{Controller, Schedule, Setpoint};
use super::motors;
use super::pilot::{Pilot, PilotError, Sensed};
use super::randomize::{AirframeRanges, Factors};
use super::rigid_body::Body;
use crate::dynamics::Command;
use glam::{DQuat, DVec3, EulerRot};
use rand_distr::{Distribution, Normal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Everything that moves: what a snapshot saves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuadrotorState {
    pub body: Body,
    /// Rotor speeds, rad/s.
    pub omega: [f64; 4],
    /// The last speed commands (what the replay shows).
    pub omega_cmd: [f64; 4],
    pub controller: Controller,
    /// This episode's airframe factors (`randomize.rs`; all 1 without ranges).
    #[serde(default)]
    pub factors: Factors,
    /// The stream the velocity noise (drawn at each velocity-loop update)
    /// and the factors are drawn from.
    pub noise: Xoshiro256PlusPlus,
}

/// The quadrotor's attitude beyond ψ and its motor commands, whichever
/// flight controller flies it (ours or Betaflight's), for replays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyTelemetry {
    /// Roll φ and pitch θ in radians: the body's Z-Y-X Euler angles after ψ
    /// (x forward, y left, z up, so a positive θ is nose down).
    pub roll: f64,
    pub pitch: f64,
    /// The last rotor-speed commands of the period as fractions of ω_max,
    /// in the motors' order (`vehicle/motors.rs`: front right, back left,
    /// front left, back right).
    pub motors: [f64; 4],
}

#[derive(Clone, Debug, PartialEq)]
pub struct Quadrotor {
    /// The airframe as its file gives it (the controller's gains come from here).
    nominal: Airframe,
    /// The one flown this episode: the nominal one scaled by `state.factors`.
    airframe: Airframe,
    physics_hz: f64,
    /// The standard deviation of the velocity the controller sees, m/s per axis.
    velocity_noise: f64,
    state: QuadrotorState,
}

impl Quadrotor {
    /// At rest at the origin; `noise` is the stream the velocity noise
    /// (standard deviation `velocity_noise`) and the factors are drawn from.
    pub fn new(airframe: Airframe, physics_hz: f64, velocity_noise: f64, noise: Xoshiro256PlusPlus) -> Quadrotor {
        let state = QuadrotorState {
            body: Body::at_rest(DVec3::ZERO, 0.0),
            omega: [0.0; 4],
            omega_cmd: [0.0; 4],
            controller: Controller::new(0.0),
            factors: Factors::default(),
            noise,
        };
        Quadrotor { nominal: airframe.clone(), airframe, physics_hz, velocity_noise, state }
    }

    /// The noise stream from here on (an episode seed's).
    pub fn reseed(&mut self, noise: Xoshiro256PlusPlus) {
        self.state.noise = noise;
    }

    /// Factors drawn from `ranges` on the noise stream (all 1 without ranges).
    pub fn draw_factors(&mut self, ranges: Option<&AirframeRanges>) -> Factors {
        ranges.map(|r| r.draw(&mut self.state.noise)).unwrap_or_default()
    }

    /// Hovering at `p` with heading `yaw`, at rest, on the nominal airframe
    /// scaled by `factors`: the motors at its hover speed, the
    /// controller's integrals empty; the noise stream goes on.
    pub fn reset(&mut self, p: DVec3, yaw: f64, factors: Factors) {
        self.airframe = factors.apply(&self.nominal);
        let h = self.airframe.hover_speed();
        let s = &mut self.state;
        (s.body, s.omega, s.omega_cmd) = (Body::at_rest(p, yaw), [h; 4], [h; 4]);
        (s.controller, s.factors) = (Controller::new(yaw), factors);
    }

    pub fn state(&self) -> &QuadrotorState {
        &self.state
    }

    pub fn restore(&mut self, s: &QuadrotorState) {
        self.airframe = s.factors.apply(&self.nominal);
        self.state = s.clone();
    }

    pub fn airframe(&self) -> &Airframe {
        &self.airframe
    }

    /// Substeps in a period of `dt`.
    pub fn substeps(&self, dt: f64) -> usize {
        ((dt * self.physics_hz).round() as usize).max(1)
    }

    /// Flies command `c` for `dt` seconds in the wind `wind` (held over the
    /// period), the controller seeing the heading offset by `yaw_offset`
    /// and the velocity with its noise (drawn at each velocity-loop update). Calls
    /// `each(p)` with the position after every substep (the crash test's).
    pub fn fly(&mut self, c: Command, wind: DVec3, yaw_offset: f64, dt: f64, mut each: impl FnMut(DVec3)) {
        let n = self.substeps(dt);
        let h = dt / n as f64;
        // The controller's model is the nominal airframe; the body, the
        // motors and the drag are this episode's.
        let (a, model) = (&self.airframe, &self.nominal);
        let s = &mut self.state;
        let (compass, decay) = (DQuat::from_rotation_z(yaw_offset), motors::decay(a, h));
        let tan_tilt = model.gains.tilt_max_deg.to_radians().tan();
        let normal = (self.velocity_noise > 0.0).then(|| Normal::new(0.0, self.velocity_noise).expect("validated"));
        let schedule = Schedule::at(self.physics_hz);
        let sp = Setpoint::new(c, schedule, h);
        for _ in 0..n {
            let (v, noise) = (s.body.v, &mut s.noise);
            let v_hat = || match &normal {
                Some(d) => v + DVec3::new(d.sample(noise), d.sample(noise), d.sample(noise)),
                None => v,
            };
            s.omega_cmd = s.controller.update(model, schedule, &s.body, compass, v_hat, &sp, tan_tilt, h);
            motors::respond(&mut s.omega, &s.omega_cmd, a, decay);
            let (thrust, tau) = motors::wrench(&s.omega, a);
            s.body.step(a, thrust, tau, wind, h);
            each(s.body.p);
        }
    }

    /// Flies command `c` for `dt` seconds in the wind `wind` with `pilot`
    /// as the flight controller (it sees the true body; its motor commands
    /// go through our motors), calling `each(p)` after every substep.
    pub fn fly_piloted(
        &mut self,
        pilot: &mut dyn Pilot,
        c: Command,
        wind: DVec3,
        dt: f64,
        mut each: impl FnMut(DVec3),
    ) -> Result<(), PilotError> {
        let n = self.substeps(dt);
        let h = dt / n as f64;
        let (a, s) = (&self.airframe, &mut self.state);
        let decay = motors::decay(a, h);
        for _ in 0..n {
            let specific_force = s.body.specific_force(a, motors::wrench(&s.omega, a).0, wind);
            s.omega_cmd = pilot.step(Sensed { body: &s.body, specific_force, command: c, h })?;
            motors::respond(&mut s.omega, &s.omega_cmd, a, decay);
            let (thrust, tau) = motors::wrench(&s.omega, a);
            s.body.step(a, thrust, tau, wind, h);
            each(s.body.p);
        }
        Ok(())
    }

    /// Its attitude and motor commands, for replays.
    pub fn telemetry(&self) -> BodyTelemetry {
        let (_, pitch, roll) = self.state.body.q.to_euler(EulerRot::ZYX);
        let motors = self.state.omega_cmd.map(|w| w / self.airframe.motor.omega_max);
        BodyTelemetry { roll, pitch, motors }
    }

    /// The rates flown, as the state of Eq. 9/13 reads them: the
    /// horizontal velocity along the heading, the vertical velocity, and
    /// the heading's rate of turn.
    pub fn rates(&self) -> Command {
        let b = &self.state.body;
        let psi = b.yaw();
        let world_w = b.q * b.w;
        Command { v_xy: b.v.x * psi.cos() + b.v.y * psi.sin(), v_z: b.v.z, omega: world_w.z }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn hover(name: &str) -> Quadrotor {
        let noise = Xoshiro256PlusPlus::seed_from_u64(0);
        let mut q = Quadrotor::new(Airframe::resolve(name).unwrap(), 500.0, 0.0, noise);
        q.reset(DVec3::new(0.0, 0.0, 10.0), 0.0, Factors::default());
        q
    }

    fn fly(q: &mut Quadrotor, c: Command, wind: DVec3, seconds: f64) {
        for _ in 0..(seconds / 0.1).round() as usize {
            q.fly(c, wind, 0.0, 0.1, |_| {});
        }
    }

    /// Hover: each motor's thrust is m g / 4 and the vehicle drifts less
    /// than 0.05 m over 60 s without wind.
    #[test]
    fn hover_is_an_equilibrium() {
        for name in Airframe::builtin_names() {
            let mut q = hover(name);
            let a = q.airframe().clone();
            fly(&mut q, Command::default(), DVec3::ZERO, 60.0);
            let drift = (q.state.body.p - DVec3::new(0.0, 0.0, 10.0)).length();
            assert!(drift < 0.05, "{name}: {drift}");
            for w in q.state.omega {
                assert!((a.motor.k_f * w * w - a.mass * 9.81 / 4.0).abs() < 1e-6 * a.mass, "{name}");
            }
        }
    }

    /// In a steady 3 m/s wind the controller holds the commanded ground
    /// velocity (its integral absorbs the drag) within 0.05 m/s, where the
    /// kinematic model drifts by the wind.
    #[test]
    fn a_steady_wind_is_rejected() {
        let mut q = hover("s500");
        let c = Command { v_xy: 2.0, v_z: 0.0, omega: 0.0 };
        fly(&mut q, c, DVec3::new(0.0, 3.0, 0.0), 30.0);
        let v = q.state.body.v;
        assert!((v - DVec3::new(2.0, 0.0, 0.0)).length() < 0.05, "{v:?}");
    }

    /// A forward-speed step, against bounds worked out from the gains: with
    /// the inner loops much faster, the velocity loop is s² + K_v s + K_i
    /// (K_v = 1.8/s, K_i = 0.4/s² for s500), poles −1.54 and −0.26, ζ =
    /// K_v/(2√K_i) = 1.42: no overshoot, and the fast pole gives the 10–90 %
    /// rise of a first-order loop, 2.2/K_v = 1.22 s (measured 1.22; the
    /// bounds allow 10 % for the inner loops' lag); the slow pole removes
    /// the drag's steady error (0.55 m/s under P alone at 4 m/s) within 30 s.
    #[test]
    fn a_velocity_step_rises_and_settles_as_the_gains_say() {
        let mut q = hover("s500");
        let c = Command { v_xy: 4.0, v_z: 0.0, omega: 0.0 };
        let (mut t10, mut t90, mut peak, mut t) = (None, None, 0.0f64, 0.0);
        for _ in 0..3000 {
            q.fly(c, DVec3::ZERO, 0.0, 0.01, |_| {});
            t += 0.01;
            let v = q.state.body.v.x;
            peak = peak.max(v);
            if t10.is_none() && v >= 0.4 {
                t10 = Some(t);
            }
            if t90.is_none() && v >= 3.6 {
                t90 = Some(t);
            }
        }
        let rise = t90.unwrap() - t10.unwrap();
        println!("rise {rise:.3} s, peak {peak:.3} m/s, final {:.4}", q.state.body.v.x);
        assert!((1.10..=1.35).contains(&rise), "rise {rise}");
        assert!(peak <= 4.04, "overshoot {}", peak / 4.0 - 1.0);
        assert!((q.state.body.v.x - 4.0).abs() < 0.02);
    }

    /// A gust: the wind steps from 0 to 2 m/s at hover. Its drag is a step
    /// of Δa = (D_x·2 + c·2²)/m in acceleration, and the velocity loop's
    /// response to it is Δa·(e^(p₁t) − e^(p₂t))/(p₁ − p₂) (poles as above),
    /// whose peak, at t = ln(p₂/p₁)/(p₁ − p₂) = 1.39 s, is 0.452·Δa/(1/s);
    /// the inner loops and the drag's fall as the vehicle yields move it
    /// a little (bounded at 15 %), and it returns.
    #[test]
    fn a_gust_is_a_transient_of_the_size_the_loop_allows() {
        let mut q = hover("s500");
        let a = q.airframe().clone();
        let delta_a = (a.drag.rotor[0] * 2.0 + a.drag.body * 4.0) / a.mass;
        let (p1, p2) = ((-1.8 + (1.8f64.powi(2) - 1.6).sqrt()) / 2.0, (-1.8 - (1.8f64.powi(2) - 1.6).sqrt()) / 2.0);
        let t_peak = (p2 / p1).ln() / (p1 - p2);
        let want = delta_a * ((p1 * t_peak).exp() - (p2 * t_peak).exp()) / (p1 - p2);
        let mut peak = 0.0f64;
        for _ in 0..1500 {
            q.fly(Command::default(), DVec3::new(2.0, 0.0, 0.0), 0.0, 0.01, |_| {});
            peak = peak.max(q.state.body.v.x);
        }
        assert!((peak - want).abs() < 0.15 * want, "peak {peak}, worked out {want}");
        assert!(q.state.body.v.x.abs() < 0.1 * want, "still {}", q.state.body.v.x);
    }

    /// A vehicle M = 1.2 times heavier with motors K = 0.8 times weaker than
    /// the airframe the controller believes in: the true vertical
    /// acceleration is (K/M)(a_sp + g) − g, so hovering needs a_sp =
    /// g (M/K − 1) = 4.905 m/s², which the vertical integral builds; its
    /// state is then a_sp/K_i = ∫(0 − v_z) dt, the height lost: 2.45 m
    /// (a velocity loop holds no height). The rotors settle where the true
    /// airframe hovers, √(M/K) times the nominal hover speed.
    #[test]
    fn the_controller_flies_an_airframe_it_was_not_tuned_for() {
        let mut q = hover("s500");
        q.reset(DVec3::new(0.0, 0.0, 10.0), 0.0, Factors([1.2, 1.0, 0.8, 1.0, 1.0]));
        fly(&mut q, Command::default(), DVec3::ZERO, 30.0);
        let lost = 9.81 * (1.2 / 0.8 - 1.0) / q.nominal.gains.vel_i_z;
        assert!((10.0 - q.state.body.p.z - lost).abs() < 1e-3, "lost {} m, worked out {lost}", 10.0 - q.state.body.p.z);
        assert!(q.state.body.v.length() < 1e-4);
        let want = q.nominal.hover_speed() * (1.2f64 / 0.8).sqrt();
        assert!(q.state.omega.iter().all(|w| (w - want).abs() < 1e-3 * want), "{:?} vs {want}", q.state.omega);
    }

    /// A yaw-rate command turns the heading at that rate once settled.
    #[test]
    fn a_yaw_rate_command_turns_the_heading() {
        let mut q = hover("s500");
        let c = Command { v_xy: 0.0, v_z: 0.0, omega: 0.5 };
        fly(&mut q, c, DVec3::ZERO, 3.0);
        let before = q.state.body.yaw();
        fly(&mut q, c, DVec3::ZERO, 1.0);
        let turned = crate::task::state::wrap_angle(q.state.body.yaw() - before);
        assert!((turned - 0.5).abs() < 0.02, "{turned}");
        assert!((q.rates().omega - 0.5).abs() < 0.02);
    }

    /// A climb demand beyond what the motors give keeps the vehicle level.
    #[test]
    fn a_thrust_demand_beyond_the_motors_keeps_attitude() {
        let mut q = hover("s500");
        let c = Command { v_xy: 0.0, v_z: 30.0, omega: 0.0 };
        fly(&mut q, c, DVec3::ZERO, 3.0);
        let tilt = (q.state.body.q * DVec3::Z).angle_between(DVec3::Z);
        assert!(tilt < 1f64.to_radians(), "tilt {}", tilt.to_degrees());
        assert!(q.state.omega.iter().all(|&w| (w - q.airframe().motor.omega_max).abs() < 1.0));
    }
}
