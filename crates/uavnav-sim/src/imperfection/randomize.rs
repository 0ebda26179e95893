//! Domain randomisation of the imperfections: `randomize = { KEY = [lo,
//! hi], ... }` draws each listed setting uniformly from its range at every
//! episode's start, from a stream of its own seeded by the episode seed, so
//! a policy trains on a spread of autopilots, winds and sensors rather than
//! one. Only the scalar settings can be ranged; the others keep their value.

use super::Imperfections;
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The settings that take a range.
pub const RANGED: &[&str] = &[
    "tau_velocity",
    "tau_yaw_rate",
    "accel_max_xy",
    "accel_max_z",
    "gust_sigma",
    "gust_tau",
    "gnss_sigma",
    "gnss_bias_walk",
    "compass_sigma_deg",
    "compass_bias_walk_deg",
    "dt_jitter",
    "depth_noise_a",
    "depth_noise_b",
    "depth_dropout",
];

/// Each ranged setting's `[lo, hi]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Ranges(pub BTreeMap<String, [f64; 2]>);

fn set(imp: &mut Imperfections, key: &str, v: f64) {
    let slot = match key {
        "tau_velocity" => &mut imp.tau_velocity,
        "tau_yaw_rate" => &mut imp.tau_yaw_rate,
        "accel_max_xy" => &mut imp.accel_max_xy,
        "accel_max_z" => &mut imp.accel_max_z,
        "gust_sigma" => &mut imp.gust_sigma,
        "gust_tau" => &mut imp.gust_tau,
        "gnss_sigma" => &mut imp.gnss_sigma,
        "gnss_bias_walk" => &mut imp.gnss_bias_walk,
        "compass_sigma_deg" => &mut imp.compass_sigma_deg,
        "compass_bias_walk_deg" => &mut imp.compass_bias_walk_deg,
        "dt_jitter" => &mut imp.dt_jitter,
        "depth_noise_a" => &mut imp.depth_noise_a,
        "depth_noise_b" => &mut imp.depth_noise_b,
        "depth_dropout" => &mut imp.depth_dropout,
        _ => unreachable!("validated: {key} is one of RANGED"),
    };
    *slot = Some(v);
}

impl Ranges {
    /// This episode's imperfections: `base` with each ranged setting drawn
    /// uniformly from its range (in key order), and no ranges left.
    pub fn draw<R: Rng>(&self, base: &Imperfections, rng: &mut R) -> Imperfections {
        let mut imp = Imperfections { randomize: None, ..base.clone() };
        for (key, [lo, hi]) in &self.0 {
            let v = if lo < hi { rng.random_range(*lo..*hi) } else { *lo };
            set(&mut imp, key, v);
        }
        imp
    }

    /// The first bad range: an unknown key, lo > hi, or an end that the
    /// setting itself would refuse.
    pub fn invalid_field(&self, base: &Imperfections) -> Option<(String, String, String)> {
        for (key, [lo, hi]) in &self.0 {
            let k = format!("randomize.{key}");
            if !RANGED.contains(&key.as_str()) {
                return Some((k, "[..]".into(), format!("one of {}", RANGED.join(", "))));
            }
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Some((k, format!("[{lo}, {hi}]"), "[lo, hi] with lo <= hi".into()));
            }
            for end in [*lo, *hi] {
                let mut imp = Imperfections { randomize: None, ..base.clone() };
                set(&mut imp, key, end);
                if let Some((field, value, allowed)) = imp.invalid_field() {
                    return Some((format!("randomize.{field}"), value, allowed.to_string()));
                }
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
    fn draws_are_uniform_on_each_range() {
        let r = Ranges(BTreeMap::from([("tau_velocity".into(), [0.1, 0.5]), ("gust_sigma".into(), [1.0, 1.0])]));
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(4);
        let taus: Vec<f64> =
            (0..50_000).map(|_| r.draw(&Imperfections::default(), &mut rng).tau_velocity.unwrap()).collect();
        let mean = taus.iter().sum::<f64>() / taus.len() as f64;
        let var = taus.iter().map(|t| (t - mean).powi(2)).sum::<f64>() / taus.len() as f64;
        assert!((mean - 0.3).abs() < 0.002 && (var / (0.4f64.powi(2) / 12.0) - 1.0).abs() < 0.03, "{mean} {var}");
        assert!(taus.iter().all(|t| (0.1..0.5).contains(t)));
        assert_eq!(r.draw(&Imperfections::default(), &mut rng).gust_sigma, Some(1.0));
        let bad = Ranges(BTreeMap::from([("tau_velocity".into(), [0.0, 0.5])]));
        assert_eq!(bad.invalid_field(&Imperfections::default()).unwrap().0, "randomize.tau_velocity");
    }
}
