//! Do the comparisons' intervals hold their level, and does the
//! permutation test keep its size, on populations like ours? Per-seed
//! success rates from a Beta of a given mean and sd, each seed scored on 50
//! Bernoulli test episodes; and a population resampled from main-3d-40's
//! published per-seed values, collapsed seeds and all. Cells with at most
//! 20 seeds run here (`cargo test -p uavnav-study --test
//! comparisons_coverage -- --nocapture` prints the table); each is 2 000
//! simulated studies from a fixed seed (a coverage's standard error is
//! 0.005).

use rand::{Rng, RngExt, SeedableRng};
use rand_distr::{Bernoulli, Beta, Distribution, Normal};
use uavnav_study::bootstrap_test::bootstrap_p;
use uavnav_study::compare::{
    compare, difference_interval, difference_width_factor, Difference, Terms, DIFFERENCE_WIDTH,
};
use uavnav_study::improvement::improvement_interval;
use uavnav_study::interval::{mean_interval, pivot_interval, width_factor, Interval, MEAN_WIDTH};
use uavnav_study::permutation::permutation_p;
use uavnav_study::stats::mean;

const STUDIES: usize = 2000;
const EPISODES: usize = 50;

/// A seed's share of 50 episodes at success probability p.
fn scored(rng: &mut impl Rng, p: f64) -> f64 {
    let episode = Bernoulli::new(p.clamp(0.0, 1.0)).expect("p in [0, 1]");
    (0..EPISODES).filter(|_| episode.sample(rng)).count() as f64 / EPISODES as f64
}

/// Beta with this mean and sd: a + b = mean(1 − mean)/sd² − 1.
fn beta(mean: f64, sd: f64) -> Beta<f64> {
    let s = mean * (1.0 - mean) / (sd * sd) - 1.0;
    Beta::new(mean * s, (1.0 - mean) * s).expect("valid Beta")
}

fn sample(rng: &mut impl Rng, b: &Beta<f64>, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| {
            let p = b.sample(rng);
            scored(rng, p)
        })
        .collect()
}

fn rng(seed: u64) -> rand_xoshiro::Xoshiro256PlusPlus {
    rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed)
}

/// The share of studies whose interval holds `truth`.
fn covers(studies: impl Iterator<Item = (Interval, f64)>) -> f64 {
    let (mut hits, mut n) = (0, 0);
    for (i, truth) in studies {
        hits += usize::from(i.contains(truth));
        n += 1;
    }
    hits as f64 / n as f64
}

#[test]
fn the_difference_interval_holds_its_level() {
    let mut table = String::new();
    let mut worst: f64 = 1.0;
    for (mx, sx, my, sy) in [(0.6, 0.15, 0.5, 0.15), (0.5, 0.05, 0.5, 0.24), (0.3, 0.15, 0.6, 0.05)] {
        for n in [5, 10, 20] {
            let (bx, by) = (beta(mx, sx), beta(my, sy));
            let mut r = rng((n * 1000) as u64 + (mx * 100.0) as u64);
            let c = covers((0..STUDIES).map(|k| {
                let (x, y) = (sample(&mut r, &bx, n), sample(&mut r, &by, n));
                (difference_interval(&x, &y, k as u64), mx - my)
            }));
            table += &format!("difference: {mx} (sd {sx}) − {my} (sd {sy}), n {n}: {c:.3}\n");
            worst = worst.min(c);
        }
    }
    println!("{table}");
    assert!(worst >= 0.93, "{table}");
}

/// The paired change under a condition: each seed's nominal p and its p
/// under the condition, p' = p − 0.2 + N(0, 0.1) cut to [0, 1], both scored
/// on 50 episodes; the truth is E[p' − p], by 10⁶ draws.
#[test]
fn the_paired_change_interval_holds_its_level() {
    let b = beta(0.6, 0.15);
    let noise = Normal::new(0.0, 0.1).expect("sd > 0");
    let pair = |r: &mut rand_xoshiro::Xoshiro256PlusPlus| {
        let p: f64 = b.sample(r);
        (p, (p - 0.2 + noise.sample(r)).clamp(0.0, 1.0))
    };
    let mut r = rng(11);
    let truth = (0..1_000_000).map(|_| pair(&mut r)).map(|(p, q)| q - p).sum::<f64>() / 1e6;
    let mut table = String::new();
    let mut worst: f64 = 1.0;
    for n in [5, 10, 20] {
        let mut r = rng(n as u64);
        let c = covers((0..STUDIES).map(|_| {
            let d: Vec<f64> = (0..n)
                .map(|_| {
                    let (p, q) = pair(&mut r);
                    let after = scored(&mut r, q);
                    after - scored(&mut r, p)
                })
                .collect();
            (mean_interval(&d), truth)
        }));
        table += &format!("paired change, n {n}: {c:.3}\n");
        worst = worst.min(c);
    }
    println!("{table}");
    assert!(worst >= 0.93, "{table}");
}

/// P(improvement) with the report's BCa interval; the truth,
/// P(X > Y) + ½ P(X = Y) for one seed of each, by 10⁶ draws.
#[test]
fn the_improvement_interval_coverage() {
    let (bx, by) = (beta(0.6, 0.15), beta(0.5, 0.15));
    let mut r = rng(5);
    let truth = (0..1_000_000)
        .map(|_| {
            let (p, q) = (bx.sample(&mut r), by.sample(&mut r));
            let (a, b) = (scored(&mut r, p), scored(&mut r, q));
            if a > b {
                1.0
            } else if a == b {
                0.5
            } else {
                0.0
            }
        })
        .sum::<f64>()
        / 1e6;
    let mut table = format!("P(improvement) truth {truth:.4}\n");
    // The report's BCa interval; rliable's percentile bootstrap covered
    // 0.889 / 0.927 / 0.941 here (the interval it replaced).
    let mut cells = Vec::new();
    for n in [5, 10, 20] {
        let mut r = rng(100 + n as u64);
        let c = covers((0..STUDIES).map(|k| {
            let (x, y) = (sample(&mut r, &bx, n), sample(&mut r, &by, n));
            (improvement_interval(&x, &y, true, k as u64), truth)
        }));
        table += &format!("P(improvement), n {n}: {c:.3}\n");
        cells.push(c);
    }
    assert!(cells.iter().all(|c| (0.93..=0.97).contains(c)), "{table}");
    assert!((truth - 0.6656).abs() < 0.001, "{truth}");
    println!("{table}");
}

/// The size at α = 0.05 of the report's test: equal means, unequal
/// spreads and sizes. With equal seed counts it is the studentized
/// permutation test (`compare` is called); with unequal ones the bootstrap
/// test (called with 20 000 resamples instead of the report's 10⁶, which
/// moves p by its Monte Carlo error and the size not at all). Where the
/// smaller group has the larger spread (10 seeds of sd 0.05 against 7 of
/// sd 0.24) the studentized permutation rejects 0.075 of the time (the
/// plain difference of means 0.114 in a numpy simulation), which is why
/// unequal counts take the bootstrap; printed beside it.
#[test]
fn the_test_keeps_its_size() {
    let mut table = String::new();
    let cells =
        [(5, 0.15, 5, 0.15), (10, 0.15, 10, 0.15), (10, 0.05, 10, 0.24), (10, 0.24, 7, 0.05), (10, 0.05, 7, 0.24)];
    for (nx, sx, ny, sy) in cells {
        let (bx, by) = (beta(0.5, sx), beta(0.5, sy));
        let mut r = rng((nx * 100 + ny) as u64);
        let terms = Terms { higher_is_better: true, episodes: Some(EPISODES), margin: None };
        let (mut rejected, mut by_permutation) = (0, 0);
        for k in 0..STUDIES {
            let (x, y) = (sample(&mut r, &bx, nx), sample(&mut r, &by, ny));
            let p = if nx == ny { compare(&x, &y, terms, k as u64).p } else { bootstrap_p(&x, &y, 20_000, k as u64).p };
            rejected += usize::from(p <= 0.05);
            if nx != ny {
                by_permutation += usize::from(permutation_p(&x, &y, Some(EPISODES), k as u64).p <= 0.05);
            }
        }
        let size = rejected as f64 / STUDIES as f64;
        table += &format!("size: {nx} seeds sd {sx} against {ny} seeds sd {sy}: {size:.3}");
        if nx != ny {
            table += &format!(" (the permutation test's: {:.3})", by_permutation as f64 / STUDIES as f64);
        }
        table += "\n";
        assert!((0.04..=0.06).contains(&size), "{table}");
    }
    println!("{table}");
}

/// main-3d-40's published per-seed success rates of `method`, in seed order.
fn main_3d_40(method: &str) -> Vec<f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results/main-3d-40/report.json");
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let methods = report["metrics"][0]["methods"].as_array().unwrap();
    let s = methods.iter().find(|x| x["method"] == method).unwrap();
    s["per_seed"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect()
}

/// The methods that learn on nh-center (ddpg's seeds mostly never do).
const LEARNING: [&str; 4] = ["sac", "td3", "am-sac", "dpca-arf-per-sac"];

fn draw(r: &mut impl Rng, from: &[f64], n: usize) -> Vec<f64> {
    (0..n).map(|_| from[r.random_range(0..from.len())]).collect()
}

/// The smallest width factor, in steps of 0.01 from 1, at which an
/// interval covers its truth 95 % of the time over 2 000 studies from
/// `seed`: `study` draws one and returns its unwidened interval, the centre
/// it widens about, and the truth. `None` if 2 is not enough.
fn needed_width(
    seed: u64,
    mut study: impl FnMut(&mut rand_xoshiro::Xoshiro256PlusPlus, u64) -> (Interval, f64, f64),
) -> Option<f64> {
    let kappas: Vec<f64> = (0..=100).map(|k| 1.0 + 0.01 * k as f64).collect();
    let mut hits = vec![0usize; kappas.len()];
    let mut r = rng(seed);
    for k in 0..STUDIES {
        let (i, centre, truth) = study(&mut r, k as u64);
        for (h, &kappa) in hits.iter_mut().zip(&kappas) {
            *h += usize::from(i.widened(centre, kappa).contains(truth));
        }
    }
    hits.iter().position(|&h| h as f64 / STUDIES as f64 >= 0.95).map(|i| kappas[i])
}

/// A method's even (`half` 0) or odd seeds of main-3d-40.
fn half_of(method: &str, half: usize) -> Vec<f64> {
    main_3d_40(method).into_iter().skip(half).step_by(2).collect()
}

/// κ(n) recomputed as `interval::width_factor` and
/// `compare::difference_width_factor` say they were: on the even and the
/// odd seeds of each method that learns (for a difference, of each method
/// against sac's same half), the smallest factor that covers 95 %, the
/// largest over halves and methods. Each half alone would choose
/// differently, and what one half chooses does not always hold on the
/// other (printed); hence both.
#[test]
fn the_width_factors_are_calibrated_on_main_3d_40s_halves() {
    calibrate(|n| n <= 20);
}

/// The same at 40 seeds (another minute): `cargo test --release -p
/// uavnav-study --test comparisons_coverage -- --ignored --nocapture`.
#[test]
#[ignore]
fn the_width_factors_at_40_seeds() {
    calibrate(|n| n > 20);
}

fn calibrate(which: fn(usize) -> bool) {
    let (mut table, mut found) = (String::new(), Vec::new());
    let calibrated = MEAN_WIDTH.into_iter().zip(DIFFERENCE_WIDTH).filter(|((n, _), _)| which(*n));
    for ((n, kappa), (_, kappa_d)) in calibrated {
        let (mut worst, mut worst_d): (f64, f64) = (1.0, 1.0);
        for half in 0..2 {
            let sac = half_of("sac", half);
            for m in LEARNING {
                let pop = half_of(m, half);
                let seed = 1000 + 10 * n as u64 + half as u64;
                let need = needed_width(seed, |r, _| {
                    let x = draw(r, &pop, n);
                    (pivot_interval(&x), mean(&x), mean(&pop))
                })
                .expect("a factor within 2");
                table += &format!("n {n}, {} seeds of {m}: mean {need:.2}", ["even", "odd"][half]);
                worst = worst.max(need);
                if m != "sac" {
                    let need_d = needed_width(seed + 5, |r, k| {
                        let (x, y) = (draw(r, &pop, n), draw(r, &sac, n));
                        (Difference::pivot(&x, &y, k).interval(0.05), mean(&x) - mean(&y), mean(&pop) - mean(&sac))
                    })
                    .expect("a factor within 2");
                    table += &format!(", difference from sac {need_d:.2}");
                    worst_d = worst_d.max(need_d);
                }
                table += "\n";
            }
        }
        found.push((n, worst, kappa, worst_d, kappa_d));
    }
    println!("{table}");
    for (n, worst, kappa, worst_d, kappa_d) in found {
        assert!((worst - kappa).abs() < 1e-9, "a mean's κ({n}) is {worst:.2}, the code says {kappa}\n{table}");
        assert!(
            (worst_d - kappa_d).abs() < 1e-9,
            "a difference's κ({n}) is {worst_d:.2}, the code says {kappa_d}\n{table}"
        );
        assert_eq!((width_factor(n), difference_width_factor(n)), (kappa, kappa_d));
    }
}

/// main-3d-40's published per-seed success rates as the population: n seeds
/// drawn with replacement from each method's 40 (the difference: from the
/// method's and from sac's), whose means are the truth. The report's mean
/// interval (widened by κ) holds 0.93 for the four methods that learn;
/// ddpg's (26 of 40 seeds at 0, most of the rest below 0.5) is printed:
/// at 10 seeds a sample of it often holds no seed that learned. The
/// difference holds its level without a factor for every method against
/// sac (a bound of 0.92: one Monte Carlo standard error below 0.93), and
/// P(improvement)'s BCa interval too (0.973, 0.965: conservative).
#[test]
fn intervals_on_a_population_resampled_from_main_3d_40() {
    let (sac, proposed) = (main_3d_40("sac"), main_3d_40("dpca-arf-per-sac"));
    let mut table = String::new();
    for n in [10, 20] {
        let mut r = rng(40 + n as u64);
        for m in ["ddpg", "sac", "td3", "am-sac", "dpca-arf-per-sac"] {
            let pop = main_3d_40(m);
            let one = covers((0..STUDIES).map(|_| (mean_interval(&draw(&mut r, &pop, n)), mean(&pop))));
            table += &format!("main-3d-40 resampled, n {n}: {m}'s mean {one:.3}");
            if m != "sac" {
                let two = covers((0..STUDIES).map(|k| {
                    let (x, y) = (draw(&mut r, &pop, n), draw(&mut r, &sac, n));
                    (difference_interval(&x, &y, k as u64), mean(&pop) - mean(&sac))
                }));
                table += &format!(", its difference from sac {two:.3}");
                assert!(two >= 0.92, "{table}");
            }
            table += "\n";
            if m != "ddpg" {
                assert!(one >= 0.93, "{table}");
            }
        }
        let truth = uavnav_study::stats::probability_of_improvement(&proposed, &sac, true);
        let three = covers((0..STUDIES).map(|k| {
            let (x, y) = (draw(&mut r, &proposed, n), draw(&mut r, &sac, n));
            (improvement_interval(&x, &y, true, k as u64), truth)
        }));
        table += &format!("main-3d-40 resampled, n {n}: P(improvement) {three:.3}\n");
        assert!(three >= 0.93, "{table}");
    }
    println!("{table}");
}
