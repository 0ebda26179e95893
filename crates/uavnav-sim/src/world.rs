//! The runtime form of a scene: obstacles behind a grid index, prepared for
//! the camera, with the scene-level queries the task needs.

use crate::geometry::index::Visited;
use crate::geometry::{query, GridIndex, Primitive};
use crate::scene::Scene;
use crate::sensor::{DepthCamera, PixelScratch, SensorScratch, Solid};
use glam::{DVec2, DVec3};

/// Grid cell side in metres: a few obstacles per cell in nh-center.
const CELL: f64 = 8.0;

#[derive(Clone, Debug)]
pub struct World {
    pub scene: Scene,
    solids: Vec<Solid>,
    index: GridIndex,
}

/// Scratch space for world queries, one per environment.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub sensor: SensorScratch,
    pub pixel: PixelScratch,
    visited: Visited,
}

impl World {
    pub fn new(scene: Scene) -> Self {
        let aabbs: Vec<_> = scene.obstacles.iter().map(Primitive::aabb).collect();
        let index = GridIndex::build(&aabbs, scene.workspace.min_xy(), scene.workspace.max_xy(), CELL);
        let solids = scene.obstacles.iter().map(Solid::from).collect();
        World { scene, solids, index }
    }

    /// Distance from `p` to the nearest obstacle surface or the ground,
    /// exact when it is below `radius`; otherwise some value `>= radius`.
    pub fn clearance(&self, p: DVec3, radius: f64, scratch: &mut Scratch) -> f64 {
        let mut best = query::ground_distance(p);
        let r = DVec2::splat(radius);
        let obstacles = &self.scene.obstacles;
        self.index.for_each_in_rect(p.truncate() - r, p.truncate() + r, &mut scratch.visited, |k| {
            best = best.min(query::signed_distance(p, &obstacles[k as usize]));
        });
        best
    }

    /// Exact distance to the nearest obstacle surface or ground, by checking
    /// every obstacle (for validation and tests, not the hot path).
    pub fn clearance_exact(&self, p: DVec3) -> f64 {
        self.scene.obstacles.iter().map(|o| query::signed_distance(p, o)).fold(query::ground_distance(p), f64::min)
    }

    /// The height of the tallest obstacle top over the ground point `xy`
    /// (0 where there is none): a ray cast straight down from high above.
    pub fn top_height(&self, xy: DVec2, scratch: &mut Scratch) -> f64 {
        const FROM: f64 = 1.0e4;
        let origin = xy.extend(FROM);
        let mut top = 0.0f64;
        let obstacles = &self.scene.obstacles;
        self.index.for_each_in_rect(xy, xy, &mut scratch.visited, |k| {
            if let Some(t) = query::ray_hit(origin, DVec3::NEG_Z, &obstacles[k as usize]) {
                top = top.max(FROM - t);
            }
        });
        top
    }

    /// The camera's per-pixel depth image from `pos` with heading `yaw`
    /// (`sensor::pixel`), into `out` (width × height, row-major).
    pub fn depth_image(&self, camera: &DepthCamera, pos: DVec3, yaw: f64, scratch: &mut Scratch, out: &mut [f64]) {
        camera.depth_image(&self.solids, &self.scene.obstacles, &self.index, pos, yaw, &mut scratch.pixel, out);
    }

    /// Band risks seen from `pos` with heading `yaw`.
    pub fn band_risks(&self, camera: &DepthCamera, pos: DVec3, yaw: f64, scratch: &mut Scratch, out: &mut [f64]) {
        camera.band_risks(&self.solids, &self.index, pos, yaw, &mut scratch.sensor, out);
    }
}
