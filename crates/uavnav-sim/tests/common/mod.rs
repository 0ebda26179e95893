//! What the simulator's tests share: scenes for the MDP tests, and envs
//! built as a run builds them (a scenario resolved once, then our
//! simulator's factory).
// Each test binary uses some of these.
#![allow(dead_code)]

use glam::DVec3;
use uavnav_sim::geometry::{Primitive, Sphere};
use uavnav_sim::registry::{EnvFactory, EnvOptions, Scenario, Simulator};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};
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
