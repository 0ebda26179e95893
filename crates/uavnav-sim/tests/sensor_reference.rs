//! The fast band-risk sensor against a brute-force per-pixel ray caster: every
//! pixel's ray is intersected with every primitive and the ground in 3D, the
//! planar depth taken per pixel, and the band minimum formed the slow way.

use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_sim::geometry::{Cylinder, OrientedBox, Primitive, Sphere};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};
use uavnav_sim::sensor::{CameraRows, DepthCamera};
use uavnav_sim::world::{Scratch, View, World};
use uavnav_sim::ScenarioConfig;

mod common;

/// The reference (`common::reference_image`): 5400 rays, each against
/// everything, from a level camera at heading `yaw`.
fn reference_image(cam: &DepthCamera, obstacles: &[Primitive], pos: DVec3, yaw: f64) -> Vec<f64> {
    let (s, c) = yaw.sin_cos();
    common::reference_image(cam, obstacles, pos, [DVec3::new(c, s, 0.0), DVec3::new(s, -c, 0.0), DVec3::Z])
}

fn reference_risks(cam: &DepthCamera, obstacles: &[Primitive], pos: DVec3, yaw: f64) -> Vec<f64> {
    let image = reference_image(cam, obstacles, pos, yaw);
    let mut band_min = vec![cam.range; cam.bands];
    for row in 0..cam.height {
        let v = 1.0 - (2 * row + 1) as f64 / cam.height as f64;
        // Cropped: only the rows whose ray points above the horizon (v > 0).
        if cam.rows == CameraRows::AboveHorizon && v <= 0.0 {
            continue;
        }
        for col in 0..cam.width {
            let b = col * cam.bands / cam.width;
            band_min[b] = band_min[b].min(image[row * cam.width + col]);
        }
    }
    band_min.iter().map(|d| 1.0 - d.min(cam.range) / cam.range).collect()
}

fn fast_risks(world: &World, cam: &DepthCamera, pos: DVec3, yaw: f64) -> Vec<f64> {
    fast_risks_at(world, cam, View { pos, yaw, t: 0.0 })
}

fn fast_risks_at(world: &World, cam: &DepthCamera, view: View) -> Vec<f64> {
    let mut out = vec![0.0; cam.bands];
    world.band_risks(cam, view, &mut Scratch::default(), &mut out);
    out
}

fn scene_of(obstacles: Vec<Primitive>) -> Scene {
    Scene {
        name: "random".into(),
        workspace: Workspace { x: [-40.0, 40.0], y: [-40.0, 40.0], z: [0.0, 30.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::Fixed { position: DVec3::new(30.0, 0.0, 5.0) },
        obstacles,
        movers: Vec::new(),
    }
}

fn random_primitive(rng: &mut Xoshiro256PlusPlus, near: DVec2) -> Primitive {
    let c = near + DVec2::new(rng.random_range(-14.0..14.0), rng.random_range(-14.0..14.0));
    match rng.random_range(0..4) {
        3 => {
            // A thin floating plate (eave, sign, bridge deck): its front edge
            // often falls between two rows.
            let z0 = rng.random_range(0.5..16.0);
            let half = DVec2::new(rng.random_range(0.5..6.0), rng.random_range(0.5..6.0));
            Primitive::Box(OrientedBox::upright(
                c,
                half,
                z0,
                z0 + rng.random_range(0.01..0.3),
                rng.random_range(-3.2..3.2),
            ))
        }
        0 => {
            let z0: f64 = if rng.random_bool(0.7) { 0.0 } else { rng.random_range(0.0..12.0) };
            let h = rng.random_range(0.3..12.0);
            let half = DVec2::new(rng.random_range(0.05..5.0), rng.random_range(0.05..5.0));
            Primitive::Box(OrientedBox::upright(c, half, z0, z0 + h, rng.random_range(-3.2..3.2)))
        }
        1 => {
            let z0: f64 = if rng.random_bool(0.7) { 0.0 } else { rng.random_range(0.0..12.0) };
            Primitive::Cylinder(Cylinder {
                center: c,
                radius: rng.random_range(0.1..3.0),
                z_min: z0,
                z_max: z0 + rng.random_range(0.3..15.0),
            })
        }
        _ => Primitive::Sphere(Sphere {
            center: DVec3::new(c.x, c.y, rng.random_range(0.0..14.0)),
            radius: rng.random_range(0.2..4.0),
        }),
    }
}

fn assert_agree(world: &World, cam: &DepthCamera, pos: DVec3, yaw: f64, case: &str) {
    assert_agree_at(world, cam, View { pos, yaw, t: 0.0 }, case)
}

/// At episode time `t`: the reference sees the fixed obstacles and every
/// mover placed where its path has it at `t`, all as plain solids.
fn assert_agree_at(world: &World, cam: &DepthCamera, view: View, case: &str) {
    let View { pos, yaw, t } = view;
    let mut solids = world.scene.obstacles.clone();
    solids.extend(world.scene.movers.iter().map(|m| m.at(t)));
    let fast = fast_risks_at(world, cam, view);
    let slow = reference_risks(cam, &solids, pos, yaw);
    // The per-pixel caster (sensor::pixel) is exact pixel by pixel, and its
    // band risks are the reference's.
    let reference = reference_image(cam, &solids, pos, yaw);
    let mut image = vec![0.0; cam.width * cam.height];
    world.depth_image(cam, view, &mut Scratch::default(), &mut image);
    for (i, (a, b)) in image.iter().zip(&reference).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9,
            "{case}: pixel {i} (row {}, column {}) caster {a} reference {b}",
            i / cam.width,
            i % cam.width
        );
    }
    let mut of_image = vec![0.0; cam.bands];
    cam.band_risks_of_image(&image, &mut of_image);
    for (a, b) in of_image.iter().zip(&slow) {
        assert!((a - b).abs() <= 1e-12, "{case}: band risk of the image {a}, reference {b}");
    }
    for (i, (f, s)) in fast.iter().zip(&slow).enumerate() {
        assert!(
            (f - s).abs() <= 1e-4,
            "{case}: band {} fast {f} reference {s} at pos {:?} yaw {yaw}\nfast {fast:?}\nslow {slow:?}\nscene {:?}",
            i + 1,
            pos.to_array(),
            world.scene.obstacles
        );
    }
}

#[test]
fn agrees_with_ray_caster_on_random_scenes() {
    random_scenes(&DepthCamera::default(), 42);
}

/// The rows above the horizon only (the ground-cropped variant): no ground,
/// and obstacles below the camera out of view.
#[test]
fn cropped_camera_agrees_with_ray_caster_on_random_scenes() {
    random_scenes(&DepthCamera { rows: CameraRows::AboveHorizon, ..Default::default() }, 43);
    // An odd height: the middle row (v = 0) is not above the horizon.
    let odd = DepthCamera { height: 37, width: 64, bands: 4, rows: CameraRows::AboveHorizon, ..Default::default() };
    random_scenes(&odd, 44);
}

fn random_scenes(cam: &DepthCamera, seed: u64) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let kinds = ["open", "next to a wall", "over a roof", "low over ground", "under a canopy"];
    for case in 0..1000 {
        let kind = kinds[case % kinds.len()];
        let n = rng.random_range(1..12);
        let mut obstacles: Vec<Primitive> = (0..n).map(|_| random_primitive(&mut rng, DVec2::ZERO)).collect();
        let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let mut pos = DVec3::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0), rng.random_range(1.0..15.0));
        match kind {
            "next to a wall" => {
                // A long wall 0.5–2 m to one side or ahead, at any angle.
                let off = rng.random_range(0.5..2.0);
                let ang = yaw + rng.random_range(-2.0..2.0);
                let at = pos.truncate() + DVec2::new(ang.cos(), ang.sin()) * (off + 0.15);
                obstacles.push(Primitive::Box(OrientedBox::upright(at, DVec2::new(0.15, 8.0), 0.0, 12.0, ang)));
            }
            "over a roof" => {
                let top = rng.random_range(3.0..10.0);
                let roof =
                    OrientedBox::upright(pos.truncate(), DVec2::new(4.0, 3.0), 0.0, top, rng.random_range(0.0..3.0));
                obstacles.push(Primitive::Box(roof));
                pos.z = top + rng.random_range(0.3..4.0);
            }
            "low over ground" => pos.z = rng.random_range(0.05..1.5),
            "under a canopy" => {
                let r = rng.random_range(1.0..4.0);
                let c = pos
                    + DVec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        r + rng.random_range(0.2..2.0),
                    );
                obstacles.push(Primitive::Sphere(Sphere { center: c, radius: r }));
            }
            _ => {}
        }
        let world = World::new(scene_of(obstacles));
        assert_agree(&world, cam, pos, yaw, &format!("case {case} ({kind}, rows {:?})", cam.rows));
    }
}

#[test]
fn agrees_with_ray_caster_on_the_built_in_maps_at_every_yaw() {
    let cam = DepthCamera::default();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    for name in ["simple-avoid", "nh-center"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let world = World::new(cfg.scene(cfg.map.seed).unwrap());
        let w = world.scene.workspace;
        let mut checked = 0;
        while checked < 150 {
            let pos = DVec3::new(
                rng.random_range(w.x[0] * 0.8..w.x[1] * 0.8),
                rng.random_range(w.y[0] * 0.8..w.y[1] * 0.8),
                rng.random_range(0.3..20.0),
            );
            // Free space only: the sensor is never asked from inside a wall.
            if world.clearance_exact(pos, 0.0) < 0.05 {
                continue;
            }
            let yaw = (checked as f64 / 150.0) * std::f64::consts::TAU - std::f64::consts::PI;
            assert_agree(&world, &cam, pos, yaw, &format!("{name} pose {checked}"));
            checked += 1;
        }
    }
}

/// Moving scenes: the dynamic maps at random instants, the camera a few
/// metres from a mover and looking roughly at it, so that the movers are
/// in view; the reference sees every mover placed at that instant.
#[test]
fn agrees_with_ray_caster_on_moving_scenes() {
    let cam = DepthCamera::default();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
    for name in ["simple-avoid-dynamic", "nh-center-dynamic"] {
        let cfg = ScenarioConfig::builtin(name).unwrap();
        let world = World::new(cfg.scene(cfg.map.seed).unwrap());
        let mut checked = 0;
        while checked < 150 {
            let t = rng.random_range(0.0..120.0);
            let m = &world.scene.movers[rng.random_range(0..world.scene.movers.len())];
            let a = m.at(t).aabb();
            let target = (a.min + a.max) * 0.5;
            let bearing = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            let back = DVec2::from_angle(bearing) * rng.random_range(2.0..12.0);
            let pos = (target.truncate() - back).extend(rng.random_range(0.5..(target.z + 3.0).max(1.0)));
            if world.clearance_exact(pos, t) < 0.05 {
                continue;
            }
            let yaw = bearing + rng.random_range(-0.6..0.6);
            assert_agree_at(&world, &cam, View { pos, yaw, t }, &format!("{name} view {checked} at t = {t}"));
            checked += 1;
        }
    }
}

#[test]
fn other_camera_shapes_agree_too() {
    // An odd-sized image and a narrow lens exercise the row/column formulas.
    let cam = DepthCamera { width: 64, height: 37, hfov_deg: 60.0, range: 20.0, bands: 4, ..Default::default() };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    for case in 0..100 {
        let obstacles: Vec<Primitive> = (0..6).map(|_| random_primitive(&mut rng, DVec2::ZERO)).collect();
        let world = World::new(scene_of(obstacles));
        let pos = DVec3::new(0.0, 0.0, rng.random_range(0.5..14.0));
        assert_agree(
            &world,
            &cam,
            pos,
            rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
            &format!("camera case {case}"),
        );
    }
}

#[test]
fn open_ground_by_hand() {
    // Nothing but the ground (and an obstacle far behind): at 5 m every band's
    // nearest pixel is the bottom row, depth 5 / (tan(vfov/2)·(1 − 1/60)).
    let world =
        World::new(scene_of(vec![Primitive::Sphere(Sphere { center: DVec3::new(-30.0, 0.0, 5.0), radius: 1.0 })]));
    let cam = DepthCamera::default();
    let risks = fast_risks(&world, &cam, DVec3::new(0.0, 0.0, 5.0), 0.0);
    let depth = 5.0 / ((2.0 / 3.0) * (59.0 / 60.0));
    for p in risks {
        assert!((p - (1.0 - depth / 15.0)).abs() < 1e-12, "{p}");
    }
    // High up the ground is out of range: all risks 0.
    let risks = fast_risks(&world, &cam, DVec3::new(0.0, 0.0, 12.0), 0.0);
    assert!(risks.iter().all(|&p| p == 0.0), "{risks:?}");
}

#[test]
fn thin_slab_between_rows_is_seen_through_its_top() {
    // Camera at 12 m (ground out of range). A 5 cm slab whose front edge is
    // 10 m ahead and 3.1 m down spans less than one row, so no ray meets its
    // front face; the lowest ray above the edge lands on the top face.
    let slab = Primitive::Box(OrientedBox::upright(DVec2::new(12.0, 0.0), DVec2::new(2.0, 30.0), 8.85, 8.9, 0.0));
    let world = World::new(scene_of(vec![slab]));
    let cam = DepthCamera::default();
    let pos = DVec3::new(0.0, 0.0, 12.0);
    let fast = fast_risks(&world, &cam, pos, 0.0);
    // By hand: slopes v_r = (2/3)(1 - (2r+1)/60); the first row above -0.3 is
    // the largest r with v_r > -0.31, and its ray reaches z = 8.9 at 3.1/|v_r|.
    let v = (0..60)
        .map(|r| (2.0 / 3.0) * (1.0 - (2 * r + 1) as f64 / 60.0))
        .filter(|&v| v > -0.31)
        .fold(f64::INFINITY, f64::min);
    let depth = 3.1 / -v;
    assert!(depth > 10.0 && depth < 14.0);
    for p in &fast {
        assert!((p - (1.0 - depth / 15.0)).abs() < 1e-12, "{fast:?} expected depth {depth}");
    }
    assert_agree(&world, &cam, pos, 0.0, "thin slab");
}

#[test]
fn wall_ahead_by_hand() {
    // A wide wall whose face is 6 m ahead, high above: the middle band sees 6 m.
    let wall = Primitive::Box(OrientedBox::upright(DVec2::new(6.5, 0.0), DVec2::new(0.5, 30.0), 0.0, 20.0, 0.0));
    let world = World::new(scene_of(vec![wall]));
    let risks = fast_risks(&world, &DepthCamera::default(), DVec3::new(0.0, 0.0, 12.0), 0.0);
    for p in &risks {
        assert!((p - (1.0 - 6.0 / 15.0)).abs() < 1e-12, "{risks:?}");
    }
}

/// `sensor_model = "pixel"` (every pixel cast, then the band minima) sees
/// what the closed-form band sensor sees along a whole flight, to the
/// tolerance the two agree to pixel for pixel above.
#[test]
fn the_pixel_sensor_model_observes_what_the_band_model_does() {
    use uavnav_sim::env::Env;
    use uavnav_sim::imperfection::SensorModel;
    use uavnav_sim::uav_env::UavEnv;
    let band_cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let mut pixel_cfg = band_cfg.clone();
    pixel_cfg.imperfections.sensor_model = Some(SensorModel::Pixel);
    let (mut band, mut pixel) = (UavEnv::new(&band_cfg).unwrap(), UavEnv::new(&pixel_cfg).unwrap());
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    let mut steps = 0;
    for episode in 0..4 {
        band.reset(Some(episode));
        pixel.reset(Some(episode));
        loop {
            let a = [rng.random_range(0.0..1.0f32), rng.random_range(-0.5..0.5f32), rng.random_range(-1.0..1.0f32)];
            let (sb, sp) = (band.step(&a).unwrap(), pixel.step(&a).unwrap());
            for (x, y) in band.observation().iter().zip(pixel.observation()) {
                assert!(
                    (x - y).abs() <= 1e-4,
                    "episode {episode}: {:?} vs {:?}",
                    band.observation(),
                    pixel.observation()
                );
            }
            assert_eq!(sb.outcome, sp.outcome);
            steps += 1;
            if sb.terminated || sb.truncated {
                break;
            }
        }
    }
    assert!(steps > 100, "{steps} steps flown");
}
