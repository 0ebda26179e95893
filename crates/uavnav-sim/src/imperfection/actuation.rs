//! The autopilot between a command and the motion: a first-order lag of
//! each commanded rate, then a limit on how fast the speeds may change.

use crate::dynamics::Command;

/// Lag constants and acceleration limits (`None`: instant, unlimited).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuation {
    pub tau_velocity: Option<f64>,
    pub tau_yaw_rate: Option<f64>,
    pub accel_max_xy: Option<f64>,
    pub accel_max_z: Option<f64>,
}

/// The exact discretisation of the lag u̇ = (c − u)/τ over `dt` with the
/// command held: u ← c + (u − c)·e^(−dt/τ).
fn lag(u: f64, c: f64, tau: Option<f64>, dt: f64) -> f64 {
    match tau {
        Some(tau) => c + (u - c) * (-dt / tau).exp(),
        None => c,
    }
}

/// The change from `u` toward `target` with |Δ| ≤ a_max·dt.
fn limit(u: f64, target: f64, a_max: Option<f64>, dt: f64) -> f64 {
    match a_max {
        Some(a) => u + (target - u).clamp(-a * dt, a * dt),
        None => target,
    }
}

impl Actuation {
    /// The rates flown during a step of `dt`, from those of the step before
    /// (`u`) and the command `c`.
    pub fn respond(&self, u: Command, c: Command, dt: f64) -> Command {
        let v_xy = lag(u.v_xy, c.v_xy, self.tau_velocity, dt);
        let v_z = lag(u.v_z, c.v_z, self.tau_velocity, dt);
        Command {
            v_xy: limit(u.v_xy, v_xy, self.accel_max_xy, dt),
            v_z: limit(u.v_z, v_z, self.accel_max_z, dt),
            omega: lag(u.omega, c.omega, self.tau_yaw_rate, dt),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_response_of_the_lag_is_one_minus_exp() {
        // From rest, a held command c reaches c·(1 − e^(−t/τ)) at t = k·dt.
        let a = Actuation { tau_velocity: Some(0.5), tau_yaw_rate: Some(0.2), ..Default::default() };
        let c = Command { v_xy: 4.0, v_z: -1.0, omega: 0.6 };
        let mut u = Command::default();
        for k in 1..=20 {
            u = a.respond(u, c, 0.1);
            let t = k as f64 * 0.1;
            assert!((u.v_xy - 4.0 * (1.0 - (-t / 0.5f64).exp())).abs() < 1e-12);
            assert!((u.v_z + (1.0 - (-t / 0.5f64).exp())).abs() < 1e-12);
            assert!((u.omega - 0.6 * (1.0 - (-t / 0.2f64).exp())).abs() < 1e-12);
        }
    }

    #[test]
    fn acceleration_limit_ramps_at_a_max() {
        // 2 m/s² and dt 0.1: +0.2 m/s a step until the command, 5 m/s, is met.
        let a = Actuation { accel_max_xy: Some(2.0), accel_max_z: Some(1.0), ..Default::default() };
        let c = Command { v_xy: 5.0, v_z: -0.35, omega: 0.3 };
        let mut u = Command::default();
        for k in 1..=30 {
            u = a.respond(u, c, 0.1);
            assert!((u.v_xy - (0.2 * k as f64).min(5.0)).abs() < 1e-12, "step {k}: {}", u.v_xy);
            assert!((u.v_z - (-0.1 * k as f64).max(-0.35)).abs() < 1e-12);
            assert_eq!(u.omega, 0.3, "the yaw rate has no limit");
        }
    }

    #[test]
    fn off_is_the_command_itself() {
        let c = Command { v_xy: 3.0, v_z: 1.0, omega: -0.2 };
        assert_eq!(Actuation::default().respond(Command::default(), c, 0.1), c);
    }
}
