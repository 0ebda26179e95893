//! The two-sided permutation test of a difference of means (Fisher's
//! randomisation test, studentized as Chung & Romano 2013 show it must be
//! when spreads differ): under the null hypothesis that the two methods'
//! per-seed values come from one distribution, every split of the pooled
//! values into groups of |x| and |y| was as likely as the one observed, and
//! p is the share of splits whose Welch t is at least as large in
//! magnitude; where only the means are equal and the spreads differ, the
//! studentized statistic holds the level far better than the plain
//! difference (`tests/comparisons_coverage.rs`, docs/statistics.md).
//!
//! Every split is enumerated when there are at most `EXACT_SPLITS` of them
//! (10 against 10: C(20, 10) = 184 756), so p is exact. Beyond,
//! `RANDOM_SPLITS` random splits give p = (1 + hits)/(1 + B), which keeps
//! the test valid (Phipson & Smyth 2010), with its Monte Carlo standard
//! error √(p(1 − p)/B) ≈ 0.0002 at p = 0.05. Where the values are counts
//! over a common number of episodes (a success rate of 50 test episodes),
//! the statistic is computed on the integer counts, so that no rounding
//! decides whether a split ties the observed one.

use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// Up to this many splits, all are enumerated.
pub const EXACT_SPLITS: u64 = 200_000;
/// Random splits beyond `EXACT_SPLITS`.
pub const RANDOM_SPLITS: u64 = 1_000_000;

/// A permutation p-value and how it was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PermutationP {
    pub p: f64,
    /// The Monte Carlo standard error of `p`; 0 when every split was enumerated.
    pub mc_error: f64,
    /// How many splits were counted.
    pub splits: u64,
    pub exact: bool,
}

/// C(n, k), saturating.
pub fn choose(n: u64, k: u64) -> u64 {
    (0..k).fold(1u64, |c, i| c.saturating_mul(n - i) / (i + 1))
}

/// The values as integers when every one is a count over `episodes`
/// (v·episodes within 1e-6 of a whole number).
fn counts(values: &[f64], episodes: Option<usize>) -> Option<Vec<f64>> {
    let n = episodes? as f64;
    values
        .iter()
        .map(|v| (v * n).round())
        .zip(values)
        .all(|(c, v)| (c - v * n).abs() < 1e-6)
        .then(|| values.iter().map(|v| (v * n).round()).collect())
}

/// The sums a split's statistic needs: Σx and Σx² of the first group.
#[derive(Clone, Copy)]
struct Split {
    sum: f64,
    squares: f64,
}

/// Welch's t² of a split as the fraction A²/D, up to a factor common to
/// every split: A = Σx·n_y − Σy·n_x (n_x·n_y times the difference of
/// means) and D = n_y²(n_y − 1)·B_x + n_x²(n_x − 1)·B_y with
/// B = n·Σv² − (Σv)² (n(n − 1) times the variance), so that
/// t² = A²(n_x − 1)(n_y − 1)/D. On integer counts both are integers.
struct Welch {
    nx: f64,
    ny: f64,
    total: f64,
    total_squares: f64,
}

impl Welch {
    fn fraction(&self, s: Split) -> (f64, f64) {
        let (nx, ny) = (self.nx, self.ny);
        let (sy, qy) = (self.total - s.sum, self.total_squares - s.squares);
        let a = s.sum * ny - sy * nx;
        let bx = nx * s.squares - s.sum * s.sum;
        let by = ny * qy - sy * sy;
        (a, ny * ny * (ny - 1.0) * bx + nx * nx * (nx - 1.0) * by)
    }
}

/// The two-sided permutation p-value of mean(x) − mean(y), studentized
/// (Chung & Romano 2013): the statistic is Welch's |t|, whose permutation
/// distribution comes close to the test's level when the two methods'
/// spreads and seed counts differ (at 10 against 7 seeds with sd 0.05
/// against 0.24 the plain difference of means rejected a true null 11 % of
/// the time in a numpy simulation, Welch's t 7.5 %,
/// `tests/comparisons_coverage.rs`; with equal seed counts the two order
/// the splits alike). With a single value on a side there is no
/// variance, and the statistic is the difference of means. `episodes`: the
/// number of episodes each value is a share of, where the metric is a count
/// (the statistic is then compared in exact integer arithmetic). `seed`
/// fixes the random splits.
pub fn permutation_p(x: &[f64], y: &[f64], episodes: Option<usize>, seed: u64) -> PermutationP {
    let (k, n) = (x.len(), x.len() + y.len());
    let integer = counts(x, episodes).zip(counts(y, episodes));
    let pooled: Vec<f64> = match &integer {
        Some((cx, cy)) => cx.iter().chain(cy).copied().collect(),
        None => x.iter().chain(y).copied().collect(),
    };
    let welch = Welch {
        nx: k as f64,
        ny: (n - k) as f64,
        total: pooled.iter().sum(),
        total_squares: pooled.iter().map(|v| v * v).sum(),
    };
    let studentized = k > 1 && n - k > 1;
    let split = |idx: &mut dyn Iterator<Item = f64>| {
        idx.fold(Split { sum: 0.0, squares: 0.0 }, |s, v| Split { sum: s.sum + v, squares: s.squares + v * v })
    };
    let observed = split(&mut pooled[..k].iter().copied());
    let (a_obs, d_obs) = welch.fraction(observed);
    let extreme = |s: Split| -> bool {
        let (a, d) = welch.fraction(s);
        if !studentized {
            return a.abs() >= a_obs.abs() * (1.0 - 1e-12);
        }
        // |t| ≥ |t_obs| ⇔ A²·D_obs ≥ A_obs²·D (D ≥ 0; D = 0 is an infinite t).
        // On counts A and D are whole numbers, exact in f64 below 2⁵³ (at
        // 50 episodes, up to several hundred seeds a side), and their
        // products exact in i128.
        const EXACT: f64 = 9.0e15;
        if integer.is_some() && a.abs().max(d).max(a_obs.abs()).max(d_obs) < EXACT {
            let (a, d, a_obs, d_obs) = (a as i128, d as i128, a_obs as i128, d_obs as i128);
            a * a * d_obs >= a_obs * a_obs * d
        } else {
            let (lhs, rhs) = (a * a * d_obs, a_obs * a_obs * d);
            lhs >= rhs - 1e-9 * rhs.abs().max(lhs.abs())
        }
    };
    let splits = choose(n as u64, k as u64);
    if splits <= EXACT_SPLITS {
        let mut hits = 0u64;
        let mut pick: Vec<usize> = (0..k).collect();
        loop {
            hits += u64::from(extreme(split(&mut pick.iter().map(|&i| pooled[i]))));
            // The next k-combination in lexicographic order.
            let Some(i) = (0..k).rev().find(|&i| pick[i] < n - k + i) else { break };
            pick[i] += 1;
            for j in i + 1..k {
                pick[j] = pick[j - 1] + 1;
            }
        }
        PermutationP { p: hits as f64 / splits as f64, mc_error: 0.0, splits, exact: true }
    } else {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut v = pooled.clone();
        let mut hits = 0u64;
        for _ in 0..RANDOM_SPLITS {
            // A random split: the first k after a partial Fisher–Yates shuffle.
            for i in 0..k {
                let j = rng.random_range(i..n);
                v.swap(i, j);
            }
            hits += u64::from(extreme(split(&mut v[..k].iter().copied())));
        }
        let p = (1 + hits) as f64 / (1 + RANDOM_SPLITS) as f64;
        PermutationP { p, mc_error: (p * (1.0 - p) / RANDOM_SPLITS as f64).sqrt(), splits: RANDOM_SPLITS, exact: false }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// {0, 1} against {2, 3}: the 6 splits of {0, 1, 2, 3} into pairs have
    /// |difference| 2 (twice: the observed split and its mirror), 1, 1, 0, 0.
    #[test]
    fn exact_permutation_p_by_hand() {
        let p = permutation_p(&[0.0, 1.0], &[2.0, 3.0], None, 1);
        assert!((p.p - 2.0 / 6.0).abs() < 1e-15 && p.exact && p.mc_error == 0.0 && p.splits == 6);
        // Identical samples: every split is at least as extreme as 0.
        assert_eq!(permutation_p(&[1.0, 1.0], &[1.0, 1.0], None, 1).p, 1.0);
        // 5 against 5, fully separated: 2 of the 252 splits.
        let p = permutation_p(&[0.0, 0.1, 0.2, 0.3, 0.4], &[1.0, 1.1, 1.2, 1.3, 1.4], None, 1);
        assert!((p.p - 2.0 / 252.0).abs() < 1e-15);
    }

    /// Welch's |t| of two samples the textbook way, for the brute forces.
    fn welch_t(x: &[f64], y: &[f64]) -> f64 {
        let m = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let var = |v: &[f64]| v.iter().map(|a| (a - m(v)).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        let se = (var(x) / x.len() as f64 + var(y) / y.len() as f64).sqrt();
        if se == 0.0 {
            return if m(x) == m(y) { 0.0 } else { f64::INFINITY };
        }
        ((m(x) - m(y)) / se).abs()
    }

    /// Every split of `pooled` into the first `k` and the rest, by bit masks.
    fn brute_force(pooled: &[f64], k: usize) -> f64 {
        let n = pooled.len();
        let observed = welch_t(&pooled[..k], &pooled[k..]);
        let (mut hits, mut count) = (0u64, 0u64);
        for mask in 0u32..(1 << n) {
            if mask.count_ones() as usize != k {
                continue;
            }
            let (a, b): (Vec<f64>, Vec<f64>) = {
                let (mut a, mut b) = (Vec::new(), Vec::new());
                for (i, v) in pooled.iter().enumerate() {
                    if mask >> i & 1 == 1 {
                        a.push(*v)
                    } else {
                        b.push(*v)
                    }
                }
                (a, b)
            };
            hits += u64::from(welch_t(&a, &b) >= observed * (1.0 - 1e-9));
            count += 1;
        }
        hits as f64 / count as f64
    }

    /// Shares of 50 episodes (5 against 4 seeds): the integer path and the
    /// float path agree with a brute force of Welch's t over the 126
    /// splits; values that are not counts of 7 episodes take the float path.
    #[test]
    fn counts_agree_with_a_brute_force() {
        let cx = [29.0, 31.0, 30.0, 12.0, 44.0];
        let cy = [30.0, 30.0, 27.0, 41.0];
        let share = |c: &[f64]| c.iter().map(|&c| c / 50.0).collect::<Vec<_>>();
        let (x, y) = (share(&cx), share(&cy));
        let pooled: Vec<f64> = cx.iter().chain(&cy).copied().collect();
        let want = brute_force(&pooled, 5);
        assert_eq!(permutation_p(&x, &y, Some(50), 1).p, want);
        assert_eq!(permutation_p(&x, &y, None, 1).p, want);
        assert_eq!(counts(&x, Some(7)), None);
        assert_eq!(counts(&x, Some(50)).unwrap()[0], 29.0);
    }

    /// Welch's t, not the difference of means, orders the splits: here the
    /// two disagree (23/35 splits by t, 21/35 by the difference; numpy and
    /// itertools), and the test follows the brute force of t.
    #[test]
    fn the_statistic_is_studentized() {
        let (x, y) = ([0.5, 0.52, 0.54, 0.56], [0.0, 0.3, 0.9]);
        let pooled: Vec<f64> = x.iter().chain(&y).copied().collect();
        let mut by_difference = 0;
        let observed = (x.iter().sum::<f64>() / 4.0 - y.iter().sum::<f64>() / 3.0).abs();
        for mask in 0u32..128 {
            if mask.count_ones() == 4 {
                let sa: f64 = (0..7).filter(|i| mask >> i & 1 == 1).map(|i| pooled[i]).sum();
                let sb: f64 = pooled.iter().sum::<f64>() - sa;
                by_difference += i32::from((sa / 4.0 - sb / 3.0).abs() >= observed - 1e-12);
            }
        }
        let p = permutation_p(&x, &y, None, 1).p;
        assert_eq!(p, brute_force(&pooled, 4));
        assert!((p - 23.0 / 35.0).abs() < 1e-15 && by_difference == 21, "{p} {by_difference}");
    }

    /// Above 200 000 splits the test samples 10⁶ of them; fully separated
    /// samples of 20 stay at the smallest p it can give, 1/(1 + 10⁶), and
    /// a sample against itself near 1.
    #[test]
    fn monte_carlo_permutation_p() {
        let x: Vec<f64> = (0..20).map(|i| i as f64).collect();
        let y: Vec<f64> = (0..20).map(|i| 100.0 + i as f64).collect();
        let p = permutation_p(&x, &y, None, 1);
        assert_eq!(p.p, 1.0 / 1_000_001.0);
        assert!(!p.exact && p.splits == RANDOM_SPLITS && (p.mc_error - (p.p * (1.0 - p.p) / 1e6).sqrt()).abs() < 1e-18);
        assert!(permutation_p(&x, &x, None, 1).p > 0.99);
    }

    /// 11 against 11 (C(22, 11) = 705 432 splits, sampled) agrees with the
    /// brute force over every split within four Monte Carlo errors.
    #[test]
    fn monte_carlo_agrees_with_enumeration() {
        let x: Vec<f64> = (0..11).map(|i| ((i * 37 % 11) as f64) / 10.0).collect();
        let y: Vec<f64> = (0..11).map(|i| ((i * 53 % 13) as f64) / 10.0 + 0.25).collect();
        let pooled: Vec<f64> = x.iter().chain(&y).copied().collect();
        assert_eq!(choose(22, 11), 705_432);
        let exact = brute_force(&pooled, 11);
        let p = permutation_p(&x, &y, None, 3);
        assert!((p.p - exact).abs() < 4.0 * p.mc_error, "{} vs {exact} ± {}", p.p, p.mc_error);
    }
}
