//! 95 % intervals for a mean over seeds, and the bootstrap resamples they
//! are built from.
//!
//! The report's interval (`mean_interval`) is Student's t below 10 seeds
//! and the **studentized bootstrap** (bootstrap-t; Efron & Tibshirani 1993,
//! ch. 12) from 10: the quantiles of `t* = (x̄* − x̄)/(s*/√n)` over
//! resamples take the place of Student's t. Why: on simulated per-seed
//! success rates like ours (a Beta of mean 0.3, 0.6 or 0.9 and sd 0.05 or
//! 0.15, each seed scored on 50 test episodes; `tests/coverage.rs`) the
//! percentile bootstrap we used before covers 74–85 % at 5 seeds. Student's
//! t covers 93–95 % at 5 seeds, but where the rates crowd against 1 with a
//! long lower tail (mean 0.9, sd 0.15, the 2D study's situation) it stays
//! short, 86 % at 10 seeds and 92 % at 30, where the bootstrap-t holds
//! 94–96 %. Below 10 seeds the bootstrap-t covers as well as t but is
//! erratic: a resample that repeats one value has a tiny s*, and the
//! interval can run far past the data (on main-3d's 5 seeds, an episode
//! length interval reached −1 525). One case no interval over 5 seeds
//! reaches: that skewed population (t 0.80, bootstrap-t 0.82, percentile
//! 0.74), because 38 % of samples of five contain none of its lower tail.
//! `docs/statistics.md` has the whole table.

use crate::stats::{mean, sd, t_quantile};
use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// A two-sided interval `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    /// The interval cut to `[min, max]` (a rate's interval to [0, 1]).
    pub fn within(self, min: f64, max: f64) -> Interval {
        Interval { lo: self.lo.clamp(min, max), hi: self.hi.clamp(min, max) }
    }

    /// The interval with its distances from `centre` scaled by `kappa`.
    pub fn widened(self, centre: f64, kappa: f64) -> Interval {
        Interval { lo: centre - (centre - self.lo) * kappa, hi: centre + (self.hi - centre) * kappa }
    }

    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }
}

/// The 95 % Wilson score interval of a rate of `k` successes in `n`
/// trials (a deterministic controller's success over test episodes).
pub fn wilson_interval(k: usize, n: usize) -> Interval {
    if n == 0 {
        return Interval { lo: 0.0, hi: 1.0 };
    }
    const Z: f64 = 1.959_963_984_540_054;
    let (n, p) = (n as f64, k as f64 / n as f64);
    let denom = 1.0 + Z * Z / n;
    let centre = (p + Z * Z / (2.0 * n)) / denom;
    let half = Z / denom * (p * (1.0 - p) / n + Z * Z / (4.0 * n * n)).sqrt();
    Interval { lo: (centre - half).max(0.0), hi: (centre + half).min(1.0) }
}

/// Resamples drawn when there are too many to enumerate.
pub const MONTE_CARLO_RESAMPLES: usize = 4000;
/// Up to this many values every one of the nⁿ resamples is enumerated
/// (6⁶ = 46 656), so the interval is the exact bootstrap one.
const EXACT_UP_TO: usize = 6;

/// Calls `f` with the indices of every bootstrap resample of `n` values
/// (all nⁿ of them for n ≤ 6), or of `MONTE_CARLO_RESAMPLES` drawn from a
/// generator seeded with `seed`, so that a report is reproducible.
pub fn resamples(n: usize, seed: u64, mut f: impl FnMut(&[usize])) {
    let mut idx = vec![0; n];
    if n <= EXACT_UP_TO {
        for mut code in 0..n.pow(n as u32) {
            for i in idx.iter_mut() {
                *i = code % n;
                code /= n;
            }
            f(&idx);
        }
    } else {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        for _ in 0..MONTE_CARLO_RESAMPLES {
            for i in idx.iter_mut() {
                *i = rng.random_range(0..n);
            }
            f(&idx);
        }
    }
}

/// Fills `into` with values drawn from `from` with replacement (one
/// sample's bootstrap resample; each sample of a comparison is resampled
/// on its own).
pub fn draw(rng: &mut impl rand::Rng, from: &[f64], into: &mut [f64]) {
    for v in into.iter_mut() {
        *v = from[rng.random_range(0..from.len())];
    }
}

/// The `level` quantile of sorted values: the smallest value whose
/// cumulative share reaches `level`.
pub fn quantile(sorted: &[f64], level: f64) -> f64 {
    let k = ((level * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[k - 1]
}

/// Fewest values for the bootstrap-t; below, Student's t.
pub const BOOTSTRAP_FROM: usize = 10;

/// The report's 95 % interval of the mean of `x`: the `pivot_interval`
/// widened by `width_factor` about the mean. Values all equal give the
/// single point.
pub fn mean_interval(x: &[f64]) -> Interval {
    pivot_interval(x).widened(mean(x), width_factor(x.len()))
}

/// Student's t below `BOOTSTRAP_FROM` values, the studentized bootstrap
/// from there (see the module).
pub fn pivot_interval(x: &[f64]) -> Interval {
    if x.len() < BOOTSTRAP_FROM {
        student_t_interval(x)
    } else {
        studentized_interval(x)
    }
}

/// The factor κ(n) by which the report widens a mean's interval over n
/// seeds about the mean, calibrated on nh-center's own seeds: main-3d-40's
/// per-seed success rates of the four methods that learn, split into even
/// and odd seeds, each half resampled as a population; κ(n) is the
/// smallest (in steps of 0.01) at which the interval covers 95 % on every
/// half of every method (`tests/comparisons_coverage.rs` recomputes it).
/// Why: about one seed in 40 collapses and a few more stay low, most
/// samples of 5, 10 or 20 seeds contain none of them, and the unwidened
/// interval then covers 0.92 (at 20 seeds of sac, 0.91).
pub fn width_factor(n: usize) -> f64 {
    calibrated(&MEAN_WIDTH, n)
}

/// κ(n) of a mean at the seed counts it was calibrated at (`width_factor`).
pub const MEAN_WIDTH: [(usize, f64); 4] = [(5, 1.66), (10, 1.34), (20, 1.38), (40, 1.04)];

/// The factor of the largest calibrated seed count not above `n`, and
/// below the smallest one that one's (fewer seeds need no less widening).
pub fn calibrated(table: &[(usize, f64)], n: usize) -> f64 {
    table.iter().rev().find(|(from, _)| n >= *from).or(table.first()).map_or(1.0, |(_, kappa)| *kappa)
}

/// The 95 % Student's t interval of the mean.
pub fn student_t_interval(x: &[f64]) -> Interval {
    let (n, m, s) = (x.len(), mean(x), sd(x));
    if n < 2 || s == 0.0 || !s.is_finite() {
        return Interval { lo: m, hi: m };
    }
    let half = t_quantile(0.975, (n - 1) as f64) * s / (n as f64).sqrt();
    Interval { lo: m - half, hi: m + half }
}

/// The 95 % studentized-bootstrap interval of the mean. Resamples with no
/// spread have no t* and are left out; values all equal give the point.
pub fn studentized_interval(x: &[f64]) -> Interval {
    let (n, m, s) = (x.len(), mean(x), sd(x));
    if n < 2 || s == 0.0 || !s.is_finite() {
        return Interval { lo: m, hi: m };
    }
    let root_n = (n as f64).sqrt();
    let mut t = Vec::new();
    let mut v = vec![0.0; n];
    resamples(n, 0x5EED_0001, |idx| {
        for (v, &i) in v.iter_mut().zip(idx) {
            *v = x[i];
        }
        let sb = sd(&v);
        if sb > 0.0 {
            t.push((mean(&v) - m) / (sb / root_n));
        }
    });
    t.sort_by(f64::total_cmp);
    let se = s / root_n;
    Interval { lo: m - quantile(&t, 0.975) * se, hi: m - quantile(&t, 0.025) * se }
}

/// The 95 % percentile-bootstrap interval of the mean (what the report
/// showed before; kept as the baseline the coverage test measures).
pub fn percentile_interval(x: &[f64]) -> Interval {
    let n = x.len();
    let mut means = Vec::new();
    resamples(n, 0x5EED_0002, |idx| means.push(idx.iter().map(|&i| x[i]).sum::<f64>() / n as f64));
    means.sort_by(f64::total_cmp);
    Interval { lo: quantile(&means, 0.025), hi: quantile(&means, 0.975) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentile_interval_by_hand() {
        // {0, 1}: resample means 0 (1/4), 1/2 (1/2), 1 (1/4).
        assert_eq!(percentile_interval(&[0.0, 1.0]), Interval { lo: 0.0, hi: 1.0 });
        // {0, 0, 0, 0, 1}: P(mean = 0) = (4/5)^5 = 0.328; P(k ≤ 3) = 0.993 -> upper end 3/5.
        let i = percentile_interval(&[0.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(i.lo, 0.0);
        assert!((i.hi - 0.6).abs() < 1e-12, "{i:?}");
        assert_eq!(percentile_interval(&[0.9, 0.9, 0.9]), Interval { lo: 0.9, hi: 0.9 });
    }

    /// Below ten values, Student's t: {0, 1} has x̄ = ½, s = 1/√2, so the
    /// half-width is t(0.975, 1)·½ = 12.7062·½, and the report's is that
    /// times the 5-seed factor 1.66.
    #[test]
    fn student_t_below_ten_values() {
        let i = pivot_interval(&[0.0, 1.0]);
        assert!((i.lo - (0.5 - 6.353_102)).abs() < 1e-5 && (i.hi - (0.5 + 6.353_102)).abs() < 1e-5, "{i:?}");
        let w = mean_interval(&[0.0, 1.0]);
        assert!((w.hi - (0.5 + 1.66 * 6.353_102)).abs() < 1e-5 && (w.lo - (0.5 - 1.66 * 6.353_102)).abs() < 1e-5);
        assert_eq!(
            (width_factor(2), width_factor(9), width_factor(10), width_factor(39), width_factor(400)),
            (1.66, 1.66, 1.34, 1.38, 1.04)
        );
        assert_eq!(mean_interval(&[0.7; 4]), Interval { lo: 0.7, hi: 0.7 });
        assert_eq!(mean_interval(&[0.7]), Interval { lo: 0.7, hi: 0.7 });
    }

    /// {0, 0, 0, 0, 1}: x̄ = 0.2, s = √0.2, se = 0.2. Of the 3 125
    /// resamples, those with k ones (k = 1..4, counts 1 280, 640, 160, 20)
    /// have spread, with t* = 0, 0.8165, 1.633 and 3. The 2.5 % quantile of
    /// the 2 100 is 0 (the 53rd), the 97.5 % one 1.633 (the 2 048th), so
    /// the interval is [0.2 − 1.633·0.2, 0.2 − 0].
    #[test]
    fn studentized_interval_by_hand() {
        let i = studentized_interval(&[0.0, 0.0, 0.0, 0.0, 1.0]);
        let t3 = 0.4 / (0.3f64.sqrt() / 5f64.sqrt());
        assert!((i.lo - (0.2 - t3 * 0.2)).abs() < 1e-12 && (i.hi - 0.2).abs() < 1e-12, "{i:?}");
        assert_eq!(studentized_interval(&[0.9; 6]), Interval { lo: 0.9, hi: 0.9 });
    }

    /// Above six values the resamples are drawn; the report's interval
    /// (bootstrap-t at ten) still holds the mean, and a shifted sample gives
    /// the shifted interval.
    #[test]
    fn monte_carlo_interval_is_equivariant() {
        let x: Vec<f64> = (0..10).map(|i| (i as f64 * 0.7).sin()).collect();
        let shifted: Vec<f64> = x.iter().map(|v| v + 2.0).collect();
        let (a, b) = (mean_interval(&x), mean_interval(&shifted));
        assert!(a.contains(mean(&x)));
        assert!((b.lo - a.lo - 2.0).abs() < 1e-9 && (b.hi - a.hi - 2.0).abs() < 1e-9);
    }
}

#[cfg(test)]
mod wilson_tests {
    use super::wilson_interval;

    #[test]
    fn wilson_by_hand() {
        // 5 of 50: centre (0.1 + z²/100)/(1 + z²/50) = 0.12854, half-width
        // z/(1 + z²/50)·sqrt(0.0018 + z²/10000) = 0.08506.
        let i = wilson_interval(5, 50);
        assert!((i.lo - 0.043_48).abs() < 1e-4 && (i.hi - 0.213_60).abs() < 1e-4, "{i:?}");
        // 0 of 50: [0, z²/(n + z²)] = [0, 0.0714].
        let i = wilson_interval(0, 50);
        assert!(i.lo == 0.0 && (i.hi - 0.071_35).abs() < 1e-4, "{i:?}");
    }
}
