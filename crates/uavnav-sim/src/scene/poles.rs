//! Thin obstacles (issue 36): `map.poles` vertical poles added to a
//! generated nh-center map — sign posts, masts and cables' supports of
//! radius 0.05–0.15 m, from the ground to 8–15 m, so that they stand
//! across the flight altitude (5 m, the goals') — placed in the streets,
//! where the map is otherwise clear to fly. Drawn from the map seed on a
//! stream of their own, so the rest of the map is nh-center's exactly,
//! and none within `START_CLEARANCE` of the start or in the goal band.
//!
//! Such a pole is what heleidsn's users lose when the depth image is
//! downsampled (their issue 17): at 10 m a 0.1 m pole is 0.6° wide, less
//! than the camera's 1° between rays (`tests/thin_obstacles.rs` measures
//! which observations keep it, to what distance).

use super::nh_center::{STREETS, STREET_HALF, STREET_SPACING};
use super::Scene;
use crate::geometry::{Cylinder, Primitive};
use glam::DVec2;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The pole radii, m.
pub const RADIUS: [f64; 2] = [0.05, 0.15];
/// The poles' tops, m (the ground is their foot).
pub const HEIGHT: [f64; 2] = [8.0, 15.0];
/// No pole this close to the start, horizontally, m.
pub const START_CLEARANCE: f64 = 6.0;
/// The most poles a map may have.
pub const MAX_POLES: usize = 5000;

/// Adds `n` poles to an nh-center map drawn from `seed`.
pub fn nh_center(scene: &mut Scene, seed: u64, n: usize) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x9013_5E5E_0000_0004);
    let reach = STREETS as f64 * STREET_SPACING;
    let start = scene.start.truncate();
    let mut placed = 0;
    while placed < n {
        // A street (its centre line at a multiple of the spacing, along x or
        // y), a point along it and across it, within the kerbs.
        let line = rng.random_range(-STREETS..=STREETS) as f64 * STREET_SPACING;
        let along = rng.random_range(-reach..reach);
        let across = line + rng.random_range(-(STREET_HALF - 0.5)..(STREET_HALF - 0.5));
        let at = if rng.random_bool(0.5) { DVec2::new(along, across) } else { DVec2::new(across, along) };
        let radius = rng.random_range(RADIUS[0]..RADIUS[1]);
        let top = rng.random_range(HEIGHT[0]..HEIGHT[1]);
        if at.distance(start) < START_CLEARANCE {
            continue;
        }
        scene.obstacles.push(Primitive::Cylinder(Cylinder { center: at, radius, z_min: 0.0, z_max: top }));
        placed += 1;
    }
}
