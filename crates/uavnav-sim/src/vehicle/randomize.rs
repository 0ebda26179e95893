//! Domain randomisation of the airframe: `airframe_ranges = { mass = [0.8,
//! 1.2], ... }` scales each listed quantity of the airframe by a factor
//! drawn uniformly from its range at every episode's start (from the
//! vehicle's own stream), while the flight controller keeps the nominal
//! airframe's gains, as an autopilot tuned once flies a vehicle that is
//! heavier, slower or draggier than it was tuned for.

use super::airframe::Airframe;
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The quantities that take a range, in the order of `Factors`.
pub const SCALED: [&str; 5] = ["mass", "inertia", "k_f", "motor_tau", "drag"];

/// Each scaled quantity's `[lo, hi]` factor.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct AirframeRanges(pub BTreeMap<String, [f64; 2]>);

/// One episode's factors, in the order of `SCALED`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Factors(pub [f64; 5]);

impl Default for Factors {
    fn default() -> Self {
        Factors([1.0; 5])
    }
}

impl Factors {
    /// The airframe with these factors: mass, all three moments of
    /// inertia, the thrust coefficient k_f (and k_m with it, so the
    /// torque-to-thrust ratio stays), the motors' time constant, the rotor
    /// and body drag.
    pub fn apply(&self, a: &Airframe) -> Airframe {
        let [mass, inertia, k_f, tau, drag] = self.0;
        let mut s = a.clone();
        s.mass *= mass;
        s.inertia = a.inertia.map(|j| j * inertia);
        s.motor.k_f *= k_f;
        s.motor.k_m *= k_f;
        s.motor.tau *= tau;
        s.drag.rotor = a.drag.rotor.map(|d| d * drag);
        s.drag.body *= drag;
        s
    }
}

impl AirframeRanges {
    /// This episode's factors, each drawn in key order (1 where unlisted).
    pub fn draw<R: Rng>(&self, rng: &mut R) -> Factors {
        let mut f = Factors::default();
        for (key, [lo, hi]) in &self.0 {
            let i = SCALED.iter().position(|k| k == key).expect("validated: a key of SCALED");
            f.0[i] = if lo < hi { rng.random_range(*lo..*hi) } else { *lo };
        }
        f
    }

    /// The first bad range: an unknown key, an end that is not a positive
    /// finite number, lo > hi, or a corner of the ranges at which the
    /// airframe could not fly (every corner is checked, so no draw can).
    pub fn invalid_field(&self, base: &Airframe) -> Option<(String, String, String)> {
        for (key, [lo, hi]) in &self.0 {
            let k = format!("vehicle.airframe_ranges.{key}");
            if !SCALED.contains(&key.as_str()) {
                return Some((k, "[..]".into(), format!("one of {}", SCALED.join(", "))));
            }
            if !(lo.is_finite() && hi.is_finite() && *lo > 0.0 && lo <= hi) {
                return Some((k, format!("[{lo}, {hi}]"), "[lo, hi] factors with 0 < lo <= hi".into()));
            }
        }
        let ranged: Vec<(usize, [f64; 2])> =
            self.0.iter().map(|(k, r)| (SCALED.iter().position(|s| s == k).expect("checked above"), *r)).collect();
        for corner in 0..1usize << ranged.len() {
            let mut f = Factors::default();
            for (bit, (i, [lo, hi])) in ranged.iter().enumerate() {
                f.0[*i] = if corner >> bit & 1 == 1 { *hi } else { *lo };
            }
            if let Err(e) = f.apply(base).check() {
                return Some((
                    "vehicle.airframe_ranges".into(),
                    format!("{:?}", f.0),
                    format!("ranges at whose every corner the airframe flies ({e})"),
                ));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn factors_scale_what_they_name() {
        let a = Airframe::resolve("s500").unwrap();
        let s = Factors([1.2, 0.5, 0.9, 2.0, 1.5]).apply(&a);
        assert_eq!(s.mass, 1.5 * 1.2);
        assert_eq!(s.inertia, a.inertia.map(|j| j * 0.5));
        assert_eq!((s.motor.k_f, s.motor.k_m / s.motor.k_f), (a.motor.k_f * 0.9, a.motor.k_m / a.motor.k_f));
        assert_eq!((s.motor.tau, s.drag.body), (a.motor.tau * 2.0, a.drag.body * 1.5));
        assert_eq!(s.gains, a.gains);
    }

    /// Draws are uniform on each range: the mean of 20 000 within four
    /// standard errors of the midpoint; unlisted factors stay 1.
    #[test]
    fn draws_are_uniform_on_their_ranges() {
        let r = AirframeRanges([("mass".to_string(), [0.8, 1.2])].into_iter().collect());
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
        let n = 20_000;
        let draws: Vec<Factors> = (0..n).map(|_| r.draw(&mut rng)).collect();
        let mean = draws.iter().map(|f| f.0[0]).sum::<f64>() / n as f64;
        let se = 0.4 / 12f64.sqrt() / (n as f64).sqrt();
        assert!((mean - 1.0).abs() < 4.0 * se, "{mean}");
        assert!(draws.iter().all(|f| (0.8..1.2).contains(&f.0[0]) && f.0[1..] == [1.0; 4]));
    }

    #[test]
    fn ranges_an_airframe_cannot_fly_at_are_refused() {
        let a = Airframe::resolve("s500").unwrap();
        let r = |k: &str, lo: f64, hi: f64| AirframeRanges([(k.to_string(), [lo, hi])].into_iter().collect());
        assert!(r("mass", 0.8, 1.2).invalid_field(&a).is_none());
        assert!(r("weight", 0.8, 1.2).invalid_field(&a).unwrap().2.contains("one of mass, inertia"));
        assert!(r("mass", 1.2, 0.8).invalid_field(&a).unwrap().2.contains("0 < lo <= hi"));
        // Twice the mass: 4 k_f ω_max² = 28.3 N is not above 2 × 14.7 N.
        assert!(r("mass", 1.0, 2.0).invalid_field(&a).unwrap().2.contains("motors that lift the mass"));
    }
}
