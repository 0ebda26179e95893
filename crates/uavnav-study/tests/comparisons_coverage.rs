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
use uavnav_study::compare::{compare, difference_interval, Terms};
use uavnav_study::improvement::improvement_interval;
use uavnav_study::interval::{mean_interval, Interval};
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

/// The permutation test's size at α = 0.05: equal means, unequal spreads
/// and sizes. Within [0.04, 0.06] wherever the seed counts are equal (every
/// study's declared comparisons, unless runs are missing) and where the
/// larger group has the larger spread; where the smaller group has the
/// larger one (10 seeds of sd 0.05 against 7 of sd 0.24) the studentized
/// statistic rejects 0.075 of the time (the plain difference of means
/// 0.114 in a numpy simulation of the same cell), which is held as a
/// regression bound and said in `docs/statistics.md`.
#[test]
fn the_permutation_test_keeps_its_size() {
    let mut table = String::new();
    let cells = [
        (5, 0.15, 5, 0.15, None),
        (10, 0.15, 10, 0.15, None),
        (10, 0.05, 10, 0.24, None),
        (10, 0.24, 7, 0.05, None),
        (10, 0.05, 7, 0.24, Some(0.075)),
    ];
    for (nx, sx, ny, sy, known) in cells {
        let (bx, by) = (beta(0.5, sx), beta(0.5, sy));
        let mut r = rng((nx * 100 + ny) as u64);
        let terms = Terms { higher_is_better: true, episodes: Some(EPISODES), margin: None };
        let mut rejected = 0;
        for k in 0..STUDIES {
            let (x, y) = (sample(&mut r, &bx, nx), sample(&mut r, &by, ny));
            rejected += usize::from(compare(&x, &y, terms, k as u64).p <= 0.05);
        }
        let size = rejected as f64 / STUDIES as f64;
        table += &format!("size: {nx} seeds sd {sx} against {ny} seeds sd {sy}: {size:.3}\n");
        match known {
            None => assert!((0.04..=0.06).contains(&size), "{table}"),
            Some(was) => assert!((size - was).abs() <= 0.0015, "now {size:.4}, was {was}\n{table}"),
        }
    }
    println!("{table}");
}

/// main-3d-40's published per-seed success rates as the population: n seeds
/// drawn with replacement from sac's 40 (and from the proposed method's for
/// the difference), whose means are the truth. The difference holds its
/// level (0.942 at 10 seeds, 0.936 at 20), and so does P(improvement)'s
/// BCa interval (0.973, 0.965: conservative); one method's mean does not
/// (0.919 and 0.912): sac's 40 seeds include a collapse to 0 and two below
/// 0.25 that most samples miss, so a mean interval over 10 or 20 seeds of
/// nh-center is optimistic. Held as regression bounds until the interval's
/// method changes.
#[test]
fn intervals_on_a_population_resampled_from_main_3d_40() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results/main-3d-40/report.json");
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let of = |m: &str| -> Vec<f64> {
        let methods = report["metrics"][0]["methods"].as_array().unwrap();
        let s = methods.iter().find(|x| x["method"] == m).unwrap();
        s["per_seed"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect()
    };
    let (sac, proposed) = (of("sac"), of("dpca-arf-per-sac"));
    let draw = |r: &mut rand_xoshiro::Xoshiro256PlusPlus, from: &[f64], n: usize| -> Vec<f64> {
        (0..n).map(|_| from[r.random_range(0..from.len())]).collect()
    };
    let mut table = String::new();
    for n in [10, 20] {
        let mut r = rng(40 + n as u64);
        let one = covers((0..STUDIES).map(|_| (mean_interval(&draw(&mut r, &sac, n)), mean(&sac))));
        let two = covers((0..STUDIES).map(|k| {
            let (x, y) = (draw(&mut r, &proposed, n), draw(&mut r, &sac, n));
            (difference_interval(&x, &y, k as u64), mean(&proposed) - mean(&sac))
        }));
        let truth = uavnav_study::stats::probability_of_improvement(&proposed, &sac, true);
        let three = covers((0..STUDIES).map(|k| {
            let (x, y) = (draw(&mut r, &proposed, n), draw(&mut r, &sac, n));
            (improvement_interval(&x, &y, true, k as u64), truth)
        }));
        table +=
            &format!("main-3d-40 resampled, n {n}: mean {one:.3}, difference {two:.3}, P(improvement) {three:.3}\n");
        assert!(three >= 0.93, "{table}");
        let (was_one, was_two) = if n == 10 { (0.919, 0.942) } else { (0.912, 0.936) };
        assert!((one - was_one).abs() <= 0.0015 && (two - was_two).abs() <= 0.0015, "{table}");
        assert!(two >= 0.93, "{table}");
    }
    println!("{table}");
}
