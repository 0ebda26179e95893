//! The body-fixed camera (`sensor::mounted`) against a brute-force caster
//! (every pixel's ray against every primitive and the ground, no index and
//! no culling), against the level per-pixel sensor when the body is level,
//! and by hand.

use glam::{DQuat, DVec2, DVec3, EulerRot};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::PI;
use uavnav_sim::geometry::{OrientedBox, Primitive};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::world::{Scratch, View, World};
use uavnav_sim::ScenarioConfig;

mod common;

/// The brute force (`common::reference_image`) from a camera turned by `q`.
fn reference_image(cam: &DepthCamera, obstacles: &[Primitive], pos: DVec3, q: DQuat) -> Vec<f64> {
    common::reference_image(cam, obstacles, pos, [q * DVec3::X, q * DVec3::NEG_Y, q * DVec3::Z])
}

fn mounted(world: &World, cam: &DepthCamera, pos: DVec3, q: DQuat, t: f64) -> Vec<f64> {
    let mut out = vec![0.0; cam.width * cam.height];
    let view = View { pos, yaw: 0.0, t };
    world.mounted_depth_image(cam, view, q, &mut Scratch::default(), &mut out);
    out
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Random free poses in the built-in maps (the dynamic one at random
/// instants), rolled and pitched up to 25° at any heading: the image is
/// the brute force's, pixel for pixel.
#[test]
fn a_tilted_camera_sees_what_every_ray_sees() {
    let cam = DepthCamera::default();
    let (mut rng, mut seeing) = (Xoshiro256PlusPlus::seed_from_u64(11), 0);
    for name in ["nh-center", "nh-center-dynamic"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let world = World::new(cfg.scene(cfg.map.seed).unwrap());
        let w = world.scene.workspace;
        let mut checked = 0;
        while checked < 20 {
            let pos = DVec3::new(
                rng.random_range(w.x[0] * 0.8..w.x[1] * 0.8),
                rng.random_range(w.y[0] * 0.8..w.y[1] * 0.8),
                rng.random_range(0.3..15.0),
            );
            let t = rng.random_range(0.0..30.0);
            if world.clearance_exact(pos, t) < 0.05 {
                continue;
            }
            let tilt = 25f64.to_radians();
            let (yaw, pitch, roll) =
                (rng.random_range(-PI..PI), rng.random_range(-tilt..tilt), rng.random_range(-tilt..tilt));
            let q = DQuat::from_euler(EulerRot::ZYX, yaw, pitch, roll);
            let mut all = world.scene.obstacles.clone();
            all.extend(world.scene.movers.iter().map(|m| m.at(t)));
            let want = reference_image(&cam, &all, pos, q);
            let got = mounted(&world, &cam, pos, q, t);
            let diff = max_difference(&got, &want);
            assert!(diff < 1e-9, "{name} pose {checked}: {diff}");
            seeing += want.iter().filter(|&&d| d < cam.range).count();
            checked += 1;
        }
    }
    assert!(seeing > 40 * cam.width * cam.height / 4, "the poses see too little: {seeing} pixels");
}

/// Level, the body-fixed camera is the gimballed one: its image equals the
/// level per-pixel sensor's closed forms (`sensor::pixel`).
#[test]
fn a_level_body_sees_what_the_gimballed_camera_sees() {
    let cam = DepthCamera::default();
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let world = World::new(cfg.scene(cfg.map.seed).unwrap());
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(12);
    for k in 0..30 {
        let pos = DVec3::new(rng.random_range(-30.0..30.0), rng.random_range(-30.0..30.0), rng.random_range(1.0..8.0));
        if world.clearance_exact(pos, 0.0) < 0.05 {
            continue;
        }
        let yaw = rng.random_range(-PI..PI);
        let mut level = vec![0.0; cam.width * cam.height];
        world.depth_image(&cam, View { pos, yaw, t: 0.0 }, &mut Scratch::default(), &mut level);
        let diff = max_difference(&mounted(&world, &cam, pos, DQuat::from_rotation_z(yaw), 0.0), &level);
        assert!(diff < 1e-9, "pose {k}: {diff}");
    }
}

/// A 5 × 3 camera's middle pixel looks along the optical axis. Nose up by
/// θ = 15° before a wall 6 m ahead, it sees 6/cos θ; nose down by 20° at
/// 4 m over open ground, h/sin 20°.
#[test]
fn the_optical_axis_tilts_with_the_body_by_hand() {
    let cam = DepthCamera { width: 5, height: 3, range: 30.0, ..DepthCamera::default() };
    let wall = Primitive::Box(OrientedBox::upright(DVec2::new(6.5, 0.0), DVec2::new(0.5, 30.0), 0.0, 20.0, 0.0));
    let far = Primitive::Box(OrientedBox::upright(DVec2::new(-90.0, 0.0), DVec2::new(0.5, 0.5), 0.0, 1.0, 0.0));
    let scene = |obstacles| Scene {
        name: "hand".into(),
        workspace: Workspace { x: [-100.0, 100.0], y: [-100.0, 100.0], z: [0.0, 30.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::Fixed { position: DVec3::new(30.0, 0.0, 5.0) },
        obstacles,
        movers: Vec::new(),
    };
    let nose_up = DQuat::from_rotation_y(-15f64.to_radians());
    let image = mounted(&World::new(scene(vec![wall])), &cam, DVec3::new(0.0, 0.0, 10.0), nose_up, 0.0);
    assert!((image[7] - 6.0 / 15f64.to_radians().cos()).abs() < 1e-12, "{}", image[7]);
    let nose_down = DQuat::from_rotation_y(20f64.to_radians());
    let image = mounted(&World::new(scene(vec![far])), &cam, DVec3::new(0.0, 0.0, 4.0), nose_down, 0.0);
    assert!((image[7] - 4.0 / 20f64.to_radians().sin()).abs() < 1e-12, "{}", image[7]);
}
