//! Statistics over seeds, as the rliable library defines them (Agarwal et
//! al., 2021): mean with a 95% bootstrap confidence interval, the
//! interquartile mean, and the probability of improvement (the Mann–Whitney
//! U statistic scaled to [0, 1]).
//!
//! With one task per study the stratified bootstrap is a bootstrap over the
//! seeds of each method. For up to 6 seeds every one of the n^n resamples is
//! enumerated, so the interval is the exact bootstrap interval, not a Monte
//! Carlo estimate of it.

/// Mean of the values.
pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Interquartile mean: drop ⌊n/4⌋ values from each end of the sorted values
/// (scipy's `trim_mean(x, 0.25)`, which rliable uses), average the rest.
pub fn iqm(x: &[f64]) -> f64 {
    let mut v = x.to_vec();
    v.sort_by(f64::total_cmp);
    let cut = v.len() / 4;
    mean(&v[cut..v.len() - cut])
}

/// The 95% percentile-bootstrap interval of the mean: the 2.5% and 97.5%
/// quantiles (smallest value whose cumulative share reaches the level) of the
/// means of all resamples with replacement. Exact for n ≤ 6; above, 20 000
/// resamples from a fixed generator.
pub fn bootstrap_ci(x: &[f64]) -> (f64, f64) {
    let n = x.len();
    assert!(n > 0, "no values");
    let mut means: Vec<f64> = if n <= 6 {
        let total = n.pow(n as u32);
        (0..total)
            .map(|mut code| {
                let mut s = 0.0;
                for _ in 0..n {
                    s += x[code % n];
                    code /= n;
                }
                s / n as f64
            })
            .collect()
    } else {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        (0..20_000).map(|_| (0..n).map(|_| x[next()]).sum::<f64>() / n as f64).collect()
    };
    means.sort_by(f64::total_cmp);
    let q = |level: f64| {
        let k = ((level * means.len() as f64).ceil() as usize).clamp(1, means.len());
        means[k - 1]
    };
    (q(0.025), q(0.975))
}

/// P(X > Y) + ½ P(X = Y) for independent draws from the two samples: the
/// probability that a run of X beats a run of Y (`higher_is_better`), or
/// with the comparison reversed for metrics where lower is better.
pub fn probability_of_improvement(x: &[f64], y: &[f64], higher_is_better: bool) -> f64 {
    let mut s = 0.0;
    for &a in x {
        for &b in y {
            let (a, b) = if higher_is_better { (a, b) } else { (b, a) };
            s += if a > b {
                1.0
            } else if a == b {
                0.5
            } else {
                0.0
            };
        }
    }
    s / (x.len() * y.len()) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iqm_by_hand() {
        // n = 5: drop one from each end -> mean of 2, 3, 4.
        assert_eq!(iqm(&[100.0, 2.0, 4.0, 1.0, 3.0]), 3.0);
        // n = 8: drop two from each end -> mean of 3, 4, 5, 6.
        assert_eq!(iqm(&[8.0, 1.0, 7.0, 2.0, 6.0, 3.0, 5.0, 4.0]), 4.5);
        // n = 3: nothing dropped.
        assert_eq!(iqm(&[1.0, 2.0, 6.0]), 3.0);
    }

    #[test]
    fn bootstrap_by_hand() {
        // {0, 1}: resample means 0 (1/4), 1/2 (1/2), 1 (1/4).
        assert_eq!(bootstrap_ci(&[0.0, 1.0]), (0.0, 1.0));
        // {0, 0, 1}: the mean is k/3 with k ~ Binomial(3, 1/3):
        // P(0) = 8/27 ≥ 2.5%; P(k ≤ 2) = 26/27 < 97.5%, so the upper end is 1.
        assert_eq!(bootstrap_ci(&[0.0, 0.0, 1.0]), (0.0, 1.0));
        // {0, 0, 0, 0, 1}: P(mean = 0) = (4/5)^5 = 0.328; P(k ≤ 2) = 0.942,
        // P(k ≤ 3) = 0.993 -> upper end 3/5.
        let (lo, hi) = bootstrap_ci(&[0.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.6).abs() < 1e-12, "{hi}");
        // All equal: a single point.
        assert_eq!(bootstrap_ci(&[0.9, 0.9, 0.9]), (0.9, 0.9));
        // Monte Carlo branch (n = 10) brackets the mean and stays in range.
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let (lo, hi) = bootstrap_ci(&x);
        assert!(lo < 4.5 && hi > 4.5 && lo >= 0.0 && hi <= 9.0);
    }

    #[test]
    fn probability_of_improvement_textbook() {
        // X = {1, 2, 3}, Y = {2, 4}: of 6 pairs X wins (3, 2), ties (2, 2): (1 + 0.5)/6.
        assert_eq!(probability_of_improvement(&[1.0, 2.0, 3.0], &[2.0, 4.0], true), 0.25);
        // Lower is better (collision rate): the comparison flips.
        assert_eq!(probability_of_improvement(&[1.0, 2.0, 3.0], &[2.0, 4.0], false), 0.75);
        // It is U / (n m): U for X above is 1.5 (Mann–Whitney, ties counted half).
        assert_eq!(probability_of_improvement(&[0.5], &[0.5], true), 0.5);
    }
}
