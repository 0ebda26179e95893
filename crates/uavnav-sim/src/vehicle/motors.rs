//! Four motors on an X (body FLU, PX4's quad-X order): 0 front right and
//! 1 back left spin counter-clockwise seen from above, 2 front left and
//! 3 back right clockwise. Each speed ωᵢ follows its command with a
//! first-order lag (the exact discretisation over a step) and saturates in
//! [ω_min, ω_max]; its thrust is Tᵢ = k_f ωᵢ² along body z, and its
//! reaction torque on the body −sᵢ k_m ωᵢ² about z (sᵢ = +1 for a
//! counter-clockwise rotor).

use super::airframe::Airframe;
use glam::DVec3;

/// Where motor i sits, as (x, y) in units of arm/√2.
pub const POSITIONS: [[f64; 2]; 4] = [[1.0, -1.0], [-1.0, 1.0], [1.0, 1.0], [-1.0, -1.0]];
/// sᵢ: +1 counter-clockwise seen from above.
pub const SPIN: [f64; 4] = [1.0, 1.0, -1.0, -1.0];

/// The lag's factor over a step of `dt`: e^(−dt/τ).
pub fn decay(a: &Airframe, dt: f64) -> f64 {
    (-dt / a.motor.tau).exp()
}

/// One step of the speeds toward their commands, `decay` the lag's
/// factor over it (`decay`).
pub fn respond(omega: &mut [f64; 4], command: &[f64; 4], a: &Airframe, decay: f64) {
    let m = &a.motor;
    for (w, &c) in omega.iter_mut().zip(command) {
        let c = c.clamp(m.omega_min, m.omega_max);
        *w = c + (*w - c) * decay;
    }
}

/// The thrusts' sum (N, along body z) and the body torque (N·m) of these speeds.
pub fn wrench(omega: &[f64; 4], a: &Airframe) -> (f64, DVec3) {
    let d = a.arm / std::f64::consts::SQRT_2;
    let (mut thrust, mut tau) = (0.0, DVec3::ZERO);
    for i in 0..4 {
        let t = a.motor.k_f * omega[i] * omega[i];
        let [x, y] = POSITIONS[i];
        thrust += t;
        // r × (0, 0, T) = (y T, −x T, 0), and the rotor's reaction about z.
        tau += DVec3::new(y * d * t, -x * d * t, -SPIN[i] * a.motor.k_m * omega[i] * omega[i]);
    }
    (thrust, tau)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each motor index drives the rotor it should: motor 0 alone (front
    /// right, y < 0, x > 0) gives τx = y·T < 0 (it lifts the right side:
    /// a roll to the left), τy = −x·T < 0 (it lifts the nose) and, spinning
    /// counter-clockwise, a clockwise yaw torque.
    #[test]
    fn each_motor_pushes_where_it_sits() {
        let a = Airframe::resolve("s500").unwrap();
        let d = a.arm / std::f64::consts::SQRT_2;
        for i in 0..4 {
            let mut w = [0.0; 4];
            w[i] = 500.0;
            let (t, tau) = wrench(&w, &a);
            let ti = a.motor.k_f * 500.0 * 500.0;
            assert!((t - ti).abs() < 1e-12);
            let [x, y] = POSITIONS[i];
            assert!((tau.x - y * d * ti).abs() < 1e-12 && (tau.y + x * d * ti).abs() < 1e-12);
            assert!((tau.z + SPIN[i] * a.motor.k_m * 250_000.0).abs() < 1e-12);
        }
        let (_, front_right) = wrench(&[500.0, 0.0, 0.0, 0.0], &a);
        assert!(front_right.x < 0.0 && front_right.y < 0.0 && front_right.z < 0.0);
        // Equal speeds: no torque at all.
        let (_, none) = wrench(&[600.0; 4], &a);
        assert!(none.length() < 1e-12);
    }

    /// From rest a held command c is reached as c(1 − e^(−t/τ)), and a
    /// command beyond ω_max is held at ω_max.
    #[test]
    fn speeds_lag_and_saturate() {
        let a = Airframe::resolve("s500").unwrap();
        let mut w = [0.0; 4];
        for k in 1..=100 {
            respond(&mut w, &[400.0, 400.0, 400.0, 5000.0], &a, decay(&a, 1e-3));
            let t = k as f64 * 1e-3;
            assert!((w[0] - 400.0 * (1.0 - (-t / a.motor.tau).exp())).abs() < 1e-9);
            assert!(w[3] <= a.motor.omega_max);
        }
    }
}
