//! What the simulator's tests share: scenes for the MDP tests, and envs
//! built as a run builds them (a scenario resolved once, then our
//! simulator's factory).
// Each test binary uses some of these.
#![allow(dead_code)]

use glam::DVec3;
use uavnav_sim::geometry::query::{ray_hit, ray_hit_ground};
use uavnav_sim::geometry::{Primitive, Sphere};
use uavnav_sim::registry::{EnvFactory, EnvOptions, Scenario, Simulator};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::uav_env::EnvError;
use uavnav_sim::Env;

/// A scene with one far-away ball (scenes need an obstacle) and a fixed goal.
pub fn open_scene(goal: DVec3, extra: Vec<Primitive>) -> Scene {
    let mut obstacles = vec![Primitive::Sphere(Sphere { center: DVec3::new(-50.0, -50.0, 5.0), radius: 1.0 })];
    obstacles.extend(extra);
    Scene {
        name: "test".into(),
        workspace: Workspace { x: [-60.0, 60.0], y: [-60.0, 60.0], z: [0.5, 20.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::Fixed { position: goal },
        obstacles,
        movers: Vec::new(),
    }
}

/// `n` envs of scenario `name` with `options`, in our simulator.
pub fn make_envs(name: &str, options: &EnvOptions, n: usize) -> Result<Vec<Box<dyn Env>>, EnvError> {
    Simulator.make(&Scenario::resolve(name, options)?, n)
}

/// Steps two envs alike `steps` times, from equal observations, asserting
/// equal reward terms and observations at every step (a restored env
/// against the one it was taken from).
pub fn step_alike(a: &mut dyn Env, b: &mut dyn Env, steps: usize) {
    assert_eq!(a.observation(), b.observation());
    for _ in 0..steps {
        let (sa, sb) = (a.step(&[0.6, -0.1, 0.1]).unwrap(), b.step(&[0.6, -0.1, 0.1]).unwrap());
        assert_eq!(sa.terms, sb.terms);
        assert_eq!(a.observation(), b.observation());
    }
}

/// The sensors' brute-force reference: every pixel's ray (the pinhole
/// written out, independent of the sensor's own helpers) against every
/// primitive and the ground; planar depth per pixel (row-major, capped at
/// the range). `frame` is the camera's forward, right and up axes (world).
pub fn reference_image(cam: &DepthCamera, obstacles: &[Primitive], pos: DVec3, frame: [DVec3; 3]) -> Vec<f64> {
    let [fwd, right, up] = frame;
    let mut image = vec![cam.range; cam.width * cam.height];
    for col in 0..cam.width {
        for row in 0..cam.height {
            let u = (cam.hfov_deg.to_radians() / 2.0).tan() * ((2 * col + 1) as f64 / cam.width as f64 - 1.0);
            let v = (cam.hfov_deg.to_radians() / 2.0).tan() * cam.height as f64 / cam.width as f64
                * (1.0 - (2 * row + 1) as f64 / cam.height as f64);
            let dir = fwd + right * u + up * v; // forward component 1: t is planar depth
            let mut depth = ray_hit_ground(pos, dir).unwrap_or(f64::INFINITY);
            for o in obstacles {
                if let Some(t) = ray_hit(pos, dir, o) {
                    depth = depth.min(t);
                }
            }
            image[row * cam.width + col] = depth.min(cam.range);
        }
    }
    image
}
