//! Where an episode may start and end: the checks that need both the scene
//! and the task (a clear start, goals clear of every obstacle) and the
//! clear goals of a crowded map, found on a grid of bearings.

use crate::scenario::{ScenarioConfig, ScenarioError};
use crate::scene::{GoalSpec, SceneError};
use crate::task::Mode;
use crate::world::{Scratch, World};
use glam::DVec3;
use rand::RngExt;

/// Draws to try before falling back to a clear bearing found on a grid.
const GOAL_TRIES: usize = 100;

/// An episode's goal: drawn from the scene's goal region until one is clear
/// of every obstacle; on a crowded user map, one of the clear bearings of a
/// fine grid.
pub fn draw_goal(world: &World, cfg: &ScenarioConfig, rng: &mut impl RngExt, scratch: &mut Scratch) -> DVec3 {
    let start = world.scene.start;
    let spec = world.scene.goal;
    for _ in 0..GOAL_TRIES {
        let g = spec.sample(start, rng);
        if goal_is_clear(world, cfg, g, scratch) {
            return g;
        }
    }
    let clear = clear_goals(world, cfg, scratch);
    clear[rng.random_range(0..clear.len())]
}

pub(crate) fn goal_is_clear(world: &World, cfg: &ScenarioConfig, g: DVec3, scratch: &mut Scratch) -> bool {
    // `clearance` is exact below its radius, which is all this test needs.
    let need = cfg.task.crash_distance;
    world.scene.workspace.contains(g, cfg.task.mode == Mode::ThreeD) && world.clearance(g, 2.0 * need, scratch) > need
}

/// Goals on a 0.1° grid of bearings that are clear of every obstacle.
pub(crate) fn clear_goals(world: &World, cfg: &ScenarioConfig, scratch: &mut Scratch) -> Vec<DVec3> {
    let scene = &world.scene;
    (0..3600)
        .filter_map(|i| {
            let b = (i as f64 / 10.0).to_radians();
            let (s, c) = b.sin_cos();
            let g = match scene.goal {
                GoalSpec::Ring { radius, altitude } => {
                    DVec3::new(scene.start.x + radius * c, scene.start.y + radius * s, altitude)
                }
                GoalSpec::SquareBoundary { half, altitude } => {
                    let k = half / c.abs().max(s.abs());
                    DVec3::new(scene.start.x + k * c, scene.start.y + k * s, altitude)
                }
                GoalSpec::Fixed { position } => position,
            };
            goal_is_clear(world, cfg, g, scratch).then_some(g)
        })
        .collect()
}

/// The checks that need both the scene and the task: start and goals clear.
pub fn check_world(cfg: &ScenarioConfig, world: &World) -> Result<(), ScenarioError> {
    let scene = &world.scene;
    let invalid = |what: String| ScenarioError::Scene(SceneError::Invalid { scene: scene.name.clone(), what });
    let c = world.clearance_exact(scene.start, 0.0);
    if c <= cfg.task.crash_distance {
        return Err(invalid(format!(
            "start {:?} is {:.3} m from the nearest surface; it must be more than the crash distance {} m",
            scene.start.to_array(),
            c.max(0.0),
            cfg.task.crash_distance
        )));
    }
    if clear_goals(world, cfg, &mut Scratch::default()).is_empty() {
        return Err(invalid(format!(
            "no goal of {:?} is clear: every goal point is outside the workspace or within {} m of an obstacle",
            scene.goal, cfg.task.crash_distance
        )));
    }
    Ok(())
}
