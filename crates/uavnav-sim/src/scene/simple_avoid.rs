//! The 2D SimpleAvoid map: flat ground, start at (0, 0, 5 m) facing +x, the
//! goal 50 m away at a random bearing, and tall obstacles (cylinders, boxes,
//! walls) scattered over the annulus between, so that every bearing has to be
//! flown around something with good probability. Workspace ±60 m.

use super::difficulty::Difficulty;
use super::{GoalSpec, Scene, Workspace};
use crate::geometry::{Cylinder, OrientedBox, Primitive};
use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::PI;

pub const GOAL_RADIUS: f64 = 50.0;
/// Obstacles lie entirely within this annulus around the start.
pub const INNER: f64 = 7.0;
pub const OUTER: f64 = 44.0;
/// How many obstacles a map has, by difficulty (easy, medium, hard): at
/// most, since a crowded annulus may not fit them all with the gap kept.
pub const COUNT: [usize; 3] = [15, 30, 45];
/// Free space kept between the bounding circles of two obstacles: wide
/// enough to fly through with the 1 m crash distance on both sides.
pub const MIN_GAP: f64 = 4.0;

pub fn generate(seed: u64, difficulty: Difficulty) -> Scene {
    let count = difficulty.pick(COUNT);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x5151_A701_D000_0001);
    let mut placed: Vec<(DVec2, f64)> = Vec::new();
    let mut obstacles = Vec::new();
    let mut attempts = 0;
    while obstacles.len() < count && attempts < 20_000 {
        attempts += 1;
        let height = rng.random_range(10.0..20.0);
        let yaw = rng.random_range(0.0..PI);
        let kind = rng.random_range(0..10);
        let (prim, bound) = if kind < 4 {
            let r = rng.random_range(1.0..2.5);
            (Primitive::Cylinder(Cylinder { center: DVec2::ZERO, radius: r, z_min: 0.0, z_max: height }), r)
        } else if kind < 8 {
            let h = DVec2::new(rng.random_range(1.0..3.0), rng.random_range(1.0..3.0));
            (Primitive::Box(OrientedBox::upright(DVec2::ZERO, h, 0.0, height, yaw)), h.length())
        } else {
            let h = DVec2::new(rng.random_range(3.0..6.0), 0.3);
            (Primitive::Box(OrientedBox::upright(DVec2::ZERO, h, 0.0, height, yaw)), h.length())
        };
        // Uniform over the annulus area.
        let (lo, hi) = (INNER + bound, OUTER - bound);
        let r = rng.random_range(lo * lo..hi * hi).sqrt();
        let b = rng.random_range(-PI..PI);
        let c = DVec2::new(r * b.cos(), r * b.sin());
        if placed.iter().any(|(p, q)| (*p - c).length() < q + bound + MIN_GAP) {
            continue;
        }
        placed.push((c, bound));
        obstacles.push(moved(prim, c));
    }
    Scene {
        name: "simple-avoid".into(),
        workspace: Workspace { x: [-60.0, 60.0], y: [-60.0, 60.0], z: [0.0, 25.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::Ring { radius: GOAL_RADIUS, altitude: 5.0 },
        obstacles,
        movers: Vec::new(),
    }
}

/// The primitive with its footprint centred at `c`.
pub(crate) fn moved(p: Primitive, c: DVec2) -> Primitive {
    match p {
        Primitive::Box(mut b) => {
            b.center.x = c.x;
            b.center.y = c.y;
            Primitive::Box(b)
        }
        Primitive::Cylinder(mut cy) => {
            cy.center = c;
            Primitive::Cylinder(cy)
        }
        Primitive::Sphere(mut s) => {
            s.center.x = c.x;
            s.center.y = c.y;
            Primitive::Sphere(s)
        }
    }
}
