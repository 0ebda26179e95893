//! How much a comparison of two methods over seeds can resolve: the
//! smallest difference of means a two-sided two-sample t-test at α = 0.05
//! detects with 80 % power given the spread the study saw, and how many
//! seeds per method a given difference needs.
//!
//! The usual approximation to the noncentral t (Cohen 1988; what power
//! tables use): a difference δ is detected with power 1 − β when
//! `δ ≥ (t(1 − α/2, df) + t(1 − β, df))·σ·√(1/n₁ + 1/n₂)`, `df = n₁ + n₂ − 2`,
//! with σ the pooled standard deviation `√((s₁² + s₂²)/2)`. The power test
//! in `tests/power.rs` checks it by simulation (`cargo test -p uavnav-study
//! --test power`).

use crate::stats::t_quantile;

/// The test's level and the power asked for.
pub const ALPHA: f64 = 0.05;
pub const POWER: f64 = 0.8;
/// Seed counts searched for `seeds_needed`.
const MAX_SEEDS: usize = 100_000;

/// `√((s₁² + s₂²)/2)`.
pub fn pooled_sd(s1: f64, s2: f64) -> f64 {
    ((s1 * s1 + s2 * s2) / 2.0).sqrt()
}

fn multiplier(df: f64) -> f64 {
    t_quantile(1.0 - ALPHA / 2.0, df) + t_quantile(POWER, df)
}

/// The smallest difference detected with 80 % power at α = 0.05 with `n1`
/// and `n2` seeds and pooled standard deviation `sigma`.
pub fn detectable_difference(sigma: f64, n1: usize, n2: usize) -> f64 {
    if n1 + n2 < 3 {
        return f64::INFINITY;
    }
    multiplier((n1 + n2 - 2) as f64) * sigma * (1.0 / n1 as f64 + 1.0 / n2 as f64).sqrt()
}

/// Seeds per method (the same for both) to detect `delta` with 80 % power
/// at α = 0.05; `None` beyond 100 000 or when there is no spread to go on.
pub fn seeds_needed(sigma: f64, delta: f64) -> Option<usize> {
    if !(sigma > 0.0 && delta > 0.0) {
        return None;
    }
    // The difference shrinks as n grows: bisect for the first n that reaches delta.
    let reaches = |n: usize| detectable_difference(sigma, n, n) <= delta;
    if !reaches(MAX_SEEDS) {
        return None;
    }
    let (mut lo, mut hi) = (2, MAX_SEEDS);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if reaches(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    Some(lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The figures: σ = 0.14–0.17 and δ = 0.10 need 30–45 seeds
    /// by the normal approximation 2(z₀.₉₇₅ + z₀.₈)²σ²/δ² = 15.7σ²/δ²
    /// (30.8 and 45.4); the t version needs one more.
    #[test]
    fn seeds_for_a_tenth_match_the_normal_approximation() {
        for (sigma, normal) in [(0.14, 30.77), (0.17, 45.37)] {
            let n = seeds_needed(sigma, 0.10).unwrap() as f64;
            assert!(n >= normal && n <= normal + 2.0, "sigma {sigma}: {n} seeds");
        }
        assert_eq!(seeds_needed(0.0, 0.1), None);
    }

    /// By hand at n = 5 a side: df = 8, t(0.975, 8) = 2.306004,
    /// t(0.8, 8) = 0.888889, √(2/5) = 0.632456.
    #[test]
    fn detectable_difference_by_hand() {
        let d = detectable_difference(0.15, 5, 5);
        assert!((d - (2.306_004 + 0.888_889) * 0.15 * 0.632_456).abs() < 1e-5, "{d}");
        assert!((pooled_sd(0.3, 0.4) - 0.125f64.sqrt()).abs() < 1e-15);
    }
}
