//! How the band form of the depth errors (`depth.rs`) is fitted to and
//! checked against the pixel model: the change the errors make to each
//! band risk, sampled over many free poses of a map under each model, and
//! the distance between the two samples' laws. Used by
//! `examples/fit_band_noise.rs` (which chooses `BAND_TIES`) and by the test
//! that bounds the approximation.

use super::depth::DepthNoise;
use crate::sensor::DepthCamera;
use crate::world::{Scratch, View, World};
use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// `n` free views of `world` (at least 0.5 m from every surface), over
/// 80 % of the workspace, 1–15 m up, at any heading.
pub fn free_views(world: &World, n: usize, seed: u64) -> Vec<View> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let w = world.scene.workspace;
    let mut views = Vec::with_capacity(n);
    while views.len() < n {
        let pos = DVec3::new(
            rng.random_range(w.x[0] * 0.8..w.x[1] * 0.8),
            rng.random_range(w.y[0] * 0.8..w.y[1] * 0.8),
            rng.random_range(1.0..15.0),
        );
        if world.clearance_exact(pos, 0.0) >= 0.5 {
            let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            views.push(View { pos, yaw, t: 0.0 });
        }
    }
    views
}

/// The change `noise` makes to every band risk of every view: per pixel
/// (`ties = None`, the pixel model) or in the band form with `ties` draws.
pub fn risk_changes(
    world: &World,
    cam: &DepthCamera,
    noise: &DepthNoise,
    views: &[View],
    ties: Option<usize>,
    seed: u64,
) -> Vec<f64> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut scratch = Scratch::default();
    let (mut clean, mut noisy) = (vec![0.0; cam.bands], vec![0.0; cam.bands]);
    let mut image = vec![0.0; cam.width * cam.height];
    let mut out = Vec::with_capacity(views.len() * cam.bands);
    for v in views {
        match ties {
            None => {
                world.depth_image(cam, *v, &mut scratch, &mut image);
                cam.band_risks_of_image(&image, &mut clean);
                noise.corrupt(&mut image, cam.range, &mut rng);
                cam.band_risks_of_image(&image, &mut noisy);
            }
            Some(k) => {
                world.band_risks(cam, *v, &mut scratch, &mut clean);
                let mut depths: Vec<f64> = clean.iter().map(|p| cam.range * (1.0 - p)).collect();
                noise.corrupt_minima_with(&mut depths, cam, k, &mut rng);
                noisy.iter_mut().zip(&depths).for_each(|(p, d)| *p = 1.0 - d.min(cam.range) / cam.range);
            }
        }
        out.extend(noisy.iter().zip(&clean).map(|(n, c)| n - c));
    }
    out
}

/// The two-sample Kolmogorov–Smirnov distance: the largest gap between
/// the empirical distribution functions of `a` and `b`.
pub fn ks_distance(a: &[f64], b: &[f64]) -> f64 {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    let (mut i, mut j, mut best) = (0, 0, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        best = best.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    best
}
