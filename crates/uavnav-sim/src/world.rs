//! The runtime form of a scene: obstacles behind a grid index, prepared for
//! the camera, with the scene-level queries the task needs. Queries that
//! see moving obstacles take the episode time `t` at which to place them.

use crate::geometry::index::Visited;
use crate::geometry::sweep::{self, Flight};
use crate::geometry::{query, GridIndex, Primitive};
use crate::scene::Scene;
use crate::sensor::{CellScratch, DepthCamera, MountedScratch, Obstacles, PixelScratch, SensorScratch, Solid, Solids};
use glam::{DQuat, DVec2, DVec3};

/// Grid cell side in metres: a few obstacles per cell in nh-center.
const CELL: f64 = 8.0;

#[derive(Clone, Debug)]
pub struct World {
    pub scene: Scene,
    solids: Vec<Solid>,
    index: GridIndex,
}

/// Where the camera is and when: its position, heading (yaw, rad) and the
/// episode time `t` (s) at which moving obstacles are placed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    pub pos: DVec3,
    pub yaw: f64,
    pub t: f64,
}

/// Scratch space for world queries, one per environment.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub sensor: SensorScratch,
    pub pixel: PixelScratch,
    pub mounted: MountedScratch,
    pub cells: CellScratch,
    visited: Visited,
    /// The movers placed at the instant of the current query, as the
    /// level camera's solids and as primitives.
    moving: Vec<Solid>,
    placed: Vec<Primitive>,
    /// A shuttle's turns within a period (`sweep`).
    turns: Vec<f64>,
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
        query::ground_distance(p).min(self.obstacle_clearance(p, radius, scratch))
    }

    /// Distance from `p` to the nearest fixed obstacle's surface, the ground
    /// not counted (a vehicle that may land: `uavnav-airsim`), exact when
    /// it is below `radius`; otherwise some value `>= radius`.
    pub fn obstacle_clearance(&self, p: DVec3, radius: f64, scratch: &mut Scratch) -> f64 {
        let mut best = f64::INFINITY;
        let r = DVec2::splat(radius);
        let obstacles = &self.scene.obstacles;
        self.index.for_each_in_rect(p.truncate() - r, p.truncate() + r, &mut scratch.visited, |k| {
            best = best.min(query::signed_distance(p, &obstacles[k as usize]));
        });
        best
    }

    /// The crash test's distance over one control period: from the UAV at
    /// the flight's end to the nearest fixed obstacle or the ground (as
    /// [`World::clearance`]), and to every mover over the whole period
    /// (`geometry::sweep`), exact when below `radius`.
    pub fn clearance_during(&self, flight: &Flight, radius: f64, scratch: &mut Scratch) -> f64 {
        let mut best = self.clearance(flight.p1, radius, scratch);
        for m in &self.scene.movers {
            best = best.min(sweep::closest_approach(m, flight, radius, &mut scratch.turns));
        }
        best
    }

    /// The crash test's distance over a period of `dt` from `p0` flown as
    /// the polyline `path` (one point per equal substep, from time `t0`):
    /// exact when below `radius`, as [`World::clearance_during`] of each
    /// substep. It does not query each: the clearance is 1-Lipschitz, so if
    /// the start and the end are both farther than `radius` plus the path's
    /// length L (2L for the end, whose movers are swept along the chord,
    /// which a substep's point is within 2L of), no substep came closer.
    pub fn clearance_along(
        &self,
        p0: DVec3,
        path: &[DVec3],
        t0: f64,
        dt: f64,
        radius: f64,
        scratch: &mut Scratch,
    ) -> f64 {
        let Some(&p1) = path.last() else { return self.clearance(p0, radius, scratch) };
        let mut length = 0.0;
        let mut from = p0;
        for &p in path {
            length += (p - from).length();
            from = p;
        }
        // Queried at the widened radius, each value is exact below it and
        // the true one is above it otherwise: `min(value, wide)` bounds the
        // true clearance from below.
        let wide = radius + 2.0 * length;
        let chord = Flight { p0, p1, t0, dt };
        let end = self.clearance_during(&chord, wide, scratch).min(wide);
        let start = self.clearance(p0, wide, scratch).min(wide);
        if start - length > radius && end - 2.0 * length > radius {
            return end;
        }
        let h = dt / path.len() as f64;
        let mut best = f64::INFINITY;
        let mut from = p0;
        for (i, &p) in path.iter().enumerate() {
            let flight = Flight { p0: from, p1: p, t0: t0 + i as f64 * h, dt: h };
            best = best.min(self.clearance_during(&flight, radius, scratch));
            from = p;
        }
        best
    }

    /// Exact distance to the nearest obstacle surface or ground at episode
    /// time `t` (movers placed at `t`), by checking every obstacle (for
    /// validation and tests, not the hot path).
    pub fn clearance_exact(&self, p: DVec3, t: f64) -> f64 {
        let fixed = self.scene.obstacles.iter().map(|o| query::signed_distance(p, o));
        let moving = self.scene.movers.iter().map(|m| query::signed_distance(p, &m.at(t)));
        fixed.chain(moving).fold(query::ground_distance(p), f64::min)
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

    /// The camera's per-pixel depth image from `pos` with heading `yaw` at
    /// episode time `t` (`sensor::pixel`), into `out` (width × height,
    /// row-major).
    pub fn depth_image(&self, camera: &DepthCamera, view: View, scratch: &mut Scratch, out: &mut [f64]) {
        let moving = self.movers_at(view.t, &mut scratch.moving);
        let solids = Solids { fixed: &self.solids, index: &self.index, moving };
        camera.depth_image(solids, view.pos, view.yaw, &mut scratch.pixel, out);
    }

    /// The depth image of a camera fixed to the body, at `view.pos` with
    /// attitude `q` (camera FLU → world; `sensor::mounted`), into `out`.
    pub fn mounted_depth_image(
        &self,
        camera: &DepthCamera,
        view: View,
        q: DQuat,
        scratch: &mut Scratch,
        out: &mut [f64],
    ) {
        scratch.placed.clear();
        scratch.placed.extend(self.scene.movers.iter().map(|m| m.at(view.t)));
        let obstacles = Obstacles { fixed: &self.scene.obstacles, index: &self.index, moving: &scratch.placed };
        camera.mounted_depth_image(obstacles, view.pos, q, &mut scratch.mounted, out);
    }

    /// Band risks seen from `pos` with heading `yaw` at episode time `t`.
    pub fn band_risks(&self, camera: &DepthCamera, view: View, scratch: &mut Scratch, out: &mut [f64]) {
        let moving = self.movers_at(view.t, &mut scratch.moving);
        let solids = Solids { fixed: &self.solids, index: &self.index, moving };
        camera.band_risks(solids, view.pos, view.yaw, &mut scratch.sensor, out);
    }

    /// The nearest depth in each cell of a `rows × cols` grid over the
    /// level camera's image at `view` (`sensor::cells`), row-major into `out`.
    pub fn cell_minima(
        &self,
        camera: &DepthCamera,
        view: View,
        (rows, cols): (usize, usize),
        scratch: &mut Scratch,
        out: &mut [f64],
    ) {
        let moving = self.movers_at(view.t, &mut scratch.moving);
        let solids = Solids { fixed: &self.solids, index: &self.index, moving };
        camera.cell_minima(solids, view.pos, view.yaw, rows, cols, &mut scratch.cells, out);
    }

    /// The movers as the camera sees them at time `t`, placed in `buf`.
    fn movers_at<'a>(&self, t: f64, buf: &'a mut Vec<Solid>) -> &'a [Solid] {
        buf.clear();
        buf.extend(self.scene.movers.iter().map(|m| Solid::from(&m.at(t))));
        buf
    }
}
