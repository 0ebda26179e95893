//! Do the report's 95 % intervals hold their level on populations like
//! ours? Per-seed success rates are drawn from a Beta with mean 0.3, 0.6 or
//! 0.9 and sd 0.05 or 0.15; each seed is scored on 50 Bernoulli test
//! episodes; n = 5, 10 and 30 seeds. Each cell is many simulated studies
//! from a fixed seed: 40 000 at 5 seeds, where the interval is Student's t
//! and cheap, so that the coverage's own standard error (0.001) is small
//! beside the distance of the true value from the band (t covers 0.933 at
//! mean 0.9 and sd 0.05); 2 000 where it is the bootstrap (0.005).

use rand::{RngExt, SeedableRng};
use rand_distr::{Bernoulli, Beta, Distribution};
use uavnav_study::interval::{mean_interval, percentile_interval, pivot_interval, Interval};

/// Simulated studies per cell at 5 seeds and at more.
const STUDIES_AT_5: usize = 40_000;
const STUDIES: usize = 2000;
const EPISODES: usize = 50;

/// A study's per-seed success rates: p ~ Beta(a, b) per seed, or 0 with
/// probability `collapse` (a run that never learns), then 50 episodes.
fn study(rng: &mut impl rand::Rng, beta: &Beta<f64>, collapse: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| {
            let p = if rng.random_bool(collapse) { 0.0 } else { beta.sample(rng) };
            let episode = Bernoulli::new(p).expect("p in [0, 1]");
            (0..EPISODES).filter(|_| episode.sample(rng)).count() as f64 / EPISODES as f64
        })
        .collect()
}

/// Shares of simulated studies whose interval (each of `methods`) holds `truth`.
fn coverage(mean: f64, sd: f64, collapse: f64, n: usize, methods: &[fn(&[f64]) -> Interval]) -> Vec<f64> {
    // Beta with this mean and sd: a + b = mean(1 − mean)/sd² − 1.
    let s = mean * (1.0 - mean) / (sd * sd) - 1.0;
    let beta = Beta::new(mean * s, (1.0 - mean) * s).expect("valid Beta");
    let truth = (1.0 - collapse) * mean;
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64((mean * 1e3 + sd * 1e5) as u64 + n as u64);
    let mut hits = vec![0usize; methods.len()];
    let studies = if n == 5 { STUDIES_AT_5 } else { STUDIES };
    for _ in 0..studies {
        let x = study(&mut rng, &beta, collapse, n);
        for (h, f) in hits.iter_mut().zip(methods) {
            *h += usize::from(f(&x).contains(truth));
        }
    }
    hits.iter().map(|&h| h as f64 / studies as f64).collect()
}

/// The report's pivot (Student's t at 5 seeds, the studentized bootstrap
/// at 10 and 30) holds 95 % within [0.93, 0.97] in every cell but one,
/// where the percentile bootstrap (the report's old interval) falls short
/// at n = 5. The exception: mean 0.9 and sd 0.15 (a Beta(2.7, 0.3), rates
/// crowding against 1 with a long lower tail) at n = 5, where 38 % of
/// samples of five contain no seed below 0.8 (P = 0.18 per seed) and no
/// interval built from the sample can know the tail is there: it is
/// printed and only required to beat the percentile interval. The
/// report's interval widens the pivot by the factor calibrated on
/// nh-center's seeds (`interval::width_factor`), so on these smooth
/// populations it is conservative (asserted within [0.93, 0.9995]; the
/// exception cell only above the pivot).
#[test]
fn intervals_hold_their_level_on_populations_like_ours() {
    let mut table = String::new();
    for mean in [0.3, 0.6, 0.9] {
        for sd in [0.05, 0.15] {
            for n in [5, 10, 30] {
                let c = coverage(mean, sd, 0.0, n, &[pivot_interval, mean_interval, percentile_interval]);
                table += &format!("mean {mean} sd {sd} n {n}: pivot {:.3}, report (widened) {:.3}", c[0], c[1]);
                if n == 5 {
                    table += &format!(", percentile {:.3}", c[2]);
                    assert!(c[2] < 0.9, "the percentile bootstrap at n = 5 covers {}: {table}", c[2]);
                }
                table += "\n";
                if mean == 0.9 && sd == 0.15 && n == 5 {
                    assert!(c[1] > c[0] && c[0] > c[2], "{table}");
                } else {
                    assert!((0.93..=0.97).contains(&c[0]), "coverage {} outside [0.93, 0.97]\n{table}", c[0]);
                    assert!((0.93..=0.9995).contains(&c[1]), "the report's interval covers {}\n{table}", c[1]);
                }
            }
        }
    }
    println!("{table}");
}

/// A seed collapses to 0 with probability 0.2 (as td3's seed 3 did on
/// nh-center), the rest Beta(mean 0.6, sd 0.15): the kind of population
/// the report's width factor is for. Held as regression bounds (the
/// simulation is seeded, so a change to an interval's method moves these
/// numbers and must be seen). Measured (2 000 studies per cell): report
/// 0.973 / 0.971 / 0.994 (0.909 / 0.945 / 0.966 before the factor),
/// percentile 0.803 / 0.899 / 0.941 at n = 5 / 10 / 30.
#[test]
fn coverage_when_a_seed_may_collapse() {
    let measured = [(5, 0.973, 0.803), (10, 0.971, 0.899), (30, 0.994, 0.941)];
    for (n, report, percentile) in measured {
        let c = coverage(0.6, 0.15, 0.2, n, &[mean_interval, percentile_interval]);
        println!("collapse 0.2, n {n}: report {:.3}, percentile {:.3}", c[0], c[1]);
        assert!((c[0] - report).abs() <= 0.0015, "n {n}: the report's interval now covers {:.4}, was {report}", c[0]);
        assert!(
            (c[1] - percentile).abs() <= 0.0015,
            "n {n}: the percentile interval now covers {:.4}, was {percentile}",
            c[1]
        );
    }
}
