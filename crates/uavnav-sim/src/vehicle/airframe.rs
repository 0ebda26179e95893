//! An airframe as data (`configs/airframes/*.toml`): the rigid body, its
//! four motors on an X, the drag, and the gains of our flight controller
//! for it. Each file gives every number's source; `Airframe::check` refuses
//! what cannot fly (a non-positive mass or inertia, motors that cannot lift
//! it, a value that is not finite) with one line naming the field.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// g, m/s².
pub const GRAVITY: f64 = 9.81;

/// The built-in airframes by name, and the studies' default.
const BUILTIN: &[(&str, &str)] = &[
    ("s500", include_str!("../../../../configs/airframes/s500.toml")),
    ("crazyflie", include_str!("../../../../configs/airframes/crazyflie.toml")),
    ("fpv5", include_str!("../../../../configs/airframes/fpv5.toml")),
];

/// The airframe a `quadrotor` vehicle flies when none is named.
pub const DEFAULT_AIRFRAME: &str = "s500";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Airframe {
    pub name: String,
    /// m, kg.
    pub mass: f64,
    /// The principal moments of inertia J = diag(Jxx, Jyy, Jzz), kg·m²
    /// (the body frame is FLU: x forward, y left, z up).
    pub inertia: [f64; 3],
    /// Distance from the centre to each motor, m; the motors sit at ±45° on an X.
    pub arm: f64,
    pub motor: Motor,
    pub drag: Drag,
    pub gains: Gains,
}

/// One motor and propeller: thrust T = k_f ω², drag torque Q = k_m ω²,
/// the speed following its command with a first-order lag.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    /// k_f, N/(rad/s)².
    pub k_f: f64,
    /// k_m, N·m/(rad/s)².
    pub k_m: f64,
    /// Rotor speed limits, rad/s.
    pub omega_min: f64,
    pub omega_max: f64,
    /// Time constant of the speed's lag, s.
    pub tau: f64,
}

/// Forces against the air-relative velocity v_a = v − w (wind w):
/// rotor drag −D·v_a in the body frame (linear, D = diag), body drag
/// −c·|v_a|·v_a (quadratic).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drag {
    /// D, N/(m/s) along body x, y, z.
    pub rotor: [f64; 3],
    /// c, N/(m/s)².
    pub body: f64,
}

/// The flight controller's gains (`controller.rs`), PX4's cascade.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gains {
    /// Velocity loop: acceleration per velocity error (P, 1/s), its
    /// integral (I, 1/s²), horizontal and vertical.
    pub vel_p_xy: f64,
    pub vel_i_xy: f64,
    pub vel_p_z: f64,
    pub vel_i_z: f64,
    /// The acceleration the velocity loop may ask, horizontal, m/s², and
    /// the tilt it may fly, degrees.
    pub accel_max_xy: f64,
    pub tilt_max_deg: f64,
    /// Attitude loop: body rate per attitude error, 1/s (roll/pitch, yaw).
    pub att_p: f64,
    pub att_p_yaw: f64,
    /// Rate loop: angular acceleration per rate error (P, 1/s) and its integral (1/s²).
    pub rate_p: f64,
    pub rate_i: f64,
    pub rate_p_yaw: f64,
}

/// Why an airframe cannot fly: the field and what is allowed.
#[derive(Debug, thiserror::Error)]
pub enum AirframeError {
    #[error("airframe {name}: {field} = {value} is not allowed: expected {allowed}")]
    Invalid { name: String, field: &'static str, value: String, allowed: String },
    #[error("airframe {0}: {1}")]
    Unreadable(String, String),
    #[error("unknown airframe `{0}`: allowed are {1}, or a path to an airframe .toml")]
    Unknown(String, String),
}

impl Airframe {
    /// A built-in airframe by name, or an airframe file.
    pub fn resolve(spec: &str) -> Result<Airframe, AirframeError> {
        let text = match BUILTIN.iter().find(|(n, _)| *n == spec) {
            Some((_, t)) => t.to_string(),
            None if spec.ends_with(".toml") => std::fs::read_to_string(Path::new(spec))
                .map_err(|e| AirframeError::Unreadable(spec.into(), format!("cannot read: {e}")))?,
            None => {
                let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
                return Err(AirframeError::Unknown(spec.into(), names.join(", ")));
            }
        };
        let a: Airframe = toml::from_str(&text)
            .map_err(|e| AirframeError::Unreadable(spec.into(), e.to_string().replace('\n', " ")))?;
        a.check()?;
        Ok(a)
    }

    /// Every field finite and in range, and the motors able to lift the mass.
    pub fn check(&self) -> Result<(), AirframeError> {
        let bad = |field: &'static str, value: f64, allowed: &str| {
            Err(AirframeError::Invalid {
                name: self.name.clone(),
                field,
                value: value.to_string(),
                allowed: allowed.into(),
            })
        };
        let m = &self.motor;
        let g = &self.gains;
        let positive = [
            ("mass", self.mass),
            ("inertia[0]", self.inertia[0]),
            ("inertia[1]", self.inertia[1]),
            ("inertia[2]", self.inertia[2]),
            ("arm", self.arm),
            ("motor.k_f", m.k_f),
            ("motor.k_m", m.k_m),
            ("motor.omega_max", m.omega_max),
            ("motor.tau", m.tau),
            ("gains.vel_p_xy", g.vel_p_xy),
            ("gains.vel_p_z", g.vel_p_z),
            ("gains.accel_max_xy", g.accel_max_xy),
            ("gains.tilt_max_deg", g.tilt_max_deg),
            ("gains.att_p", g.att_p),
            ("gains.att_p_yaw", g.att_p_yaw),
            ("gains.rate_p", g.rate_p),
            ("gains.rate_p_yaw", g.rate_p_yaw),
        ];
        for (field, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return bad(field, v, "a finite number > 0");
            }
        }
        let non_negative = [
            ("motor.omega_min", m.omega_min),
            ("drag.rotor[0]", self.drag.rotor[0]),
            ("drag.rotor[1]", self.drag.rotor[1]),
            ("drag.rotor[2]", self.drag.rotor[2]),
            ("drag.body", self.drag.body),
            ("gains.vel_i_xy", g.vel_i_xy),
            ("gains.vel_i_z", g.vel_i_z),
            ("gains.rate_i", g.rate_i),
        ];
        for (field, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, v, "a finite number ≥ 0");
            }
        }
        // A diagonal inertia is positive definite when each moment is > 0;
        // a rigid body's moments also obey the triangle inequality.
        let [a, b, c] = self.inertia;
        if a + b < c || b + c < a || a + c < b {
            return bad("inertia", c.max(a).max(b), "principal moments with each at most the sum of the other two");
        }
        if m.omega_min >= m.omega_max {
            return bad("motor.omega_min", m.omega_min, &format!("below motor.omega_max = {}", m.omega_max));
        }
        if g.tilt_max_deg >= 90.0 {
            return bad("gains.tilt_max_deg", g.tilt_max_deg, "below 90");
        }
        let lift = 4.0 * m.k_f * m.omega_max.powi(2);
        if lift <= self.mass * GRAVITY {
            return bad(
                "motor.omega_max",
                m.omega_max,
                &format!(
                    "motors that lift the mass: 4·k_f·ω_max² = {lift:.3} N is not above m·g = {:.3} N",
                    self.mass * GRAVITY
                ),
            );
        }
        Ok(())
    }

    /// The rotor speed at which four motors hold the mass: ω_h = √(m g / 4 k_f).
    pub fn hover_speed(&self) -> f64 {
        (self.mass * GRAVITY / (4.0 * self.motor.k_f)).sqrt()
    }

    /// Names of the built-in airframes.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN.iter().map(|(n, _)| *n).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_airframe_flies() {
        for name in Airframe::builtin_names() {
            let a = Airframe::resolve(name).unwrap();
            assert_eq!(a.name, name);
            let h = a.hover_speed();
            assert!(h > a.motor.omega_min && h < a.motor.omega_max, "{name}: hover at {h}");
        }
    }

    #[test]
    fn what_cannot_fly_is_refused_by_field() {
        let good = Airframe::resolve("s500").unwrap();
        let refuse = |f: fn(&mut Airframe), field: &str| {
            let mut a = good.clone();
            f(&mut a);
            let e = a.check().unwrap_err().to_string();
            assert!(e.contains(field), "{e}");
        };
        refuse(|a| a.mass = 0.0, "mass = 0 is not allowed: expected a finite number > 0");
        refuse(|a| a.inertia[1] = f64::NAN, "inertia[1] = NaN");
        refuse(|a| a.inertia = [0.01, 0.01, 0.05], "inertia = 0.05");
        refuse(|a| a.motor.omega_max = 100.0, "motors that lift the mass");
        refuse(|a| a.drag.body = -1.0, "drag.body = -1 is not allowed: expected a finite number ≥ 0");
        assert!(Airframe::resolve("nope").unwrap_err().to_string().contains("allowed are s500, crazyflie, fpv5"));
    }
}
