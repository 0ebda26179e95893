//! The quadrotor vehicle through the env: wind as a force the controller
//! rejects (where the kinematic model drifts by it), the crash test at
//! every physics substep, a snapshot that continues exactly, the options
//! and their refusals.

use common::{make_envs, open_scene};
use glam::{DVec2, DVec3};
use std::sync::Arc;
use uavnav_sim::env::{Env, Outcome};
use uavnav_sim::geometry::{Cylinder, Primitive};
use uavnav_sim::imperfection::Imperfections;
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::vehicle::VehicleKind;
use uavnav_sim::{ScenarioConfig, World};

mod common;

fn env(kind: VehicleKind, imp: Imperfections, obstacles: Vec<Primitive>) -> UavEnv {
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.imperfections = imp;
    cfg.vehicle.kind = kind;
    let goal = DVec3::new(45.0, 0.0, 5.0);
    UavEnv::with_world(&cfg, Arc::new(World::new(open_scene(goal, obstacles)))).unwrap()
}

fn position(env: &UavEnv) -> DVec3 {
    DVec3::from_array(env.telemetry().unwrap().position)
}

/// Holding still (v_xy = 0, v_z = 0, ω = 0) in a steady 3 m/s wind for
/// 10 s: the kinematic model drifts by w·t = 30 m; the quadrotor's
/// controller holds it, its ground velocity within 0.05 m/s of zero once
/// the integral has absorbed the drag, the gust-like transient of the
/// wind's onset its only drift.
#[test]
fn a_steady_wind_drifts_the_kinematic_model_not_the_quadrotor() {
    let wind = Imperfections { wind_mean: Some([0.0, 3.0, 0.0]), ..Default::default() };
    let hold = [-1.0, 0.0, 0.0];
    let mut k = env(VehicleKind::Kinematic, wind.clone(), vec![]);
    let mut q = env(VehicleKind::Quadrotor, wind, vec![]);
    k.reset(Some(3));
    q.reset(Some(3));
    let (k0, q0) = (position(&k), position(&q));
    for _ in 0..100 {
        k.step(&hold).unwrap();
        q.step(&hold).unwrap();
    }
    assert!(((position(&k) - k0).y - 30.0).abs() < 1e-9);
    // The onset is a step Δa = (D·w + c·w²)/m of drag; the velocity loop
    // (poles p₁ = −0.26, p₂ = −1.54 for s500) lets the vehicle drift by
    // Δa·(1/p₁ − 1/p₂)/(p₂ − p₁) in all, 1.73 m, most of it in 10 s.
    let a = uavnav_sim::vehicle::airframe::Airframe::resolve("s500").unwrap();
    let delta_a = (a.drag.rotor[1] * 3.0 + a.drag.body * 9.0) / a.mass;
    let disc = (1.8f64.powi(2) - 4.0 * 0.4).sqrt();
    let (p1, p2) = ((-1.8 + disc) / 2.0, (-1.8 - disc) / 2.0);
    let limit = delta_a * (1.0 / p1 - 1.0 / p2) / (p2 - p1);
    let drift = (position(&q) - q0).length();
    assert!(drift < limit && drift > 0.7 * limit, "quadrotor drifted {drift} m, the loop allows {limit}");
    let before = position(&q);
    for _ in 0..10 {
        q.step(&hold).unwrap();
    }
    let v = (position(&q) - before).length() / 1.0;
    assert!(v < 0.05, "ground speed {v} m/s after 10 s");
}

/// A thin pole (radius 0.05 m) across the path with crash_distance 0.1 m:
/// the band in which a crash counts is 0.3 m deep, shallower than the 0.5 m
/// a control step flies at 5 m/s, so the ends of the control steps can all
/// miss it. For the first pole position (searched on a 1 cm grid) where
/// they do, the same flight recomputed outside the env, substep by substep
/// with the exact clearance, enters the band during some step: the env
/// reports the collision at exactly that step.
#[test]
fn the_crash_test_covers_every_substep() {
    use uavnav_sim::dynamics::Command;
    use uavnav_sim::vehicle::airframe::Airframe;
    use uavnav_sim::vehicle::quadrotor::Quadrotor;
    let (crash, steps) = (0.1, 40);
    let full = Command { v_xy: 5.0, v_z: 0.0, omega: 0.0 };
    let noise = rand::SeedableRng::seed_from_u64(0);
    let mut q = Quadrotor::new(Airframe::resolve("s500").unwrap(), 500.0, 0.0, noise);
    q.reset(DVec3::new(0.0, 0.0, 5.0), 0.0, Default::default());
    let mut ends = Vec::new();
    let mut path = Vec::new();
    for _ in 0..steps {
        q.fly(full, DVec3::ZERO, 0.0, 0.1, |p| path.push(p));
        ends.push(*path.last().unwrap());
    }
    let near = |p: &DVec3, x: f64| ((p.x - x).powi(2) + p.y.powi(2)).sqrt() - 0.05 < crash;
    let x = (800..1200)
        .map(|c| c as f64 / 100.0)
        .find(|&x| !ends.iter().any(|p| near(p, x)))
        .expect("a pole position that every step's end misses");
    let first = path.iter().position(|p| near(p, x)).expect("the path crosses the pole") / 50;
    let pole = Primitive::Cylinder(Cylinder { center: DVec2::new(x, 0.0), radius: 0.05, z_min: 0.0, z_max: 20.0 });
    let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
    cfg.vehicle.kind = VehicleKind::Quadrotor;
    cfg.task.crash_distance = crash;
    let mut e =
        UavEnv::with_world(&cfg, Arc::new(World::new(open_scene(DVec3::new(45.0, 0.0, 5.0), vec![pole])))).unwrap();
    e.reset(Some(0));
    for k in 0..steps {
        let s = e.step(&[1.0, 0.0, 0.0]).unwrap();
        if k < first {
            assert_eq!(s.outcome, Outcome::Running, "step {k}");
        } else {
            assert_eq!(s.outcome, Outcome::Collision, "step {k}, pole at x = {x}");
            break;
        }
    }
}

/// A snapshot mid-episode continues bit for bit, wind, gusts, compass
/// drift and velocity noise included.
#[test]
fn a_restored_quadrotor_continues_exactly() {
    let imp = Imperfections {
        wind_mean: Some([1.0, -0.5, 0.0]),
        gust_sigma: Some(0.8),
        compass_bias_walk_deg: Some(1.0),
        dt_jitter: Some(0.1),
        ..Default::default()
    };
    let make = || {
        let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
        cfg.imperfections = imp.clone();
        cfg.vehicle.kind = VehicleKind::Quadrotor;
        cfg.vehicle.velocity_noise = Some(0.1);
        cfg.vehicle.airframe_ranges = Some(toml::from_str("mass = [0.8, 1.2]\nmotor_tau = [0.5, 2.0]").unwrap());
        UavEnv::new(&cfg).unwrap()
    };
    let mut a = make();
    a.reset(Some(11));
    for _ in 0..7 {
        a.step(&[0.8, 0.1, 0.2]).unwrap();
    }
    let snap = Env::snapshot(&a);
    // This episode's airframe factors were drawn from their ranges, and a
    // different episode seed draws others.
    let factors = |e: &UavEnv| e.snapshot().quadrotor.unwrap().factors.0;
    let f = factors(&a);
    assert!((0.8..1.2).contains(&f[0]) && (0.5..2.0).contains(&f[3]) && f[1] == 1.0, "{f:?}");
    let mut other = make();
    other.reset(Some(12));
    assert_ne!(factors(&other), f);
    let text = serde_json::to_string(&snap).unwrap();
    let mut b = make();
    Env::restore(&mut b, &serde_json::from_str(&text).unwrap()).unwrap();
    common::step_alike(&mut a, &mut b, 20);
}

/// As `[env]` options, and refused with one line naming the field.
#[test]
fn options_switch_it_and_refuse_what_cannot_fly() {
    let opts: EnvOptions =
        toml::from_str("vehicle = \"quadrotor\"\nairframe = \"crazyflie\"\nphysics_hz = 1000.0").unwrap();
    let cfg = opts.apply(ScenarioConfig::builtin("nh-center").unwrap());
    assert_eq!(
        (cfg.vehicle.kind, cfg.vehicle.airframe.as_deref(), cfg.vehicle.physics_hz()),
        (VehicleKind::Quadrotor, Some("crazyflie"), 1000.0)
    );
    let refused = |text: &str, want: &str| {
        let o: EnvOptions = toml::from_str(text).unwrap();
        let err = make_envs("nh-center", &o, 1).err().unwrap().to_string();
        assert!(err.contains(want), "{err}");
    };
    refused(
        "vehicle = \"quadrotor\"\nphysics_hz = 100.0",
        "vehicle.physics_hz = 100 is not allowed: expected a rate in [500, 10000] Hz",
    );
    refused(
        "vehicle = \"quadrotor\"\nairframe = \"blimp\"",
        "unknown airframe `blimp`: allowed are s500, crazyflie, fpv5",
    );
    refused(
        "vehicle = \"quadrotor\"\ntau_velocity = 0.3",
        "imperfections.tau_velocity = set is not allowed: expected unset with vehicle.kind = quadrotor",
    );
    refused("airframe = \"s500\"", "vehicle.kind = kinematic is not allowed");
    refused(
        "vehicle = \"quadrotor\"\nairframe_ranges = { mass = [1.0, 2.0] }",
        "vehicle.airframe_ranges = [2.0, 1.0, 1.0, 1.0, 1.0] is not allowed: expected ranges at whose every corner the airframe flies",
    );
    refused("vehicle = \"quadrotor\"\nairframe_ranges = { weight = [1.0, 1.1] }", "vehicle.airframe_ranges.weight");
    let dir = tempfile::tempdir().unwrap();
    let heavy = dir.path().join("heavy.toml");
    let text = include_str!("../../../configs/airframes/s500.toml").replace("mass = 1.5 ", "mass = 15.0 ");
    std::fs::write(&heavy, text).unwrap();
    refused(&format!("vehicle = \"quadrotor\"\nairframe = \"{}\"", heavy.display()), "motors that lift the mass");
}

/// A camera fixed to the body: hovering level, it observes what the
/// gimballed camera does; accelerating forward from rest at full speed the
/// vehicle pitches nose down by more than 10° (and less than its
/// acceleration limit allows), and the bands it reports are
/// those of the tilted camera (the world's mounted image at the body's
/// attitude), not the level camera's.
#[test]
fn a_body_fixed_camera_pitches_with_the_vehicle() {
    use uavnav_sim::vehicle::CameraMount;
    use uavnav_sim::world::{Scratch, View};
    let wall = Primitive::Cylinder(Cylinder { center: DVec2::new(9.0, 0.0), radius: 2.0, z_min: 0.0, z_max: 30.0 });
    let make = |mount| {
        let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
        cfg.vehicle.kind = VehicleKind::Quadrotor;
        cfg.vehicle.camera_mount = mount;
        let world = Arc::new(World::new(open_scene(DVec3::new(45.0, 0.0, 5.0), vec![wall])));
        (UavEnv::with_world(&cfg, world.clone()).unwrap(), world, cfg)
    };
    let (mut level, _, _) = make(None);
    let (mut body, world, cfg) = make(Some(CameraMount::Body));
    let hover = [-1.0, 0.0, 0.0];
    level.reset(Some(1));
    body.reset(Some(1));
    for _ in 0..3 {
        level.step(&hover).unwrap();
        body.step(&hover).unwrap();
        let (a, b) = (level.observation(), body.observation());
        let diff: f32 = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max);
        assert!(diff < 1e-6, "hovering, the two cameras differ by {diff}");
    }
    // Full speed ahead: the pitch grows towards the acceleration limit's
    // tilt, atan(accel_max_xy/g) = 27.0° for s500, and never beyond it.
    let full = [1.0, 0.0, 0.0];
    let pitch_of = |env: &UavEnv| {
        let q = env.snapshot().quadrotor.unwrap().body.q;
        (q * DVec3::X).z.asin().to_degrees()
    };
    let mut pitch = 0.0f64;
    for _ in 0..3 {
        level.step(&full).unwrap();
        body.step(&full).unwrap();
        pitch = pitch.min(pitch_of(&body));
    }
    assert!(pitch < -10.0 && pitch > -(5.0f64 / 9.81).atan().to_degrees() - 0.5, "pitch {pitch}°");
    let s = body.snapshot();
    let q = s.quadrotor.as_ref().unwrap().body.q;
    let mut image = vec![0.0; cfg.camera.width * cfg.camera.height];
    let view = View { pos: DVec3::from_array(s.pos), yaw: s.yaw, t: s.time };
    world.mounted_depth_image(&cfg.camera, view, q, &mut Scratch::default(), &mut image);
    let mut risks = vec![0.0; cfg.camera.bands];
    cfg.camera.band_risks_of_image(&image, &mut risks);
    let told = &body.telemetry().unwrap().risks;
    assert!(told.iter().zip(&risks).all(|(x, y)| (x - y).abs() < 1e-12), "{told:?} vs {risks:?}");
    assert!(told != &level.telemetry().unwrap().risks, "the tilted camera reports what the level one does");
}

/// What a replay shows of the quadrotor (`Telemetry::body`), against values
/// worked out by hand: hovering, every motor commanded at the hover speed
/// √(m·g / 4k_f) as a fraction of ω_max; at full speed ahead, θ is the
/// nose-down angle of the body's x axis; in a steady left turn at speed v
/// and rate ω, the bank that gives the centripetal acceleration v·ω
/// without drag is φ = −atan(v·ω·cos θ / g) (FLU: a left bank is a
/// negative roll). The kinematic vehicle has none.
#[test]
fn telemetry_reports_the_attitude_and_motors() {
    use uavnav_sim::vehicle::airframe::Airframe;
    let a = Airframe::resolve("s500").unwrap();
    let mut q = env(VehicleKind::Quadrotor, Imperfections::default(), vec![]);
    q.reset(Some(4));
    q.step(&[-1.0, 0.0, 0.0]).unwrap();
    let body = q.telemetry().unwrap().body.unwrap();
    let hover = (a.mass * 9.81 / (4.0 * a.motor.k_f)).sqrt() / a.motor.omega_max;
    for m in body.motors {
        assert!((m - hover).abs() < 0.01, "hovering, motor command {m} against {hover}");
    }
    assert!(body.roll.abs() < 1e-3 && body.pitch.abs() < 1e-3, "{body:?}");
    for _ in 0..3 {
        q.step(&[1.0, 0.0, 0.0]).unwrap();
    }
    let body = q.telemetry().unwrap().body.unwrap();
    let nose = q.snapshot().quadrotor.unwrap().body.q * DVec3::X;
    assert!((body.pitch - (-nose.z).asin()).abs() < 1e-9 && body.pitch > 10f64.to_radians(), "{body:?}");
    assert!(body.motors.iter().all(|m| (0.0..=1.0).contains(m)), "{body:?}");
    for _ in 0..60 {
        q.step(&[0.0, 0.0, 1.0]).unwrap();
    }
    let t = q.telemetry().unwrap();
    let ([v, _, w], b) = (t.command, t.body.unwrap());
    let r = q.snapshot().quadrotor.unwrap().body.q;
    // φ = atan2(R₃₂, R₃₃) of R = R_z(ψ)·R_y(θ)·R_x(φ).
    assert!((b.roll - (r * DVec3::Y).z.atan2((r * DVec3::Z).z)).abs() < 1e-9, "{b:?}");
    // The rotor drag of a velocity lagging the heading pulls inwards too,
    // so the bank is a little less than the drag-free one, never more.
    let bank = -(v * w * b.pitch.cos() / 9.81).atan();
    assert!(w > 0.0 && b.roll < 0.8 * bank && b.roll > bank, "roll {} against {bank} (v {v}, ω {w})", b.roll);
    let mut k = env(VehicleKind::Kinematic, Imperfections::default(), vec![]);
    k.reset(Some(4));
    assert_eq!(k.telemetry().unwrap().body, None);
}
