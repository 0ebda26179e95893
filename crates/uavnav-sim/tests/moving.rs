//! Moving obstacles (issue 16): paths, the continuous crash test against a
//! brute-force sampling of the period and by hand, the dynamic scenarios'
//! maps, scene files with movers, and exact continuation after a restore.

use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::sync::Arc;
use uavnav_sim::env::{Env, Outcome};
use uavnav_sim::geometry::query::signed_distance;
use uavnav_sim::geometry::sweep::{closest_approach, Flight, CHORD_TOLERANCE};
use uavnav_sim::geometry::{Cylinder, Mover, OrientedBox, Path, Primitive, Sphere};
use uavnav_sim::scene::file;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::{ScenarioConfig, World};

mod common;
use common::open_scene;

fn random_mover(rng: &mut Xoshiro256PlusPlus) -> Mover {
    let at = DVec3::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0), rng.random_range(0.0..6.0));
    let shape = match rng.random_range(0..3) {
        0 => Primitive::Sphere(Sphere { center: at, radius: rng.random_range(0.2..1.5) }),
        1 => Primitive::Cylinder(Cylinder {
            center: at.truncate(),
            radius: rng.random_range(0.2..1.5),
            z_min: at.z - 1.0,
            z_max: at.z + rng.random_range(0.5..4.0),
        }),
        _ => Primitive::Box(OrientedBox {
            center: at,
            half_extents: DVec3::new(
                rng.random_range(0.1..2.5),
                rng.random_range(0.1..1.0),
                rng.random_range(0.2..1.5),
            ),
            yaw: rng.random_range(-3.0..3.0),
        }),
    };
    let speed: f64 = rng.random_range(-40.0..40.0);
    let path = if rng.random_bool(0.5) {
        // Short legs, so that turns fall inside the period.
        let d = DVec3::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0), rng.random_range(-0.5..0.5));
        Path::Shuttle { displacement: d, speed: speed.abs(), phase: rng.random_range(0.0..10.0) }
    } else {
        let center = at.truncate() + DVec2::new(rng.random_range(0.5..10.0), rng.random_range(-3.0..3.0));
        Path::Orbit { center, speed, phase: rng.random_range(0.0..10.0) }
    };
    Mover { shape, path }
}

/// The reference: the signed distance at 200 001 instants of the period.
fn sampled_minimum(m: &Mover, f: &Flight) -> f64 {
    const N: usize = 200_000;
    (0..=N)
        .map(|i| {
            let s = i as f64 / N as f64;
            signed_distance(f.p0 + (f.p1 - f.p0) * s, &m.at(f.t0 + s * f.dt))
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn closest_approach_matches_dense_sampling() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(16);
    let mut turns = Vec::new();
    let mut near = 0;
    for case in 0..300 {
        let m = random_mover(&mut rng);
        // From near the solid's position at the period's start.
        let t0 = rng.random_range(0.0..60.0);
        let b = m.at(t0).aabb();
        let reach = (b.max - b.min) * 0.5 + DVec3::splat(2.0);
        let offset = DVec3::new(
            rng.random_range(-reach.x..reach.x),
            rng.random_range(-reach.y..reach.y),
            rng.random_range(-reach.z..reach.z),
        );
        let p0 = (b.min + b.max) * 0.5 + offset;
        let step = DVec3::new(rng.random_range(-0.6..0.6), rng.random_range(-0.6..0.6), rng.random_range(-0.2..0.2));
        let f = Flight { p0, p1: p0 + step, t0, dt: rng.random_range(0.05..0.15) };
        let cutoff = 1.0;
        let got = closest_approach(&m, &f, cutoff, &mut turns);
        let want = sampled_minimum(&m, &f);
        // The sampling misses the true minimum by at most half a sample's
        // relative travel (< 6 m per period / 200 000); chords add at most
        // CHORD_TOLERANCE.
        // Shuttles are searched exactly: never above the sampled minimum.
        let chords = if matches!(m.path, Path::Orbit { .. }) { CHORD_TOLERANCE } else { 0.0 };
        let slack = 3e-5 + chords;
        if want < cutoff {
            near += 1;
            assert!(
                got <= want + chords + 1e-9 && got >= want - slack,
                "case {case}: swept {got} sampled {want} {m:?} {f:?}"
            );
        } else {
            assert!(got >= cutoff - slack || (got - want).abs() <= slack, "case {case}: {got} vs {want}");
        }
    }
    assert!(near > 60, "too few close passes to test the search: {near}");
}

#[test]
fn a_fast_ball_passing_between_samples_by_hand() {
    // A ball of radius 0.5 at 30 m/s from x = -1.5 to 1.5 in 0.1 s, 0.8 m
    // to the side of a hovering UAV: at the period's ends it is
    // sqrt(1.5² + 0.8²) - 0.5 = 1.2 m away, at mid-period 0.3 m.
    let m = Mover {
        shape: Primitive::Sphere(Sphere { center: DVec3::new(-1.5, 0.8, 5.0), radius: 0.5 }),
        path: Path::Shuttle { displacement: DVec3::new(3.0, 0.0, 0.0), speed: 30.0, phase: 0.0 },
    };
    let p = DVec3::new(0.0, 0.0, 5.0);
    let f = Flight { p0: p, p1: p, t0: 0.0, dt: 0.1 };
    let ends = [0.0, 0.1].map(|t| signed_distance(p, &m.at(t)));
    for e in ends {
        assert!((e - (1.5f64.hypot(0.8) - 0.5)).abs() < 1e-12, "{e}");
    }
    let d = closest_approach(&m, &f, 1.0, &mut Vec::new());
    assert!((d - 0.3).abs() < 1e-9, "{d}");
}

/// A van through the start at 50 m/s: 1.8 m clear of the hovering UAV at
/// both ends of the first period, straight through it in between.
fn van_scene() -> uavnav_sim::scene::Scene {
    let mut scene = open_scene(DVec3::new(40.0, 0.0, 5.0), vec![]);
    scene.movers.push(Mover {
        shape: Primitive::Box(OrientedBox::upright(DVec2::new(-3.0, 0.0), DVec2::new(0.2, 1.0), 0.0, 6.0, 0.0)),
        path: Path::Shuttle { displacement: DVec3::new(6.0, 0.0, 0.0), speed: 50.0, phase: 0.0 },
    });
    scene
}

#[test]
fn a_vehicle_cannot_pass_through_the_uav_between_two_samples() {
    let scene = van_scene();
    let world = World::new(scene);
    let start = world.scene.start;
    assert!((world.clearance_exact(start, 0.0) - 2.8).abs() < 1e-12);
    assert!((world.clearance_exact(start, 0.1) - 1.8).abs() < 1e-12, "{}", world.clearance_exact(start, 0.1));
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let mut env = UavEnv::with_world(&cfg, Arc::new(world)).unwrap();
    env.reset(Some(0));
    // Hover: v_xy = 0 (a = -1), v_z = 0, ω = 0.
    let s = env.step(&[-1.0, 0.0, 0.0]).unwrap();
    assert_eq!(s.outcome, Outcome::Collision);
    assert!((env.time() - 0.1).abs() < 1e-15);
}

#[test]
fn dynamic_scenarios_keep_the_static_map_and_a_clear_start() {
    for (name, base) in [("simple-avoid-dynamic", "simple-avoid"), ("nh-center-dynamic", "nh-center")] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let base = ScenarioConfig::builtin(base).unwrap();
        assert_eq!(cfg.map.movers, 20);
        for seed in [1, 2, 3, 77] {
            let scene = cfg.scene(seed).unwrap();
            assert_eq!(scene.obstacles, base.scene(seed).unwrap().obstacles, "{name} seed {seed}");
            assert_eq!(scene.movers.len(), 20);
            assert_eq!(scene, cfg.scene(seed).unwrap(), "deterministic");
            let world = World::new(scene);
            // No mover comes within the crash distance of the start for a
            // minute of episode time.
            for k in 0..1200 {
                let t = k as f64 * 0.05;
                let c = world.clearance_exact(world.scene.start, t);
                assert!(c > cfg.task.crash_distance, "{name} seed {seed}: start {c} m clear at t = {t}");
            }
        }
        assert_ne!(cfg.scene(1).unwrap().movers, cfg.scene(2).unwrap().movers);
    }
}

#[test]
fn nh_center_street_movers_stay_clear_of_the_fixed_obstacles() {
    let cfg = ScenarioConfig::builtin("nh-center-dynamic").unwrap();
    let world = World::new(cfg.scene(1).unwrap());
    for m in world.scene.movers.iter().filter(|m| matches!(m.path, Path::Shuttle { .. })) {
        for k in 0..400 {
            let t = k as f64 * 0.25;
            let solid = m.at(t);
            // The centre line of the mover's footprint, at mid-height.
            let a = solid.aabb();
            let p = (a.min + a.max) * 0.5;
            let fixed = world.scene.obstacles.iter().map(|o| signed_distance(p, o)).fold(f64::INFINITY, f64::min);
            assert!(fixed > 0.3, "{m:?} at t = {t}: {fixed} m from a fixed obstacle");
        }
    }
}

#[test]
fn scene_files_with_movers_round_trip_and_bad_movers_are_refused() {
    let cfg = ScenarioConfig::builtin("nh-center-dynamic").unwrap();
    let scene = cfg.scene(1).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dyn.json");
    file::save(&scene, &path).unwrap();
    let back = file::load(&path).unwrap();
    assert_eq!(back.movers.len(), 20);
    for (a, b) in back.movers.iter().zip(&scene.movers) {
        for t in [0.0, 3.7, 41.0] {
            let (pa, pb) = (a.at(t).aabb(), b.at(t).aabb());
            assert!((pa.min - pb.min).length() < 1e-9 && (pa.max - pb.max).length() < 1e-9);
        }
    }
    // A scene without movers writes no `movers` field (files stay as they were).
    let plain = file::to_json(&ScenarioConfig::builtin("nh-center").unwrap().scene(1).unwrap());
    assert!(!plain.contains("movers"));
    let mut json: serde_json::Value = serde_json::from_str(&file::to_json(&scene)).unwrap();
    json["scene"]["movers"][3]["path"]["speed"] = serde_json::json!(99.0);
    let err = file::parse(&json.to_string(), &path).unwrap_err().to_string();
    assert!(err.contains("movers[") && err.contains("speed") && err.contains("50"), "{err}");
}

#[test]
fn a_restored_dynamic_env_continues_exactly() {
    let cfg = ScenarioConfig::builtin("nh-center-dynamic").unwrap();
    let mut a = UavEnv::new(&cfg).unwrap();
    a.reset(Some(5));
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let act = |rng: &mut Xoshiro256PlusPlus| [rng.random_range(-1.0..1.0f32), 0.0, rng.random_range(-1.0..1.0f32)];
    for _ in 0..30 {
        if a.step(&act(&mut rng)).unwrap().terminated {
            return;
        }
    }
    let snap = Env::snapshot(&a);
    let mut b = UavEnv::new(&cfg).unwrap();
    Env::restore(&mut b, &snap).unwrap();
    assert_eq!(a.observation(), b.observation());
    for _ in 0..50 {
        let x = act(&mut rng);
        let (sa, sb) = (a.step(&x).unwrap(), b.step(&x).unwrap());
        assert_eq!(a.observation(), b.observation());
        assert_eq!(sa.outcome, sb.outcome);
        if sa.terminated || sa.truncated {
            break;
        }
    }
}
