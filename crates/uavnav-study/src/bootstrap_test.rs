//! The bootstrap test of equal means for samples of unequal size (Efron &
//! Tibshirani 1993, §16.4, with Welch's t as the statistic): each sample
//! is resampled on its own about its own mean, so the null distribution of
//! t* = (x̄* − ȳ* − (x̄ − ȳ))/se* keeps each method's spread, and p is the
//! share of resamples with |t*| ≥ |t|, as (1 + hits)/(1 + B).
//!
//! Why not the permutation test here: a permutation is exact only when the
//! two distributions are the same; when only the means are, and the smaller
//! sample has the larger spread, even the studentized permutation rejects
//! too often (10 seeds of sd 0.05 against 7 of sd 0.24: 0.075 at α = 0.05,
//! where this test rejects 0.05; `tests/comparisons_coverage.rs`). With
//! equal seed counts (every declared comparison without missing runs) the
//! permutation test holds its size and stays (`compare::compare`).

use crate::interval::draw;
use crate::permutation::PermutationP;
use crate::stats::{mean, sd};
use rand::SeedableRng;

/// Resamples the report draws (its Monte Carlo error ≈ 0.0002 at p = 0.05).
pub const RESAMPLES: u64 = 1_000_000;

/// Welch's t of mean(x) − mean(y) − `shift`, or `None` without spread
/// (a standard error at rounding's scale of the means counts as none).
fn welch_t(x: &[f64], y: &[f64], shift: f64) -> Option<f64> {
    let (mx, my) = (mean(x), mean(y));
    let se = (sd(x).powi(2) / x.len() as f64 + sd(y).powi(2) / y.len() as f64).sqrt();
    (se > 1e-12 * (mx.abs() + my.abs()) && se.is_finite()).then(|| (mx - my - shift) / se)
}

/// The two-sided bootstrap p of equal means over `resamples` draws from
/// `seed` (each sample needs at least two values for a spread).
pub fn bootstrap_p(x: &[f64], y: &[f64], resamples: u64, seed: u64) -> PermutationP {
    let d = mean(x) - mean(y);
    let Some(t) = welch_t(x, y, 0.0) else {
        // No spread in either sample: equal means (up to rounding) are a
        // certainty, unequal ones as far from the null as a test can say.
        let equal = d.abs() <= 1e-12 * (mean(x).abs() + mean(y).abs());
        let p = if equal { 1.0 } else { 1.0 / (1 + resamples) as f64 };
        return PermutationP { p, mc_error: 0.0, splits: resamples, exact: equal };
    };
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let (mut xb, mut yb) = (vec![0.0; x.len()], vec![0.0; y.len()]);
    let (mut hits, mut drawn) = (0u64, 0u64);
    for _ in 0..resamples {
        draw(&mut rng, x, &mut xb);
        draw(&mut rng, y, &mut yb);
        if let Some(tb) = welch_t(&xb, &yb, d) {
            hits += u64::from(tb.abs() >= t.abs() * (1.0 - 1e-12));
            drawn += 1;
        }
    }
    let p = (1 + hits) as f64 / (1 + drawn) as f64;
    PermutationP { p, mc_error: (p * (1.0 - p) / drawn.max(1) as f64).sqrt(), splits: drawn, exact: false }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a numpy run of the same procedure (10⁶ resamples, Welch's t,
    /// each sample about its own mean) on {0.2, 0.4, 0.5, 0.6, 0.9} against
    /// {0.7, 0.8, 0.75}: p = 0.1269 there (`t` = −1.928); ours within four Monte Carlo
    /// errors of it.
    #[test]
    fn agrees_with_numpy() {
        let p = bootstrap_p(&[0.2, 0.4, 0.5, 0.6, 0.9], &[0.7, 0.8, 0.75], RESAMPLES, 7);
        assert!((p.p - NUMPY_P).abs() < 4.0 * p.mc_error + 4e-4, "{p:?}");
    }
    const NUMPY_P: f64 = 0.1269;

    /// A sample against itself has p near 1; two constant samples of
    /// different values the smallest p there is.
    #[test]
    fn edge_cases() {
        let x = [0.1, 0.5, 0.3, 0.9];
        assert!(bootstrap_p(&x, &x, 10_000, 1).p > 0.99);
        assert_eq!(bootstrap_p(&[0.2; 3], &[0.4; 4], 100, 1).p, 1.0 / 101.0);
        assert_eq!(bootstrap_p(&[0.2; 3], &[0.2; 4], 100, 1).p, 1.0);
    }
}
