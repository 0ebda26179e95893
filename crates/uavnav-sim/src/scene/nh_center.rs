//! The 3D NH_center map: a suburban block like the centre of AirSim's
//! Neighborhood. A street grid every 40 m; in each block four lots with a
//! house (walls, an overhanging eave and a ridge, 6–10 m), yard trees and
//! fences, or a few apartment towers above the 20 m ceiling; street trees
//! (some tall poplars that reach the ceiling) and lamps along the sidewalks.
//! The middle of every street stays clear to fly along, and so does the band
//! beyond ±120 m where the goals lie (on the boundary of the ±128 m square).

use super::difficulty::Difficulty;
use super::{GoalSpec, Scene, Workspace};
use crate::geometry::{Cylinder, OrientedBox, Primitive, Sphere};
use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Street centre lines at multiples of this, from −120 to 120 m.
pub const STREET_SPACING: f64 = 40.0;
pub const STREETS: i32 = 3;
/// Half the street width, kerb to kerb including sidewalks.
pub const STREET_HALF: f64 = 6.0;
pub const GOAL_HALF: f64 = 128.0;
/// By difficulty (easy, medium, hard): the share of street trees that are
/// tall poplars (tops 18–23 m), the share of blocks built up with towers
/// instead of houses, and the chance of a street tree at each spot.
pub const TALL_TREE_SHARE: [f64; 3] = [0.10, 0.22, 0.45];
pub const TOWER_BLOCK_SHARE: [f64; 3] = [0.04, 0.12, 0.30];
pub const STREET_TREE_CHANCE: [f64; 3] = [0.6, 0.8, 0.95];

pub fn generate(seed: u64, difficulty: Difficulty) -> Scene {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x4E48_C3E7_0000_0002);
    let mut obstacles = Vec::new();
    let s = STREET_SPACING;
    let n = STREETS;
    // Blocks between consecutive streets.
    for bx in -n..n {
        for by in -n..n {
            let x0 = bx as f64 * s + STREET_HALF;
            let y0 = by as f64 * s + STREET_HALF;
            let side = s - 2.0 * STREET_HALF;
            if rng.random_bool(difficulty.pick(TOWER_BLOCK_SHARE)) {
                towers(&mut rng, DVec2::new(x0, y0), side, &mut obstacles);
            } else {
                let lot = side / 2.0;
                for (i, j) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                    let corner = DVec2::new(x0 + i as f64 * lot, y0 + j as f64 * lot);
                    house_lot(&mut rng, corner, lot, &mut obstacles);
                }
            }
        }
    }
    // Street furniture along both sidewalks of every street, but only on the
    // inner side of the outermost streets (the goal band stays clear).
    let limit = n as f64 * s;
    for k in -n..=n {
        let c = k as f64 * s;
        for side in [-1.0, 1.0] {
            if (k == n && side > 0.0) || (k == -n && side < 0.0) {
                continue;
            }
            for axis in [0, 1] {
                furniture_row(&mut rng, c, side, axis, limit, difficulty, &mut obstacles);
            }
        }
    }
    Scene {
        name: "nh-center".into(),
        workspace: Workspace { x: [-140.0, 140.0], y: [-140.0, 140.0], z: [0.5, 20.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::SquareBoundary { half: GOAL_HALF, altitude: 5.0 },
        obstacles,
        movers: Vec::new(),
    }
}

fn upright(c: DVec2, half: DVec2, z0: f64, z1: f64, yaw: f64) -> Primitive {
    Primitive::Box(OrientedBox::upright(c, half, z0, z1, yaw))
}

/// A house, perhaps a yard tree, and fences along two lot lines.
fn house_lot(rng: &mut Xoshiro256PlusPlus, corner: DVec2, lot: f64, out: &mut Vec<Primitive>) {
    let centre = corner + DVec2::splat(lot / 2.0);
    let half = DVec2::new(rng.random_range(3.0..4.5), rng.random_range(2.8..4.0));
    let yaw = if rng.random_bool(0.5) { 0.0 } else { std::f64::consts::FRAC_PI_2 };
    let jitter = DVec2::new(rng.random_range(-0.8..0.8), rng.random_range(-0.8..0.8));
    let c = centre + jitter;
    let eave = rng.random_range(4.0..6.5);
    let top = rng.random_range(6.0_f64.max(eave + 1.5)..10.0);
    out.push(upright(c, half, 0.0, eave, yaw));
    // Eave: the roof's overhanging lower part.
    out.push(upright(c, half + DVec2::splat(0.4), eave, eave + 0.6 * (top - eave).min(1.2), yaw));
    // Ridge: a narrower block up to the roof top.
    out.push(upright(c, DVec2::new(half.x * 0.9, half.y * 0.45), eave, top, yaw));
    if rng.random_bool(0.5) {
        let t = corner + DVec2::new(rng.random_range(1.5..3.0), rng.random_range(1.5..3.0));
        let (trunk, canopy) = (rng.random_range(2.5..4.0), rng.random_range(1.5..2.5));
        tree(rng, t, trunk, canopy, out);
    }
    // Fences on the lot's back and one side (1.2–1.8 m, 10 cm thick).
    let h = rng.random_range(1.2..1.8);
    out.push(upright(corner + DVec2::new(lot / 2.0, 0.2), DVec2::new(lot / 2.0 - 0.3, 0.05), 0.0, h, 0.0));
    out.push(upright(corner + DVec2::new(0.2, lot / 2.0), DVec2::new(0.05, lot / 2.0 - 0.3), 0.0, h, 0.0));
}

/// One or two apartment towers filling a block, 21–32 m: above the ceiling.
fn towers(rng: &mut Xoshiro256PlusPlus, corner: DVec2, side: f64, out: &mut Vec<Primitive>) {
    if rng.random_bool(0.5) {
        let c = corner + DVec2::splat(side / 2.0);
        let half = DVec2::new(rng.random_range(6.0..9.0), rng.random_range(6.0..9.0));
        out.push(upright(c, half, 0.0, rng.random_range(21.0..32.0), 0.0));
    } else {
        for k in [0.25, 0.75] {
            let c = corner + DVec2::new(side * k, side / 2.0);
            let half = DVec2::new(rng.random_range(3.5..4.5), rng.random_range(7.0..10.0));
            out.push(upright(c, half, 0.0, rng.random_range(21.0..32.0), 0.0));
        }
    }
}

/// A trunk with a canopy ball on top. Poplars get a tall, narrow canopy made
/// of a cylinder capped by a ball.
fn tree(rng: &mut Xoshiro256PlusPlus, at: DVec2, trunk: f64, canopy: f64, out: &mut Vec<Primitive>) {
    out.push(Primitive::Cylinder(Cylinder {
        center: at,
        radius: rng.random_range(0.2..0.35),
        z_min: 0.0,
        z_max: trunk + 0.5,
    }));
    out.push(Primitive::Sphere(Sphere { center: DVec3::new(at.x, at.y, trunk + canopy * 0.8), radius: canopy }));
}

fn poplar(rng: &mut Xoshiro256PlusPlus, at: DVec2, out: &mut Vec<Primitive>) {
    let top = rng.random_range(18.0..23.0);
    let r = rng.random_range(1.5..2.2);
    out.push(Primitive::Cylinder(Cylinder { center: at, radius: 0.3, z_min: 0.0, z_max: 4.0 }));
    out.push(Primitive::Cylinder(Cylinder { center: at, radius: r, z_min: 3.5, z_max: top - r }));
    out.push(Primitive::Sphere(Sphere { center: DVec3::new(at.x, at.y, top - r), radius: r }));
}

/// Trees (in the front yards, 7 m from the centre line) and lamps (on the
/// sidewalk, 5.5 m) along one side of one street.
fn furniture_row(
    rng: &mut Xoshiro256PlusPlus,
    c: f64,
    side: f64,
    axis: usize,
    limit: f64,
    difficulty: Difficulty,
    out: &mut Vec<Primitive>,
) {
    let place = |along: f64, offset: f64| -> DVec2 {
        if axis == 0 {
            DVec2::new(along, c + side * offset)
        } else {
            DVec2::new(c + side * offset, along)
        }
    };
    // Nothing inside a crossing: keep intersections open.
    let in_crossing = |along: f64| {
        let m = along.rem_euclid(STREET_SPACING);
        !(STREET_HALF + 1.5..=STREET_SPACING - STREET_HALF - 1.5).contains(&m)
    };
    let mut along = -limit + STREET_HALF + 3.0;
    while along < limit - STREET_HALF - 3.0 {
        if !in_crossing(along) && rng.random_bool(difficulty.pick(STREET_TREE_CHANCE)) {
            let at = place(along + rng.random_range(-1.0..1.0), 7.5);
            if rng.random_bool(difficulty.pick(TALL_TREE_SHARE)) {
                poplar(rng, at, out);
            } else {
                let (trunk, canopy) = (rng.random_range(3.0..5.0), rng.random_range(2.0..3.0));
                tree(rng, at, trunk, canopy, out);
            }
        }
        along += 12.0;
    }
    let mut along = -limit + STREET_HALF + 9.0;
    while along < limit - STREET_HALF {
        if !in_crossing(along) {
            let at = place(along, 5.5);
            out.push(Primitive::Cylinder(Cylinder { center: at, radius: 0.12, z_min: 0.0, z_max: 6.0 }));
            out.push(Primitive::Sphere(Sphere { center: DVec3::new(at.x, at.y, 6.2), radius: 0.4 }));
        }
        along += 24.0;
    }
}
