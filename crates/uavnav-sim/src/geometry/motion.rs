//! Moving obstacles: a solid carried along a path that is an analytic
//! function of time (walkers and vehicles shuttling along streets, birds
//! circling). The solid translates and never turns, so at any instant it is
//! a plain [`Primitive`] and every exact query of `query` applies to it.
//!
//! Time is the episode's: 0 at reset, advanced by each control period. A
//! path's own clock is `t + phase`, so that movers on one map are out of step
//! with each other.

use super::shapes::{Aabb, Primitive};
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// The fastest a mover may go, m/s (a car in town is well under it; the
/// bound keeps the continuous crash test's pieces few).
pub const MAX_SPEED: f64 = 50.0;

/// How a mover's displacement from its `shape` position depends on time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Path {
    /// Back and forth along the straight segment from the shape's position
    /// to that position plus `displacement`, at `speed` m/s, turning round
    /// at each end at once (a triangle wave).
    Shuttle {
        displacement: DVec3,
        speed: f64,
        #[serde(default)]
        phase: f64,
    },
    /// Round the vertical axis through `center` (x, y) at `speed` m/s along
    /// the circle (counter-clockwise seen from above when `speed > 0`), the
    /// radius being the shape's horizontal distance from `center`.
    Orbit {
        center: DVec2,
        speed: f64,
        #[serde(default)]
        phase: f64,
    },
}

/// A solid on a path: `shape` is where it is at path time 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mover {
    pub shape: Primitive,
    pub path: Path,
}

/// The centre of a primitive's footprint and its height reference.
fn anchor(p: &Primitive) -> DVec3 {
    match p {
        Primitive::Box(b) => b.center,
        Primitive::Cylinder(c) => c.center.extend(c.z_min),
        Primitive::Sphere(s) => s.center,
    }
}

/// `p` moved by `d`.
pub fn translated(p: &Primitive, d: DVec3) -> Primitive {
    match *p {
        Primitive::Box(mut b) => {
            b.center += d;
            Primitive::Box(b)
        }
        Primitive::Cylinder(mut c) => {
            c.center += d.truncate();
            c.z_min += d.z;
            c.z_max += d.z;
            Primitive::Cylinder(c)
        }
        Primitive::Sphere(mut s) => {
            s.center += d;
            Primitive::Sphere(s)
        }
    }
}

impl Path {
    /// Speed along the path, m/s.
    pub fn speed(&self) -> f64 {
        match *self {
            Path::Shuttle { speed, .. } | Path::Orbit { speed, .. } => speed.abs(),
        }
    }

    /// The displacement at episode time `t` of a solid whose shape sits at
    /// `at` (its footprint centre) at path time 0.
    pub fn displacement(&self, at: DVec3, t: f64) -> DVec3 {
        match *self {
            Path::Shuttle { displacement, speed, phase } => {
                // Legs flown so far; the triangle wave 0 → 1 → 0 over two legs.
                let legs = speed * (t + phase) / displacement.length();
                let u = legs.rem_euclid(2.0);
                displacement * if u <= 1.0 { u } else { 2.0 - u }
            }
            Path::Orbit { center, speed, phase } => {
                let r0 = at.truncate() - center;
                let angle = speed * (t + phase) / r0.length();
                let r = DVec2::from_angle(angle).rotate(r0);
                (r - r0).extend(0.0)
            }
        }
    }

    /// Episode times in `(t0, t1)` where the velocity jumps (a shuttle's
    /// turns), in order: between them the motion is smooth.
    pub fn turns_between(&self, t0: f64, t1: f64, out: &mut Vec<f64>) {
        out.clear();
        if let Path::Shuttle { displacement, speed, phase } = *self {
            if speed == 0.0 {
                return;
            }
            let leg = displacement.length() / speed.abs();
            let first = ((t0 + phase) / leg).floor() + 1.0;
            let mut k = first;
            loop {
                let t = k * leg - phase;
                if t >= t1 {
                    break;
                }
                if t > t0 {
                    out.push(t);
                }
                k += 1.0;
            }
        }
    }
}

impl Mover {
    /// How far the solid has moved from `shape` at episode time `t`.
    pub fn displacement(&self, t: f64) -> DVec3 {
        self.path.displacement(anchor(&self.shape), t)
    }

    /// The solid at episode time `t`.
    pub fn at(&self, t: f64) -> Primitive {
        translated(&self.shape, self.displacement(t))
    }

    /// The radius of an orbit (`None` for a shuttle).
    pub fn orbit_radius(&self) -> Option<f64> {
        match self.path {
            Path::Orbit { center, .. } => Some((anchor(&self.shape).truncate() - center).length()),
            Path::Shuttle { .. } => None,
        }
    }

    /// A box holding the solid at every instant (for scene checks and maps).
    pub fn swept_aabb(&self) -> Aabb {
        let a = self.shape.aabb();
        match self.path {
            Path::Shuttle { displacement: d, .. } => {
                Aabb { min: a.min + d.min(DVec3::ZERO), max: a.max + d.max(DVec3::ZERO) }
            }
            Path::Orbit { center, .. } => {
                let at = anchor(&self.shape);
                let r = (at.truncate() - center).length();
                let (lo, hi) = (a.min - at, a.max - at);
                let c = center.extend(at.z);
                let reach = DVec3::new(r, r, 0.0);
                Aabb { min: c - reach + lo, max: c + reach + hi }
            }
        }
    }

    /// Why the mover is not valid, if it is not.
    pub fn invalid_reason(&self) -> Option<String> {
        if let Some(why) = self.shape.invalid_reason() {
            return Some(why);
        }
        let (speed, phase) = match self.path {
            Path::Shuttle { displacement, speed, phase } => {
                if !displacement.is_finite() || displacement.length() < 1e-6 {
                    return Some(format!(
                        "shuttle displacement must be finite and at least 1e-6 m long, got {:?}",
                        displacement.to_array()
                    ));
                }
                (speed, phase)
            }
            Path::Orbit { center, speed, phase } => {
                if !center.is_finite() {
                    return Some("orbit center must be finite".into());
                }
                let r = self.orbit_radius().unwrap_or_default();
                if r < 1e-6 {
                    return Some(format!(
                        "orbit radius (the shape's horizontal distance from center) must be at least 1e-6 m, got {r}"
                    ));
                }
                (speed, phase)
            }
        };
        if !(speed.is_finite() && speed.abs() <= MAX_SPEED) {
            return Some(format!("path speed must be finite with |speed| <= {MAX_SPEED} m/s, got {speed}"));
        }
        if !phase.is_finite() {
            return Some(format!("path phase must be finite, got {phase}"));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;

    fn ball(at: DVec3) -> Primitive {
        Primitive::Sphere(Sphere { center: at, radius: 0.5 })
    }

    #[test]
    fn shuttle_by_hand() {
        // 10 m along +x at 2 m/s: 5 s a leg.
        let m = Mover {
            shape: ball(DVec3::new(1.0, 2.0, 3.0)),
            path: Path::Shuttle { displacement: DVec3::new(10.0, 0.0, 0.0), speed: 2.0, phase: 0.0 },
        };
        let c = |t: f64| match m.at(t) {
            Primitive::Sphere(s) => s.center,
            _ => unreachable!(),
        };
        assert!((c(0.0) - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-12);
        assert!((c(2.5) - DVec3::new(6.0, 2.0, 3.0)).length() < 1e-12);
        assert!((c(5.0) - DVec3::new(11.0, 2.0, 3.0)).length() < 1e-12);
        assert!((c(7.5) - DVec3::new(6.0, 2.0, 3.0)).length() < 1e-12);
        assert!((c(10.0) - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-12);
        let mut turns = Vec::new();
        m.path.turns_between(4.0, 16.0, &mut turns);
        assert_eq!(turns, vec![5.0, 10.0, 15.0]);
        m.path.turns_between(5.0, 10.0, &mut turns);
        assert!(turns.is_empty(), "ends excluded: {turns:?}");
    }

    #[test]
    fn orbit_by_hand() {
        // Radius 4 about (1, 0), 2π m/s: a quarter turn in 1 s.
        let m = Mover {
            shape: ball(DVec3::new(5.0, 0.0, 7.0)),
            path: Path::Orbit { center: DVec2::new(1.0, 0.0), speed: std::f64::consts::TAU, phase: 0.0 },
        };
        let Primitive::Sphere(s) = m.at(1.0) else { unreachable!() };
        assert!((s.center - DVec3::new(1.0, 4.0, 7.0)).length() < 1e-12, "{:?}", s.center);
        let b = m.swept_aabb();
        assert!(
            (b.min - DVec3::new(-3.5, -4.5, 6.5)).length() < 1e-12
                && (b.max - DVec3::new(5.5, 4.5, 7.5)).length() < 1e-12
        );
    }
}
