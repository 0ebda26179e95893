//! Fits the band form of the depth errors to the pixel model
//! (`imperfection::depth`, `BAND_TIES`): for each candidate number of ties,
//! the mean and spread of the change the noise makes to a band risk over
//! 2 000 free views of each built-in map, beside the pixel model's, and the
//! Kolmogorov–Smirnov distance between the two laws.
//!
//! `cargo run --release -p uavnav-sim --example fit_band_noise`

use uavnav_sim::imperfection::band_fit::{free_views, ks_distance, risk_changes};
use uavnav_sim::imperfection::depth::DepthNoise;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::{ScenarioConfig, World};

fn mean_sd(x: &[f64]) -> (f64, f64) {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    (m, (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt())
}

fn main() {
    let cam = DepthCamera::default();
    let settings = [(0.05, 0.02), (0.02, 0.005), (0.1, 0.04)];
    let ties = [1, 2, 4, 6, 8, 12, 16, 24, 32, 48, 64];
    let mut worst = vec![0.0f64; ties.len()];
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let world = World::new(cfg.scene(cfg.map.seed).unwrap());
        let views = free_views(&world, 2000, 1);
        for (a, b) in settings {
            let noise = DepthNoise { a, b, ..Default::default() };
            let pixel = risk_changes(&world, &cam, &noise, &views, None, 2);
            let (pm, ps) = mean_sd(&pixel);
            println!("{name}, sigma = {a} + {b} d: pixel model change in risk mean {pm:+.4} sd {ps:.4}");
            for (i, &k) in ties.iter().enumerate() {
                let band = risk_changes(&world, &cam, &noise, &views, Some(k), 3);
                let (bm, bs) = mean_sd(&band);
                let ks = ks_distance(&pixel, &band);
                worst[i] = worst[i].max(ks);
                println!("  ties {k:>2}: mean {bm:+.4} sd {bs:.4}  KS {ks:.3}");
            }
        }
    }
    let best = (0..ties.len()).min_by(|&i, &j| worst[i].total_cmp(&worst[j])).unwrap();
    println!("largest KS distance over maps and settings, by ties:");
    for (k, w) in ties.iter().zip(&worst) {
        println!("  {k:>2}: {w:.3}");
    }
    println!("best: {} ties (largest KS {:.3})", ties[best], worst[best]);
}
