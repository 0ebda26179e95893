//! Statistics over seeds: the mean and sample standard deviation, the
//! interquartile mean and the probability of improvement as the rliable
//! library defines them (Agarwal et al., 2021; the latter is the
//! Mann–Whitney U statistic scaled to [0, 1]), and Student's t quantiles.
//! Intervals are in `interval.rs`, comparisons in `compare.rs`.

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

/// The sample standard deviation (n − 1 in the denominator); 0 for one value.
pub fn sd(x: &[f64]) -> f64 {
    if x.len() < 2 {
        return 0.0;
    }
    let m = mean(x);
    (x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (x.len() - 1) as f64).sqrt()
}

/// The `p` quantile of Student's t with `df` degrees of freedom (`statrs`).
pub fn t_quantile(p: f64, df: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    match StudentsT::new(0.0, 1.0, df) {
        Ok(t) => t.inverse_cdf(p),
        Err(_) => f64::NAN,
    }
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
    fn sd_and_t_quantiles_by_hand() {
        // {1, 2, 3, 4}: mean 2.5, squared deviations 5, /3.
        assert!((sd(&[1.0, 2.0, 3.0, 4.0]) - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(sd(&[3.0]), 0.0);
        // Tables: t(0.975, 4) = 2.776445, t(0.975, 1) = 12.706205, t(0.8, 8) = 0.888889.
        for (p, df, want) in [(0.975, 4.0, 2.776_445), (0.975, 1.0, 12.706_205), (0.8, 8.0, 0.888_889)] {
            assert!((t_quantile(p, df) - want).abs() < 1e-5, "t({p}, {df})");
        }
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
