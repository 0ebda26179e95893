//! Two methods compared over seeds.
//!
//! Seed k of two methods are unrelated runs, so the two samples are
//! independent: every resampling below resamples each method's seeds on
//! its own (rliable's stratified bootstrap, one task). Per comparison: the
//! difference of means with its 95 % interval (Welch's t below 10 seeds a
//! side, the studentized bootstrap with Welch's standard error from 10,
//! either widened by the factor calibrated on nh-center's seeds,
//! `difference_width_factor`) and the 90 % interval of the same kind with
//! the two one-sided tests (TOST) it stands for; a two-sided p-value (the
//! permutation test's, `permutation.rs`, with equal seed counts, else the
//! bootstrap test's, `bootstrap_test.rs`); the probability of improvement
//! with its 95 % BCa interval (`improvement.rs`); and the power figures of
//! `power.rs`. What a family of comparisons adds (Holm, Benjamini–Hochberg,
//! verdicts) is in `multiplicity.rs` and `equivalence.rs`.

use crate::bootstrap_test::{bootstrap_p, RESAMPLES as BOOTSTRAP_RESAMPLES};
use crate::improvement::improvement_interval;
use crate::interval::{calibrated, draw, quantile, Interval, BOOTSTRAP_FROM};
use crate::permutation::{permutation_p, PermutationP};
use crate::power::{detectable_difference, pooled_sd, seeds_needed};
use crate::stats::{mean, probability_of_improvement, sd, t_quantile};
use rand::SeedableRng;
use serde::Serialize;

/// Resamples of the two-sample bootstraps.
pub const RESAMPLES: usize = 4000;

/// `x` (a method) against `y` (the one it is compared with).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// mean(x) − mean(y).
    pub difference: f64,
    pub difference_ci: Interval,
    /// The 90 % interval of the same kind: the two one-sided tests at
    /// α = 0.05 show equivalence within ±m exactly when it lies inside ±m.
    pub difference_ci90: Interval,
    /// The smallest margin m at which the data show equivalence:
    /// max(|lo|, |hi|) of the 90 % interval (any larger m is shown).
    pub equivalent_within: f64,
    /// The equivalence margin the study declared for the metric, and the
    /// two one-sided tests' p-value at it (`equivalence.rs`).
    pub margin: Option<f64>,
    pub tost_p: Option<f64>,
    /// Two-sided p-value of the difference of means (permutation with
    /// equal seed counts, else bootstrap).
    pub p: f64,
    /// Its Monte Carlo standard error (0 when every split was enumerated).
    pub p_mc_error: f64,
    pub p_exact: bool,
    /// `p` after Holm's adjustment across the study's declared comparisons
    /// of the metric (set by the family; absent for exploratory contrasts).
    pub p_holm: f64,
    /// Benjamini–Hochberg's q across the study's exploratory contrasts of
    /// the metric (set by the family; absent for declared comparisons).
    pub q_bh: f64,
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

/// A p-value as the report prints it: three decimals, and below 0.001 in
/// scientific notation (`1.0e-6`), so that a small p does not read as 0.
pub fn fmt_p(p: f64) -> String {
    if p >= 0.0005 || p == 0.0 {
        format!("{p:.3}")
    } else {
        format!("{p:.1e}")
    }
}

impl Comparison {
    /// The permutation p as the report prints it: `0.008` when every split
    /// was counted, `0.0520 ± 0.0002` (its Monte Carlo error) when sampled.
    pub fn p_shown(&self) -> String {
        if self.p_exact {
            fmt_p(self.p)
        } else if self.p >= 0.0005 {
            format!("{:.4} ± {:.4}", self.p, self.p_mc_error)
        } else {
            format!("{:.1e} ± {:.1e}", self.p, self.p_mc_error)
        }
    }
}

/// What a comparison needs to know of its metric: its direction, the
/// number of episodes its values are shares of where it is a count
/// (`permutation.rs`), and the declared equivalence margin, if any.
#[derive(Clone, Copy, Debug)]
pub struct Terms {
    pub higher_is_better: bool,
    pub episodes: Option<usize>,
    pub margin: Option<f64>,
}

/// Compares `x` with `y` (both non-empty). `seed` fixes the resampling.
pub fn compare(x: &[f64], y: &[f64], terms: Terms, seed: u64) -> Comparison {
    let sigma = pooled_sd(sd(x), sd(y));
    let spread = Difference::of(x, y, seed);
    let ci90 = spread.interval(0.10);
    // Equal seed counts: the permutation test, exact up to 200 000 splits;
    // unequal: the bootstrap test, which keeps its size where the smaller
    // sample spreads more (`bootstrap_test.rs`).
    let PermutationP { p, mc_error, exact, .. } = if x.len() == y.len() {
        permutation_p(x, y, terms.episodes, seed ^ 0x9E37_79B9)
    } else {
        bootstrap_p(x, y, BOOTSTRAP_RESAMPLES, seed ^ 0x9E37_79B9)
    };
    Comparison {
        difference: spread.d,
        difference_ci: spread.interval(0.05),
        difference_ci90: ci90,
        equivalent_within: ci90.lo.abs().max(ci90.hi.abs()),
        margin: terms.margin,
        tost_p: terms.margin.map(|m| spread.tost_p(m)),
        p,
        p_mc_error: mc_error,
        p_exact: exact,
        p_holm: f64::NAN,
        q_bh: f64::NAN,
        improvement: probability_of_improvement(x, y, terms.higher_is_better),
        improvement_ci: improvement_interval(x, y, terms.higher_is_better, seed ^ 0x7F4A_7C15),
        detectable: detectable_difference(sigma, x.len(), y.len()),
        seeds_for_005: seeds_needed(sigma, 0.05),
        seeds_for_010: seeds_needed(sigma, 0.10),
    }
}

/// Welch's standard error of mean(x) − mean(y).
fn welch_se(x: &[f64], y: &[f64]) -> f64 {
    (sd(x).powi(2) / x.len() as f64 + sd(y).powi(2) / y.len() as f64).sqrt()
}

/// The sampling distribution of mean(x) − mean(y), as
/// `interval::mean_interval` chooses it for one mean: Welch's t
/// (Welch–Satterthwaite degrees of freedom) while either side has fewer
/// than 10 seeds, else the studentized bootstrap with each sample
/// resampled on its own. Intervals at any level and the two one-sided
/// tests come from the same distribution, so they agree.
#[derive(Clone, Debug)]
pub struct Difference {
    d: f64,
    se: f64,
    pivot: Pivot,
}

#[derive(Clone, Debug)]
enum Pivot {
    /// Neither sample has spread: the difference is a point.
    None,
    Welch {
        df: f64,
    },
    /// Sorted t* = (d* − d)/se* over the resamples.
    Bootstrap(Vec<f64>),
}

impl Difference {
    /// The report's distribution: the pivot's, its standard error widened
    /// by `difference_width_factor` (so intervals and TOST widen alike).
    pub fn of(x: &[f64], y: &[f64], seed: u64) -> Difference {
        let mut d = Difference::pivot(x, y, seed);
        d.se *= difference_width_factor(x.len().min(y.len()));
        d
    }

    /// Welch's or the bootstrap's distribution, unwidened.
    pub fn pivot(x: &[f64], y: &[f64], seed: u64) -> Difference {
        let d = mean(x) - mean(y);
        let se = welch_se(x, y);
        if se == 0.0 || !se.is_finite() {
            return Difference { d, se, pivot: Pivot::None };
        }
        if x.len().min(y.len()) < BOOTSTRAP_FROM {
            let (vx, vy) = (sd(x).powi(2) / x.len() as f64, sd(y).powi(2) / y.len() as f64);
            let df = (vx + vy).powi(2)
                / (vx.powi(2) / (x.len() - 1).max(1) as f64 + vy.powi(2) / (y.len() - 1).max(1) as f64);
            return Difference { d, se, pivot: Pivot::Welch { df } };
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
        Difference { d, se, pivot: Pivot::Bootstrap(t) }
    }

    /// The two-sided 1 − `alpha` interval (α = 0.05 for the report's 95 %,
    /// 0.10 for TOST's 90 %); α/2 is exact in binary, so the quantiles are
    /// the ones the literal levels name.
    pub fn interval(&self, alpha: f64) -> Interval {
        let (lo_q, hi_q) = (alpha / 2.0, 1.0 - alpha / 2.0);
        let (d, se) = (self.d, self.se);
        match &self.pivot {
            Pivot::None => Interval { lo: d, hi: d },
            Pivot::Welch { df } => {
                let half = t_quantile(hi_q, *df) * se;
                Interval { lo: d - half, hi: d + half }
            }
            Pivot::Bootstrap(t) => Interval { lo: d - quantile(t, hi_q) * se, hi: d - quantile(t, lo_q) * se },
        }
    }

    /// The two one-sided tests of H₀: |δ| ≥ m (Schuirmann 1987): the
    /// larger of the p-values of δ ≤ −m and of δ ≥ m, each from the same
    /// pivot as the intervals. Below 0.05 exactly when (up to the bootstrap's
    /// discrete quantiles) the 90 % interval lies inside ±m.
    pub fn tost_p(&self, m: f64) -> f64 {
        let (d, se) = (self.d, self.se);
        let (upper, lower) = ((d + m) / se, (d - m) / se);
        match &self.pivot {
            Pivot::None => {
                if d.abs() < m {
                    0.0
                } else {
                    1.0
                }
            }
            Pivot::Welch { df } => {
                use statrs::distribution::{ContinuousCDF, StudentsT};
                let Ok(t) = StudentsT::new(0.0, 1.0, *df) else { return f64::NAN };
                (1.0 - t.cdf(upper)).max(t.cdf(lower))
            }
            Pivot::Bootstrap(t) => {
                let share = |f: &dyn Fn(f64) -> bool| t.iter().filter(|&&v| f(v)).count() as f64 / t.len() as f64;
                share(&|v| v >= upper).max(share(&|v| v <= lower))
            }
        }
    }
}

/// The factor κ(n) by which the report widens a difference's standard
/// error when the smaller side has n seeds, calibrated as a mean's is
/// (`interval::width_factor`) on main-3d-40's halves: each method against
/// sac, even seeds against even and odd against odd, the smallest factor
/// covering 95 % in every pair (`tests/comparisons_coverage.rs`).
pub fn difference_width_factor(n: usize) -> f64 {
    calibrated(&DIFFERENCE_WIDTH, n)
}

/// κ(n) of a difference at the seed counts it was calibrated at.
pub const DIFFERENCE_WIDTH: [(usize, f64); 4] = [(5, 1.0), (10, 1.11), (20, 1.09), (40, 1.06)];

/// The report's 95 % interval of mean(x) − mean(y) (`Difference`).
pub fn difference_interval(x: &[f64], y: &[f64], seed: u64) -> Interval {
    Difference::of(x, y, seed).interval(0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Welch by hand: {0, 1, 2} against {0, 0, 0, 0, 4}: variances of the
    /// means 1/3 and 3.2/5 = 0.64, se = √0.97333, df = 0.97333² /
    /// ((1/3)²/2 + 0.64²/4) = 5.9977; t(0.975, 5.9977) = 2.447134 (scipy).
    #[test]
    fn welch_interval_by_hand() {
        let i = difference_interval(&[0.0, 1.0, 2.0], &[0.0, 0.0, 0.0, 0.0, 4.0], 1);
        let half = 2.447_134 * 0.973_333f64.sqrt();
        assert!((i.lo - (0.2 - half)).abs() < 1e-3 && (i.hi - (0.2 + half)).abs() < 1e-3, "{i:?}");
    }

    /// TOST by hand on the same samples (scipy): the 90 % Welch interval
    /// d ± t(0.95, 5.9977)·se = [−1.717225, 2.117225], and at m = 3 the
    /// larger one-sided p, max(sf((d + m)/se), cdf((d − m)/se)) = 0.0148265;
    /// at the interval's own bound the binding test sits at 0.05 exactly.
    #[test]
    fn tost_by_hand() {
        let d = Difference::of(&[0.0, 1.0, 2.0], &[0.0, 0.0, 0.0, 0.0, 4.0], 1);
        let i = d.interval(0.10);
        assert!((i.lo + 1.717_225).abs() < 1e-5 && (i.hi - 2.117_225).abs() < 1e-5, "{i:?}");
        assert!((d.tost_p(3.0) - 0.014_826_54).abs() < 1e-6, "{}", d.tost_p(3.0));
        assert!((d.tost_p(i.hi) - 0.05).abs() < 1e-9);
        // The bootstrap pivot (10 seeds a side) agrees with its own interval:
        // inside ±m exactly when TOST rejects, up to one resample's share.
        let x: Vec<f64> = (0..10).map(|i| 0.5 + 0.03 * ((i * 7 % 10) as f64 - 4.5)).collect();
        let y: Vec<f64> = (0..10).map(|i| 0.48 + 0.04 * ((i * 3 % 10) as f64 - 4.5)).collect();
        let b = Difference::of(&x, &y, 5);
        let i = b.interval(0.10);
        let m = i.lo.abs().max(i.hi.abs());
        assert!(b.tost_p(m * 1.01) <= 0.05 && b.tost_p(m * 0.99) > 0.05 - 1.0 / 4000.0, "{}", b.tost_p(m));
    }

    #[test]
    fn comparison_fields_agree_with_their_parts() {
        let (x, y) = ([0.6, 0.7, 0.8, 0.5, 0.9], [0.4, 0.5, 0.6, 0.3, 0.7]);
        let c = compare(&x, &y, Terms { higher_is_better: true, episodes: None, margin: Some(0.5) }, 7);
        assert!((c.difference - 0.2).abs() < 1e-12);
        assert!(c.difference_ci.contains(0.2) && c.difference_ci.lo > -0.2 && c.difference_ci.hi < 0.6);
        assert!(c.improvement_ci.contains(c.improvement));
        // Both samples have sd √0.025: pooled the same.
        assert!((c.detectable - detectable_difference(0.025f64.sqrt(), 5, 5)).abs() < 1e-12);
        assert!(c.seeds_for_005.unwrap() > c.seeds_for_010.unwrap());
    }

    /// Equal seed counts take the permutation test, unequal ones the
    /// bootstrap test, each from the seed `compare` derives.
    #[test]
    fn the_test_follows_the_seed_counts() {
        let terms = Terms { higher_is_better: true, episodes: Some(50), margin: None };
        let (x, y) = ([0.6, 0.7, 0.8, 0.5, 0.9], [0.4, 0.5, 0.6, 0.3, 0.7]);
        let c = compare(&x, &y, terms, 7);
        assert!(c.p_exact && c.p == permutation_p(&x, &y, Some(50), 7 ^ 0x9E37_79B9).p);
        let c = compare(&x, &y[..3], terms, 7);
        let b = bootstrap_p(&x, &y[..3], BOOTSTRAP_RESAMPLES, 7 ^ 0x9E37_79B9);
        assert!(!c.p_exact && c.p == b.p && c.p_mc_error == b.mc_error);
    }

    /// From 10 seeds the report's difference is the pivot's with its
    /// standard error scaled by κ: intervals widen about d by exactly κ.
    #[test]
    fn the_difference_is_widened_by_its_factor() {
        let x: Vec<f64> = (0..12).map(|i| 0.5 + 0.03 * ((i * 7 % 12) as f64 - 5.5)).collect();
        let y: Vec<f64> = (0..10).map(|i| 0.45 + 0.05 * ((i * 3 % 10) as f64 - 4.5)).collect();
        let (of, pivot) = (Difference::of(&x, &y, 3), Difference::pivot(&x, &y, 3));
        let kappa = difference_width_factor(10);
        assert_eq!(kappa, 1.11);
        for alpha in [0.05, 0.10] {
            let (a, b) = (of.interval(alpha), pivot.interval(alpha).widened(of.d, kappa));
            assert!((a.lo - b.lo).abs() < 1e-12 && (a.hi - b.hi).abs() < 1e-12, "{a:?} {b:?}");
        }
    }
}
