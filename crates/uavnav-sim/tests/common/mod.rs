//! Scenes shared by the MDP tests.

use glam::DVec3;
use uavnav_sim::geometry::{Primitive, Sphere};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};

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
