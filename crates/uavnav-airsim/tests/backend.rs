//! The `airsim` env backend end to end against our own AirSim server: the
//! same scenario flown natively (`UavEnv`) and through AirSim's RPC
//! (`AirSimEnv` → `uavnav airsim-server`'s `Sim`) gives the same episodes.

use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::net::TcpListener;
use uavnav_airsim::airsim_env::make_envs;
use uavnav_airsim::server::{run, Sim};
use uavnav_sim::env::Env;
use uavnav_sim::remote::{AirSimServer, DepthEncoding, RemoteMotion};
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::{Outcome, ScenarioConfig};

/// Our server for `cfg`'s map on a free port.
fn serve(cfg: &ScenarioConfig) -> u16 {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let sim = Sim::of_scenario(cfg, None).unwrap();
    std::thread::spawn(move || run(listener, sim));
    port
}

fn remote(cfg: &ScenarioConfig, port: u16, image: DepthEncoding, motion: RemoteMotion) -> ScenarioConfig {
    let server = AirSimServer {
        host: "127.0.0.1".into(),
        port,
        vehicle: String::new(),
        camera: "front_center".into(),
        image,
        motion,
        timeout: 30.0,
    };
    ScenarioConfig { airsim: Some(server), ..cfg.clone() }
}

fn position(env: &dyn Env) -> DVec3 {
    DVec3::from_array(env.telemetry().unwrap().position)
}

/// Flies both envs with the same actions (drawn from `seed`, independent of
/// the observations; `turn` scales the yaw-rate component) and returns the
/// largest position and risk differences and the steps flown.
fn fly_pair(
    native: &mut dyn Env,
    airsim: &mut dyn Env,
    seed: u64,
    turn: f32,
    check: &mut dyn FnMut(f64, f64),
) -> usize {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    native.reset(Some(seed));
    airsim.reset(Some(seed));
    assert_eq!(native.telemetry().unwrap().goal, airsim.telemetry().unwrap().goal, "the same goal draw");
    let mut steps = 0;
    loop {
        let n = native.spec().act_dim;
        let mut a: Vec<f32> = (0..n).map(|_| rng.random_range(-1.0..1.0f32)).collect();
        a[0] = a[0].abs(); // mostly forward
        a[n - 1] *= turn;
        let (s1, s2) = (native.step(&a).unwrap(), airsim.step(&a).unwrap());
        let (t1, t2) = (native.telemetry().unwrap(), airsim.telemetry().unwrap());
        let dp = (position(native) - position(airsim)).length();
        let dr = t1.risks.iter().zip(&t2.risks).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        check(dp, dr);
        steps += 1;
        assert_eq!(s1.outcome, s2.outcome, "seed {seed} step {steps}: {:?} vs {:?}", t1.position, t2.position);
        let dreward = (s1.terms.terminal - s2.terms.terminal).abs() + (s1.terms.goal - s2.terms.goal).abs();
        assert!(dreward < 1e-3, "seed {seed} step {steps}: reward terms {:?} vs {:?}", s1.terms, s2.terms);
        if s1.outcome != Outcome::Running {
            return steps;
        }
    }
}

#[test]
fn teleport_with_float_depth_flies_the_native_episodes_to_1e_4() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let port = serve(&cfg);
    let mut native = UavEnv::new(&cfg).unwrap();
    let mut envs = make_envs(&remote(&cfg, port, DepthEncoding::Float, RemoteMotion::Teleport), 1).unwrap();
    let (mut worst_p, mut worst_r, mut total) = (0.0f64, 0.0f64, 0);
    let mut outcomes = Vec::new();
    for seed in 0..6 {
        total += fly_pair(&mut native, &mut envs[0], seed, 1.0, &mut |dp, dr| {
            worst_p = worst_p.max(dp);
            worst_r = worst_r.max(dr);
        });
        outcomes.push(native.outcome());
    }
    assert!(worst_p < 1e-4 && worst_r < 1e-4, "positions {worst_p} m, risks {worst_r}");
    assert!(total > 50, "{total} steps flown");
    // Episodes that crash test the server's collisions.
    assert!(outcomes.contains(&Outcome::Collision), "{outcomes:?}");
}

#[test]
fn eight_bit_depth_vis_gives_the_risks_to_the_quantisation_step() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let port = serve(&cfg);
    let mut native = UavEnv::new(&cfg).unwrap();
    let mut envs = make_envs(&remote(&cfg, port, DepthEncoding::Vis8, RemoteMotion::Teleport), 1).unwrap();
    let mut worst_r = 0.0f64;
    for seed in 10..13 {
        fly_pair(&mut native, &mut envs[0], seed, 1.0, &mut |dp, dr| {
            assert!(dp < 1e-4);
            worst_r = worst_r.max(dr);
        });
    }
    // A byte rounds d/range to the nearest 1/255.
    assert!(worst_r <= 0.5 / 255.0 + 1e-9, "risks {worst_r}");
    assert!(worst_r > 1e-4, "8-bit images do quantise ({worst_r})");
}

#[test]
fn velocity_mode_is_the_servers_motion_and_envs_share_the_vehicle_in_turn() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let port = serve(&cfg);
    let mut native = UavEnv::new(&cfg).unwrap();
    let mut envs = make_envs(&remote(&cfg, port, DepthEncoding::Float, RemoteMotion::Velocity), 2).unwrap();
    // Without turning, the server's velocity command is Eq. 17 exactly.
    let mut worst = 0.0f64;
    fly_pair(&mut native, &mut envs[0], 3, 0.0, &mut |dp, _| worst = worst.max(dp));
    assert!(worst < 1e-6, "{worst} m");

    // One turning step: the server flies an arc (0.01 s substeps); Eq. 17
    // moves along the starting heading. Against the exact arc, by hand.
    let (a, b) = envs.split_at_mut(1);
    let (train, eval) = (&mut a[0], &mut b[0]);
    train.reset(Some(4));
    let p0 = position(train);
    let yaw0 = train.telemetry().unwrap().yaw;
    // Another env flies meanwhile (an evaluation between training steps).
    eval.reset(Some(5));
    eval.step(&[1.0, 0.0, 0.0]).unwrap();
    train.step(&[1.0, 0.0, 1.0]).unwrap();
    let t = &cfg.task;
    let (v, w, dt) = (t.v_xy_max, t.yaw_rate_max_deg.to_radians(), t.dt);
    let arc = p0
        + DVec3::new(v / w * ((yaw0 + w * dt).sin() - yaw0.sin()), -v / w * ((yaw0 + w * dt).cos() - yaw0.cos()), 0.0);
    let got = position(train);
    assert!((got - arc).length() < v * w * dt * 0.01, "{got:?} against the arc {arc:?}");
    assert!((train.telemetry().unwrap().yaw - (yaw0 + w * dt)).abs() < 1e-9);
}

#[test]
fn an_unreachable_server_is_one_clear_error() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    // A port nobody listens on: bind one, then close it.
    let port = TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let err =
        make_envs(&remote(&cfg, port, DepthEncoding::Float, RemoteMotion::Teleport), 1).err().unwrap().to_string();
    assert!(err.contains(&format!("cannot reach the AirSim server at 127.0.0.1:{port}")), "{err}");
    assert!(!err.contains('\n'));
}

/// A policy that sees cells (a grid, an image) through AirSim: each cell
/// the least depth of the server's image pixels it holds, in 8 bits —
/// the native env's image's pixel minima (to a level: the image travels
/// as f32), never nearer than the native env's exact minimum over the
/// cell's solid angle; the rest of the state the native env's.
#[test]
fn cells_through_airsim_are_the_images_pixel_minima() {
    use uavnav_sim::sensor::Observation;
    for (observation, n) in [(Observation::Grid, 25), (Observation::Image, 192)] {
        let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
        cfg.camera.observation = observation;
        let port = serve(&cfg);
        let mut native = UavEnv::new(&cfg).unwrap();
        let mut envs = make_envs(&remote(&cfg, port, DepthEncoding::Float, RemoteMotion::Teleport), 1).unwrap();
        let airsim = &mut envs[0];
        let (cam, (rows, cols)) = (cfg.camera, cfg.camera.grid());
        let (mut depths, mut levels) = (vec![0.0; n], vec![0.0; n]);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(9);
        native.reset(Some(2));
        airsim.reset(Some(2));
        let mut steps = 0;
        loop {
            let (exact, remote) = (native.observation().to_vec(), airsim.observation().to_vec());
            assert_eq!(remote.len(), n + 5);
            cam.cells_of_image(&native.depth_image().unwrap().depth, rows, cols, &mut depths);
            cam.grid_features(&depths, &mut levels);
            for i in 0..n {
                assert!((remote[i] as f64 - levels[i]).abs() <= 1.0 / 255.0 + 1e-6, "{observation:?} cell {i}");
                assert!(remote[i] >= exact[i] - 1.0 / 255.0 - 1e-6, "{observation:?} cell {i}: nearer than exact");
            }
            for (a, b) in remote[n..].iter().zip(&exact[n..]) {
                assert!((a - b).abs() < 1e-4, "{observation:?}: the rest of the state");
            }
            let a = [rng.random_range(0.0..1.0f32), 0.0, rng.random_range(-1.0..1.0f32)];
            let (s1, s2) = (native.step(&a).unwrap(), airsim.step(&a).unwrap());
            assert_eq!(s1.outcome, s2.outcome);
            steps += 1;
            if s1.outcome != Outcome::Running || steps == 60 {
                break;
            }
        }
        assert!(steps > 10, "{steps} steps");
    }
}
