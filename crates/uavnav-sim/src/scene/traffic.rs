//! The moving obstacles of the dynamic scenarios (`simple-avoid-dynamic`,
//! `nh-center-dynamic`): `map.movers` of them added to a generated map,
//! drawn from the map seed on a stream of their own, so that the fixed
//! obstacles are the static scenario's exactly.
//!
//! - nh-center: walkers on the sidewalks (1.8 m, 1.0–1.8 m/s), cars and
//!   vans in the lanes (5–12 m/s), both shuttling along a stretch of a
//!   street, and birds circling at 3–15 m (4–9 m/s). Street movers stay on
//!   the street, clear of the houses; birds may cross solids.
//! - simple-avoid: moving columns (as tall as the fixed ones, 1–4 m/s)
//!   shuttling within the obstacle annulus, and birds circling at about
//!   the flight altitude (3–7 m/s).
//!
//! Every path keeps clear of the start, so no episode begins in a crash.

use super::nh_center::{STREETS, STREET_SPACING};
use super::simple_avoid::{INNER, OUTER};
use super::Scene;
use crate::geometry::{Cylinder, Mover, OrientedBox, Path, Primitive, Sphere};
use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::PI;

/// The closest a bird's circle comes to the start, m (3D).
const START_CLEARANCE: f64 = 5.0;

fn stream(seed: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x7A5F_F1C0_0000_0003)
}

/// A bird: a ball circling at `speed` m/s, either way round.
fn bird(rng: &mut Xoshiro256PlusPlus, center: DVec2, radius: f64, z: f64, speed: (f64, f64)) -> Mover {
    let at = center + DVec2::from_angle(rng.random_range(-PI..PI)) * radius;
    let speed = rng.random_range(speed.0..speed.1) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    let phase = rng.random_range(0.0..60.0);
    Mover {
        shape: Primitive::Sphere(Sphere { center: at.extend(z), radius: rng.random_range(0.3..0.5) }),
        path: Path::Orbit { center, speed, phase },
    }
}

/// How far the circle of `radius` about `center` at height `z` comes to `start`.
fn circle_distance(start: DVec3, center: DVec2, radius: f64, z: f64) -> f64 {
    ((start.truncate() - center).length() - radius).hypot(start.z - z)
}

/// A shuttle of `shape` over `length` m along `dir`, starting anywhere on it.
fn shuttle(rng: &mut Xoshiro256PlusPlus, shape: Primitive, dir: DVec2, length: f64, speed: f64) -> Mover {
    let phase = rng.random_range(0.0..2.0 * length / speed);
    Mover { shape, path: Path::Shuttle { displacement: (dir * length).extend(0.0), speed, phase } }
}

/// Adds `count` movers to an nh-center map.
pub fn nh_center(scene: &mut Scene, seed: u64, count: usize) {
    let mut rng = stream(seed);
    let limit = STREETS as f64 * STREET_SPACING - 10.0;
    for i in 0..count {
        match i % 5 {
            // Two birds in five.
            0 | 3 => loop {
                let center = DVec2::new(rng.random_range(-limit..limit), rng.random_range(-limit..limit));
                let (radius, z) = (rng.random_range(8.0..30.0), rng.random_range(3.0..15.0));
                if circle_distance(scene.start, center, radius, z) >= START_CLEARANCE {
                    scene.movers.push(bird(&mut rng, center, radius, z, (4.0, 9.0)));
                    break;
                }
            },
            // Walkers on a sidewalk, cars and vans in a lane, of a random street.
            k => {
                let street = rng.random_range(-STREETS..=STREETS) as f64 * STREET_SPACING;
                let along_x = rng.random_bool(0.5);
                let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                let walker = k == 1 || (k == 4 && rng.random_bool(0.5));
                let (offset, length, speed) = if walker {
                    (4.0, rng.random_range(20.0..60.0), rng.random_range(1.0..1.8))
                } else {
                    (2.5, rng.random_range(60.0..200.0), rng.random_range(5.0..12.0))
                };
                let from = rng.random_range(-limit..limit - length);
                let (dir, at) = if along_x {
                    (DVec2::X, DVec2::new(from, street + side * offset))
                } else {
                    (DVec2::Y, DVec2::new(street + side * offset, from))
                };
                let shape = if walker {
                    Primitive::Cylinder(Cylinder { center: at, radius: 0.3, z_min: 0.0, z_max: 1.8 })
                } else {
                    let height = if rng.random_bool(0.7) { 1.5 } else { 2.4 };
                    let yaw = if along_x { 0.0 } else { PI / 2.0 };
                    Primitive::Box(OrientedBox::upright(at, DVec2::new(2.3, 0.9), 0.0, height, yaw))
                };
                scene.movers.push(shuttle(&mut rng, shape, dir, length, speed));
            }
        }
    }
}

/// Adds `count` movers to a simple-avoid map.
pub fn simple_avoid(scene: &mut Scene, seed: u64, count: usize) {
    let mut rng = stream(seed);
    let start = scene.start.truncate();
    for i in 0..count {
        if i % 10 < 3 {
            // Three birds in ten, circling within the annulus.
            let radius = rng.random_range(5.0..15.0);
            let r = rng.random_range(INNER + radius..OUTER);
            let center = start + DVec2::from_angle(rng.random_range(-PI..PI)) * r;
            let z = scene.start.z + rng.random_range(-1.0..1.0);
            scene.movers.push(bird(&mut rng, center, radius, z, (3.0, 7.0)));
            continue;
        }
        // A column shuttling along a chord that stays in the annulus.
        let radius = rng.random_range(0.5..1.2);
        let height = rng.random_range(10.0..20.0);
        loop {
            let from = start + DVec2::from_angle(rng.random_range(-PI..PI)) * rng.random_range(INNER..OUTER);
            let dir = DVec2::from_angle(rng.random_range(-PI..PI));
            let length = rng.random_range(10.0..30.0);
            let to = from + dir * length;
            // The segment's closest point to the start.
            let s = ((start - from).dot(dir)).clamp(0.0, length);
            let nearest = (from + dir * s - start).length();
            if nearest >= INNER + radius && (to - start).length() <= OUTER {
                let shape = Primitive::Cylinder(Cylinder { center: from, radius, z_min: 0.0, z_max: height });
                let speed = rng.random_range(1.0..4.0);
                scene.movers.push(shuttle(&mut rng, shape, dir, length, speed));
                break;
            }
        }
    }
}
