//! The interval of the probability of improvement, P(a run of x beats a
//! run of y) + ½ P(tie) (rliable's; `stats::probability_of_improvement`).
//!
//! rliable reports a percentile-bootstrap interval; on populations like
//! ours it covers 0.889 at 5 seeds and 0.927 at 10
//! (`tests/comparisons_coverage.rs`), short as the percentile bootstrap of
//! a mean is. The report uses the **BCa** interval instead (bias-corrected
//! and accelerated; Efron 1987, Efron & Tibshirani 1993 ch. 14) on the same
//! stratified resamples: the percentile levels are moved by the bootstrap's
//! median bias z₀ and by the acceleration a from each sample's jackknife
//! influence values, which for this bounded, skewed U-statistic is what the
//! percentile interval lacks.

use crate::interval::{draw, quantile, Interval};
use crate::stats::probability_of_improvement;
use rand::SeedableRng;
use statrs::distribution::{ContinuousCDF, Normal};

/// Resamples of the bootstrap.
const RESAMPLES: usize = 4000;

/// The acceleration of BCa from the two samples' jackknives: with U the
/// influence values (n − 1)(θ̄₍.₎ − θ₍ᵢ₎) of each sample,
/// a = Σ U³/n³ / (6 (Σ U²/n²)^{3/2}) over both (Efron 1987, the
/// multi-sample form); 0 where a sample has one value or nothing moves.
fn acceleration(x: &[f64], y: &[f64], higher_is_better: bool) -> f64 {
    let mut cubes = 0.0;
    let mut squares = 0.0;
    for (k, own) in [x, y].into_iter().enumerate() {
        let n = own.len();
        if n < 2 {
            return 0.0;
        }
        let theta: Vec<f64> = (0..n)
            .map(|i| {
                let rest: Vec<f64> = own.iter().enumerate().filter(|&(j, _)| j != i).map(|(_, v)| *v).collect();
                let (a, b) = if k == 0 { (rest.as_slice(), y) } else { (x, rest.as_slice()) };
                probability_of_improvement(a, b, higher_is_better)
            })
            .collect();
        let bar = theta.iter().sum::<f64>() / n as f64;
        let nf = n as f64;
        for t in theta {
            let u = (nf - 1.0) * (bar - t);
            cubes += u.powi(3) / nf.powi(3);
            squares += u * u / (nf * nf);
        }
    }
    if squares == 0.0 {
        0.0
    } else {
        cubes / (6.0 * squares.powf(1.5))
    }
}

/// The 95 % BCa interval of the probability of improvement of `x` over
/// `y`, each sample resampled on its own (`seed` fixes the resamples).
pub fn improvement_interval(x: &[f64], y: &[f64], higher_is_better: bool, seed: u64) -> Interval {
    let theta = probability_of_improvement(x, y, higher_is_better);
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
    let normal = Normal::standard();
    // z₀: the bootstrap's median bias, ties counted half, kept off 0 and 1.
    let below =
        v.iter().filter(|&&t| t < theta).count() as f64 + 0.5 * v.iter().filter(|&&t| t == theta).count() as f64;
    let b = v.len() as f64;
    let z0 = normal.inverse_cdf((below / b).clamp(0.5 / b, 1.0 - 0.5 / b));
    let a = acceleration(x, y, higher_is_better);
    let level = |z: f64| {
        let shifted = z0 + z;
        let denominator = 1.0 - a * shifted;
        if denominator > 0.0 {
            normal.cdf(z0 + shifted / denominator)
        } else {
            normal.cdf(z)
        }
    };
    let (lo, hi) = (level(normal.inverse_cdf(0.025)), level(normal.inverse_cdf(0.975)));
    Interval { lo: quantile(&v, lo), hi: quantile(&v, hi) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The jackknife acceleration by hand: with one value in y there is
    /// none; for x = {0, 1, 2} against y = {1, 1.5} (θ = 2.5/6) the
    /// leave-one-out values below are counted pair by pair, and the
    /// multi-sample formula is written out on them.
    #[test]
    fn acceleration_matches_the_formula() {
        assert_eq!(acceleration(&[0.0, 1.0], &[0.5], true), 0.0);
        let (x, y) = ([0.0, 1.0, 2.0], [1.0, 1.5]);
        // Jackknife values: x without 0 → {1, 2} vs {1, 1.5}: (0.5 + 0 + 1 + 1)/4 = 0.625;
        // without 1 → {0, 2}: (0 + 0 + 1 + 1)/4 = 0.5; without 2 → {0, 1}: (0 + 0 + 0.5 + 0)/4 = 0.125.
        // y without 1 → vs {1.5}: (0 + 0 + 1)/3 = 1/3; without 1.5 → vs {1}: (0 + 0.5 + 1)/3 = 0.5.
        let ux: Vec<f64> = [0.625, 0.5, 0.125].iter().map(|t| 2.0 * (0.416_666_666_666_666_7 - t)).collect();
        let uy: Vec<f64> = [1.0 / 3.0, 0.5].iter().map(|t| 1.0 * (0.416_666_666_666_666_7 - t)).collect();
        let cubes = ux.iter().map(|u| u.powi(3) / 27.0).sum::<f64>() + uy.iter().map(|u| u.powi(3) / 8.0).sum::<f64>();
        let squares = ux.iter().map(|u| u * u / 9.0).sum::<f64>() + uy.iter().map(|u| u * u / 4.0).sum::<f64>();
        let want = cubes / (6.0 * squares.powf(1.5));
        assert!((acceleration(&x, &y, true) - want).abs() < 1e-12, "{} vs {want}", acceleration(&x, &y, true));
    }

    /// Identical samples: every resample's θ is ½ or near it, and the
    /// interval holds ½; full separation gives the point 1.
    #[test]
    fn interval_edges() {
        let i = improvement_interval(&[0.5; 6], &[0.5; 6], true, 1);
        assert_eq!((i.lo, i.hi), (0.5, 0.5));
        let i = improvement_interval(&[0.9, 0.95, 1.0], &[0.1, 0.2, 0.3], true, 1);
        assert_eq!((i.lo, i.hi), (1.0, 1.0));
        let i = improvement_interval(&[0.6, 0.7, 0.8, 0.5, 0.9], &[0.4, 0.5, 0.6, 0.3, 0.7], true, 7);
        assert!(i.lo < 0.76 && 0.76 < i.hi, "{i:?}");
    }
}
