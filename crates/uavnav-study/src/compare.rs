//! Two methods compared over seeds, and a study's family of comparisons.
//!
//! Seed k of two methods are unrelated runs, so the two samples are
//! independent: every resampling below resamples each method's seeds on
//! its own (rliable's stratified bootstrap, one task). Per comparison: the
//! difference of means with a 95 % interval (Welch's t below 10 seeds a
//! side, the studentized bootstrap with Welch's standard error from 10), a
//! two-sided permutation p-value, the probability of
//! improvement with a 95 % percentile-bootstrap interval (as rliable
//! reports it), and the power figures of `power.rs`; across a study's
//! comparisons of one metric, Holm's step-down adjustment of the p-values.

use crate::interval::{quantile, Interval, BOOTSTRAP_FROM};
use crate::power::{detectable_difference, pooled_sd, seeds_needed};
use crate::stats::{mean, probability_of_improvement, sd, t_quantile};
use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// Resamples of the two-sample bootstraps and the Monte Carlo permutation test.
pub const RESAMPLES: usize = 4000;
/// Up to this many ways to split the pooled seeds, the permutation test
/// enumerates them all (C(20, 10) = 184 756).
const EXACT_SPLITS: u64 = 200_000;

/// `x` (a method) against `y` (the one it is compared with).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// mean(x) − mean(y).
    pub difference: f64,
    pub difference_ci: Interval,
    /// Two-sided permutation p-value of the difference of means.
    pub p: f64,
    /// `p` after Holm's adjustment across the family (set by `holm`).
    pub p_holm: f64,
    /// P(a run of x beats a run of y), ties half.
    pub improvement: f64,
    pub improvement_ci: Interval,
    /// Smallest difference detectable with 80 % power at α = 0.05 at
    /// these seed counts and the observed pooled spread.
    pub detectable: f64,
    /// Seeds per method to detect a difference of 0.05 and of 0.10.
    pub seeds_for_005: Option<usize>,
    pub seeds_for_010: Option<usize>,
}

/// Compares `x` with `y` (both non-empty); `higher_is_better` orients the
/// probability of improvement. `seed` fixes the resampling.
pub fn compare(x: &[f64], y: &[f64], higher_is_better: bool, seed: u64) -> Comparison {
    let sigma = pooled_sd(sd(x), sd(y));
    Comparison {
        difference: mean(x) - mean(y),
        difference_ci: difference_interval(x, y, seed),
        p: permutation_p(x, y, seed ^ 0x9E37_79B9),
        p_holm: f64::NAN,
        improvement: probability_of_improvement(x, y, higher_is_better),
        improvement_ci: improvement_interval(x, y, higher_is_better, seed ^ 0x7F4A_7C15),
        detectable: detectable_difference(sigma, x.len(), y.len()),
        seeds_for_005: seeds_needed(sigma, 0.05),
        seeds_for_010: seeds_needed(sigma, 0.10),
    }
}

fn draw(rng: &mut impl rand::Rng, from: &[f64], into: &mut [f64]) {
    for v in into.iter_mut() {
        *v = from[rng.random_range(0..from.len())];
    }
}

/// Welch's standard error of mean(x) − mean(y).
fn welch_se(x: &[f64], y: &[f64]) -> f64 {
    (sd(x).powi(2) / x.len() as f64 + sd(y).powi(2) / y.len() as f64).sqrt()
}

/// The 95 % interval of mean(x) − mean(y), as `interval::mean_interval`
/// chooses for one mean: Welch's t (Welch–Satterthwaite degrees of freedom)
/// while either side has fewer than 10 seeds, else the studentized
/// bootstrap with each sample resampled on its own; the point when neither
/// has spread.
pub fn difference_interval(x: &[f64], y: &[f64], seed: u64) -> Interval {
    let d = mean(x) - mean(y);
    let se = welch_se(x, y);
    if se == 0.0 || !se.is_finite() {
        return Interval { lo: d, hi: d };
    }
    if x.len().min(y.len()) < BOOTSTRAP_FROM {
        let (vx, vy) = (sd(x).powi(2) / x.len() as f64, sd(y).powi(2) / y.len() as f64);
        let df =
            (vx + vy).powi(2) / (vx.powi(2) / (x.len() - 1).max(1) as f64 + vy.powi(2) / (y.len() - 1).max(1) as f64);
        let half = t_quantile(0.975, df) * se;
        return Interval { lo: d - half, hi: d + half };
    }
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let (mut xb, mut yb) = (vec![0.0; x.len()], vec![0.0; y.len()]);
    let mut t = Vec::with_capacity(RESAMPLES);
    for _ in 0..RESAMPLES {
        draw(&mut rng, x, &mut xb);
        draw(&mut rng, y, &mut yb);
        let se_b = welch_se(&xb, &yb);
        if se_b > 0.0 {
            t.push((mean(&xb) - mean(&yb) - d) / se_b);
        }
    }
    t.sort_by(f64::total_cmp);
    Interval { lo: d - quantile(&t, 0.975) * se, hi: d - quantile(&t, 0.025) * se }
}

/// The 95 % percentile-bootstrap interval of the probability of improvement.
pub fn improvement_interval(x: &[f64], y: &[f64], higher_is_better: bool, seed: u64) -> Interval {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let (mut xb, mut yb) = (vec![0.0; x.len()], vec![0.0; y.len()]);
    let mut v: Vec<f64> = (0..RESAMPLES)
        .map(|_| {
            draw(&mut rng, x, &mut xb);
            draw(&mut rng, y, &mut yb);
            probability_of_improvement(&xb, &yb, higher_is_better)
        })
        .collect();
    v.sort_by(f64::total_cmp);
    Interval { lo: quantile(&v, 0.025), hi: quantile(&v, 0.975) }
}

/// C(n, k), saturating.
fn choose(n: u64, k: u64) -> u64 {
    (0..k).fold(1u64, |c, i| c.saturating_mul(n - i) / (i + 1))
}

/// The two-sided permutation p-value of mean(x) − mean(y): the share of
/// splits of the pooled values into groups of |x| and |y| whose difference
/// is at least as large in magnitude (ties count; 1e-12 allows for
/// rounding). Every split when there are at most 200 000; otherwise
/// `RESAMPLES` random ones, with p = (1 + hits)/(1 + RESAMPLES), which
/// keeps the test valid.
pub fn permutation_p(x: &[f64], y: &[f64], seed: u64) -> f64 {
    let pooled: Vec<f64> = x.iter().chain(y).copied().collect();
    let (n, k) = (pooled.len(), x.len());
    let total: f64 = pooled.iter().sum();
    let observed = (mean(x) - mean(y)).abs();
    let diff = |sum_x: f64| (sum_x / k as f64 - (total - sum_x) / (n - k) as f64).abs();
    if choose(n as u64, k as u64) <= EXACT_SPLITS {
        let (mut hits, mut count) = (0u64, 0u64);
        let mut pick: Vec<usize> = (0..k).collect();
        loop {
            let s: f64 = pick.iter().map(|&i| pooled[i]).sum();
            hits += u64::from(diff(s) >= observed - 1e-12);
            count += 1;
            // The next k-combination in lexicographic order.
            let Some(i) = (0..k).rev().find(|&i| pick[i] < n - k + i) else { break };
            pick[i] += 1;
            for j in i + 1..k {
                pick[j] = pick[j - 1] + 1;
            }
        }
        hits as f64 / count as f64
    } else {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut v = pooled.clone();
        let mut hits = 0u64;
        for _ in 0..RESAMPLES {
            // A random split: the first k after a partial Fisher–Yates shuffle.
            for i in 0..k {
                let j = rng.random_range(i..n);
                v.swap(i, j);
            }
            hits += u64::from(diff(v[..k].iter().sum()) >= observed - 1e-12);
        }
        (1 + hits) as f64 / (1 + RESAMPLES) as f64
    }
}

/// Holm's step-down adjustment: with the m p-values sorted, the i-th
/// smallest becomes max over j ≤ i of min(1, (m − j + 1)·p₍ⱼ₎), returned
/// in the input's order. Controls the chance of any false rejection in the
/// family at the level the adjusted values are read at.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (j, &i) in order.iter().enumerate() {
        running = running.max(((m - j) as f64 * p[i]).min(1.0));
        out[i] = running;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// {0, 1} against {2, 3}: the 6 splits of {0, 1, 2, 3} into pairs have
    /// |difference| 2 (twice: the observed split and its mirror), 1, 1, 0, 0.
    #[test]
    fn exact_permutation_p_by_hand() {
        assert!((permutation_p(&[0.0, 1.0], &[2.0, 3.0], 1) - 2.0 / 6.0).abs() < 1e-15);
        // Identical samples: every split is at least as extreme as 0.
        assert_eq!(permutation_p(&[1.0, 1.0], &[1.0, 1.0], 1), 1.0);
        // 5 against 5, fully separated: 2 of the 252 splits.
        let p = permutation_p(&[0.0, 0.1, 0.2, 0.3, 0.4], &[1.0, 1.1, 1.2, 1.3, 1.4], 1);
        assert!((p - 2.0 / 252.0).abs() < 1e-15);
    }

    /// Above 200 000 splits the test samples them; fully separated samples of
    /// 20 stay at the smallest p it can give, 1/(1 + 4000).
    #[test]
    fn monte_carlo_permutation_p() {
        let x: Vec<f64> = (0..20).map(|i| i as f64).collect();
        let y: Vec<f64> = (0..20).map(|i| 100.0 + i as f64).collect();
        assert_eq!(permutation_p(&x, &y, 1), 1.0 / 4001.0);
        let p = permutation_p(&x, &x, 1);
        assert!(p > 0.99, "{p}");
    }

    /// Holm by hand: p = (0.01, 0.04, 0.03) → sorted 0.01·3 = 0.03,
    /// 0.03·2 = 0.06, 0.04·1 = 0.04 → running max 0.03, 0.06, 0.06.
    #[test]
    fn holm_by_hand() {
        let adj = holm(&[0.01, 0.04, 0.03]);
        let want = [0.03, 0.06, 0.06];
        assert!(adj.iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-15), "{adj:?}");
        // 0.6·2 caps at 1, and the running maximum carries it to 0.9's place.
        assert_eq!(holm(&[0.6, 0.9]), vec![1.0, 1.0]);
    }

    /// Welch by hand: {0, 1, 2} against {0, 0, 0, 0, 4}: variances of the
    /// means 1/3 and 3.2/5 = 0.64, se = √0.97333, df = 0.97333² /
    /// ((1/3)²/2 + 0.64²/4) = 5.9977; t(0.975, 5.9977) = 2.447134 (scipy).
    #[test]
    fn welch_interval_by_hand() {
        let i = difference_interval(&[0.0, 1.0, 2.0], &[0.0, 0.0, 0.0, 0.0, 4.0], 1);
        let half = 2.447_134 * 0.973_333f64.sqrt();
        assert!((i.lo - (0.2 - half)).abs() < 1e-3 && (i.hi - (0.2 + half)).abs() < 1e-3, "{i:?}");
    }

    #[test]
    fn comparison_fields_agree_with_their_parts() {
        let (x, y) = ([0.6, 0.7, 0.8, 0.5, 0.9], [0.4, 0.5, 0.6, 0.3, 0.7]);
        let c = compare(&x, &y, true, 7);
        assert!((c.difference - 0.2).abs() < 1e-12);
        assert!(c.difference_ci.contains(0.2) && c.difference_ci.lo > -0.2 && c.difference_ci.hi < 0.6);
        assert!(c.improvement_ci.contains(c.improvement));
        // Both samples have sd √0.025: pooled the same.
        assert!((c.detectable - detectable_difference(0.025f64.sqrt(), 5, 5)).abs() < 1e-12);
        assert!(c.seeds_for_005.unwrap() > c.seeds_for_010.unwrap());
    }
}
