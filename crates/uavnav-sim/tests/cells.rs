//! The cell-minimum query (`sensor::cells`) against rays and by hand: in
//! random scenes, no ray cast through a cell (the brute-force caster of
//! `common`, on a camera of 60 or 90 pixels across a cell) sees anything
//! nearer than the cell's exact minimum, and rays around the cell meet
//! something within their spacing of it; a 0.1 m pole 10 m ahead, which the trained camera's rays
//! miss, is found at 9.95 m, and the ground at the bottom row's slope.

use glam::{DVec2, DVec3};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_sim::geometry::query::{ray_hit, ray_hit_ground};
use uavnav_sim::geometry::{Cylinder, OrientedBox, Primitive, Sphere};
use uavnav_sim::scene::{GoalSpec, Scene, Workspace};
use uavnav_sim::sensor::{CameraRows, DepthCamera};
use uavnav_sim::world::{Scratch, View, World};

mod common;

fn world_of(obstacles: Vec<Primitive>) -> World {
    World::new(Scene {
        name: "cells".into(),
        workspace: Workspace { x: [-40.0, 40.0], y: [-40.0, 40.0], z: [0.0, 30.0] },
        start: DVec3::new(0.0, 0.0, 5.0),
        start_yaw: 0.0,
        goal: GoalSpec::Fixed { position: DVec3::new(30.0, 0.0, 5.0) },
        obstacles,
        movers: Vec::new(),
    })
}

fn cells(world: &World, cam: &DepthCamera, grid: (usize, usize), pos: DVec3, yaw: f64) -> Vec<f64> {
    let mut out = vec![0.0; grid.0 * grid.1];
    world.cell_minima(cam, View { pos, yaw, t: 0.0 }, grid, &mut Scratch::default(), &mut out);
    out
}

/// The least depth of the rays of a camera `per` pixels across a cell over
/// the same field of view (the same aspect ratio), cell by cell.
fn ray_minima(cam: &DepthCamera, grid: (usize, usize), per: usize, world: &World, pos: DVec3, yaw: f64) -> Vec<f64> {
    let (rows, cols) = grid;
    let width = cols * per;
    let height = width * cam.height / cam.width;
    let fine = DepthCamera { width, height, ..*cam };
    // The grid covers the rows read, in equal cells of whole pixels.
    let per_row = fine.rows_read() / rows;
    assert_eq!(per_row * rows, fine.rows_read(), "choose `per` so that cells are whole pixels");
    let (s, c) = yaw.sin_cos();
    let axes = [DVec3::new(c, s, 0.0), DVec3::new(s, -c, 0.0), DVec3::Z];
    let image = common::reference_image(&fine, &world.scene.obstacles, pos, axes);
    let mut out = vec![f64::INFINITY; rows * cols];
    for row in 0..rows * per_row {
        for col in 0..width {
            let k = (row / per_row) * cols + col / per;
            out[k] = out[k].min(image[row * width + col]);
        }
    }
    out
}

/// The least depth of `n × n` rays over each cell widened by two rays'
/// spacing on every side (so that a surface the cell's minimum lies on is
/// met by rays around that point, whatever the cell's edge cuts off).
fn widened_ray_minima(
    cam: &DepthCamera,
    grid: (usize, usize),
    n: usize,
    world: &World,
    pos: DVec3,
    yaw: f64,
) -> Vec<f64> {
    let (s, c) = yaw.sin_cos();
    let (fwd, right) = (DVec3::new(c, s, 0.0), DVec3::new(s, -c, 0.0));
    let mut out = Vec::new();
    for k in 0..grid.0 * grid.1 {
        let cell = cam.cell(grid.0, grid.1, k / grid.1, k % grid.1);
        let (du, dv) = ((cell.u1 - cell.u0) / n as f64, (cell.v1 - cell.v0) / n as f64);
        let mut best = cam.range;
        for i in 0..=n + 4 {
            for j in 0..=n + 4 {
                let u = cell.u0 + du * (i as f64 - 2.0);
                let v = cell.v0 + dv * (j as f64 - 2.0);
                let dir = fwd + right * u + DVec3::Z * v;
                let mut d = ray_hit_ground(pos, dir).unwrap_or(f64::INFINITY);
                for o in &world.scene.obstacles {
                    d = d.min(ray_hit(pos, dir, o).unwrap_or(f64::INFINITY));
                }
                best = best.min(d);
            }
        }
        out.push(best);
    }
    out
}

fn random_obstacle(rng: &mut Xoshiro256PlusPlus) -> Primitive {
    let c = DVec2::new(rng.random_range(1.0..16.0), rng.random_range(-12.0..12.0));
    match rng.random_range(0..3) {
        0 => {
            let z0: f64 = if rng.random_bool(0.6) { 0.0 } else { rng.random_range(0.0..9.0) };
            let half = DVec2::new(rng.random_range(0.3..3.0), rng.random_range(0.3..3.0));
            Primitive::Box(OrientedBox::upright(
                c,
                half,
                z0,
                z0 + rng.random_range(0.5..8.0),
                rng.random_range(-3.2..3.2),
            ))
        }
        1 => {
            let z0: f64 = if rng.random_bool(0.6) { 0.0 } else { rng.random_range(0.0..9.0) };
            Primitive::Cylinder(Cylinder {
                center: c,
                radius: rng.random_range(0.3..2.5),
                z_min: z0,
                z_max: z0 + rng.random_range(0.5..10.0),
            })
        }
        _ => Primitive::Sphere(Sphere {
            center: DVec3::new(c.x, c.y, rng.random_range(0.0..10.0)),
            radius: rng.random_range(0.3..3.0),
        }),
    }
}

/// No ray through the cell is nearer than its exact minimum, and rays
/// around the cell meet something within what their spacing allows of it
/// (at most 0.01 in slope: ≤ 0.35 m at the range for a surface seen at a
/// slant) — rays inside alone can miss a sliver the cell's edge cuts off.
#[test]
fn no_ray_is_nearer_than_the_cell_minimum_and_the_nearest_is_close() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(36);
    for case in 0..60 {
        let n = rng.random_range(1..6);
        let obstacles: Vec<Primitive> = (0..n).map(|_| random_obstacle(&mut rng)).collect();
        let world = world_of(obstacles);
        let rows = if case % 3 == 0 { CameraRows::AboveHorizon } else { CameraRows::All };
        let cam = DepthCamera { rows, ..DepthCamera::default() };
        let (grid, per) = [((5, 5), 60), ((3, 4), 90), ((6, 9), 60)][case % 3];
        let pos = DVec3::new(rng.random_range(-2.0..0.0), rng.random_range(-2.0..2.0), rng.random_range(1.0..8.0));
        let yaw = rng.random_range(-0.6..0.6);
        let exact = cells(&world, &cam, grid, pos, yaw);
        let inside = ray_minima(&cam, grid, per, &world, pos, yaw);
        let around = widened_ray_minima(&cam, grid, 40, &world, pos, yaw);
        for (k, e) in exact.iter().enumerate() {
            let (r, w) = (inside[k], around[k]);
            assert!(*e <= r + 1e-9, "case {case}, cell {k}: exact {e} beyond the ray minimum {r}");
            assert!(w <= e + 0.35, "case {case}, cell {k}: exact {e}, but the nearest ray around the cell {w}");
        }
    }
}

/// By hand: a pole of radius 0.05 m 10 m ahead of a camera at 5 m (90°
/// across, 90 × 60, slopes ±1 across and ±2/3 down): in a 5 × 5 grid the
/// middle column's cells find it at 10 − 0.05 = 9.95 m, but the bottom
/// row, which meets the ground at 5 / (2/3) = 7.5 m; the row above the
/// bottom meets the ground at 5 / 0.4 = 12.5 m, the rows higher beyond the
/// range. The camera's own rays, 0.022 apart in slope at the middle
/// (0.22 m at 10 m), pass either side of it: above the horizon, where the
/// ground does not hide it, the band minimum sees nothing.
#[test]
fn a_thin_pole_is_found_where_the_rays_miss_it() {
    let pole = Primitive::Cylinder(Cylinder { center: DVec2::new(10.0, 0.0), radius: 0.05, z_min: 0.0, z_max: 10.0 });
    let world = world_of(vec![pole]);
    let cam = DepthCamera::default();
    let pos = DVec3::new(0.0, 0.0, 5.0);
    let got = cells(&world, &cam, (5, 5), pos, 0.0);
    for row in 0..5 {
        for col in 0..5 {
            let want = match (row, col) {
                (4, _) => 7.5,
                (_, 2) => 9.95,
                (3, _) => 12.5,
                _ => cam.range,
            };
            let d = got[row * 5 + col];
            assert!((d - want).abs() < 1e-9, "cell ({row}, {col}): {d}, expected {want}");
        }
    }
    let above = DepthCamera { rows: CameraRows::AboveHorizon, ..cam };
    let mut risks = vec![0.0; cam.bands];
    world.band_risks(&above, View { pos, yaw: 0.0, t: 0.0 }, &mut Scratch::default(), &mut risks);
    assert_eq!(risks, vec![0.0; cam.bands], "the rays saw the pole");
    let got = cells(&world, &above, (2, 5), pos, 0.0);
    assert!((got[2] - 9.95).abs() < 1e-9 && (got[7] - 9.95).abs() < 1e-9, "{got:?}");
}

/// By hand: a ball of radius 1 m centred 8 m ahead and 3 m above the
/// camera: the cell that holds the direction of its nearest point (7 m
/// ahead, slope 3/7) finds 8 − 1 = 7 m; in the cell below, that point is
/// above the pyramid, so the minimum is on the pyramid's top face.
#[test]
fn a_ball_is_met_at_its_nearest_point_or_on_a_face() {
    let ball = Primitive::Sphere(Sphere { center: DVec3::new(8.0, 0.0, 8.0), radius: 1.0 });
    let world = world_of(vec![ball]);
    let cam = DepthCamera { rows: CameraRows::AboveHorizon, ..DepthCamera::default() };
    let pos = DVec3::new(0.0, 0.0, 5.0);
    // Above the horizon, 2 rows: the top one (v from 1/3 to 2/3) holds the
    // centre's direction (3/8 = 0.375).
    let got = cells(&world, &cam, (2, 5), pos, 0.0);
    assert!((got[2] - 7.0).abs() < 1e-9, "{}", got[2]);
    // The lower row (v ≤ 1/3): the least f on the ball with h ≤ f/3,
    // from the plane h = f/3 at distance (8/3 − 3)/√(1 + 1/9) from the centre.
    let s = (1.0f64 + 1.0 / 9.0).sqrt();
    let d = (8.0 / 3.0 - 3.0) / s;
    let rho = (1.0 - d * d).sqrt();
    let a_center = (8.0 + 3.0 / 3.0) / s;
    let want = (a_center - rho) / s;
    assert!((got[7] - want).abs() < 1e-9, "{} vs {want}", got[7]);
}

/// By hand: a cylinder of radius 2 m whose centre is 2.3 m ahead and 1.5 m
/// to the right: its nearest point (0.3 m ahead, slope 5) is far outside
/// the middle column (slopes ±0.2), which meets it first where its right
/// edge r = 0.2 f enters the disc: (f − 2.3)² + (0.2 f − 1.5)² = 4, i.e.
/// 1.04 f² − 5.2 f + 3.54 = 0, f = (5.2 − √(5.2² − 4·1.04·3.54)) / 2.08.
#[test]
fn a_near_cylinder_is_met_where_the_cells_edge_enters_it() {
    let side = Primitive::Cylinder(Cylinder { center: DVec2::new(2.3, -1.5), radius: 2.0, z_min: 0.0, z_max: 10.0 });
    let world = world_of(vec![side]);
    let got = cells(&world, &DepthCamera::default(), (5, 5), DVec3::new(0.0, 0.0, 5.0), 0.0);
    let want = (5.2 - (5.2f64 * 5.2 - 4.0 * 1.04 * 3.54).sqrt()) / 2.08;
    assert!((got[12] - want).abs() < 1e-9, "{} vs {want}", got[12]);
}

/// The grid observation in the env (`camera.observation = "grid"`): the 25
/// cells, then Eq. 13's five components; each cell is the world's cell
/// minimum at the env's pose over the range in 256 levels, the rest is the
/// band env's state along the same flight (what the policy sees does not
/// change the task), and the names say which is which.
#[test]
fn the_grid_observation_is_the_cells_then_the_state() {
    use uavnav_sim::env::Env;
    use uavnav_sim::sensor::Observation;
    use uavnav_sim::uav_env::UavEnv;
    let bands_cfg = uavnav_sim::ScenarioConfig::builtin("nh-center").unwrap();
    let mut grid_cfg = bands_cfg.clone();
    grid_cfg.camera.observation = Observation::Grid;
    let (mut bands, mut grid) = (UavEnv::new(&bands_cfg).unwrap(), UavEnv::new(&grid_cfg).unwrap());
    assert_eq!((bands.spec().obs_dim, grid.spec().obs_dim), (10, 30));
    assert_eq!(&grid.spec().obs_names[..2], ["d_r0_c0", "d_r0_c1"]);
    assert_eq!(&grid.spec().obs_names[24..], ["d_r4_c4", "d_xy", "dz", "dpsi", "v_xy", "v_z"]);
    let cam = grid_cfg.camera;
    let mut seen_near = false;
    for seed in 0..3u64 {
        bands.reset(Some(seed));
        grid.reset(Some(seed));
        for k in 0..60 {
            let (pos, yaw) = grid.pose();
            let mut cells = vec![0.0; 25];
            let view = View { pos, yaw, t: grid.time() };
            grid.world().cell_minima(&cam, view, (5, 5), &mut Scratch::default(), &mut cells);
            let obs = grid.observation();
            for (i, d) in cells.iter().enumerate() {
                let want = ((255.0 * d.min(cam.range) / cam.range).round() / 255.0) as f32;
                assert_eq!(obs[i], want, "seed {seed}, step {k}, cell {i}");
                seen_near |= *d < 0.5 * cam.range;
            }
            assert_eq!(&obs[25..], &bands.observation()[5..], "seed {seed}, step {k}");
            let action = [0.4, 0.1 * (k % 3) as f32 - 0.1, 0.3];
            let (a, b) = (bands.step(&action).unwrap(), grid.step(&action).unwrap());
            assert_eq!(a.terms, b.terms);
            if a.terminated || a.truncated {
                break;
            }
        }
    }
    assert!(seen_near, "the flights never came near anything: a weak test");
}

/// The cells of an image (the ROS 2 node's and AirSim's, where no world is
/// queried): each cell the least depth of the pixels whose centres lie in
/// its slopes, against a brute force that tests every pixel centre's
/// position (exactly, in whole numbers: (2j + 1)/(2W) against the cell's
/// bounds c/cols) for every cell; over grids that divide the image and
/// grids that do not, both row settings.
#[test]
fn the_cells_of_an_image_are_its_pixel_minima() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(21);
    for rows_setting in [CameraRows::All, CameraRows::AboveHorizon] {
        let cam = DepthCamera { rows: rows_setting, ..DepthCamera::default() };
        let (w, h, r) = (cam.width, cam.height, cam.rows_read());
        let image: Vec<f64> = (0..w * h).map(|_| rng.random_range(0.5..14.9)).collect();
        for (rows, cols) in [(5, 5), (12, 16), (3, 4), (6, 9), (24, 32), (1, 1)] {
            let mut got = vec![0.0; rows * cols];
            cam.cells_of_image(&image, rows, cols, &mut got);
            for row in 0..rows {
                for col in 0..cols {
                    let inside = |k: usize, n: usize, lo: usize, parts: usize| {
                        (2 * k + 1) * parts >= 2 * n * lo && (2 * k + 1) * parts < 2 * n * (lo + 1)
                    };
                    let mut want = cam.range;
                    for i in (0..r).filter(|&i| inside(i, r, row, rows)) {
                        for j in (0..w).filter(|&j| inside(j, w, col, cols)) {
                            want = want.min(image[i * w + j]);
                        }
                    }
                    assert!(want < cam.range || rows * cols == 1, "cell ({row}, {col}) of {rows}×{cols} has no pixel");
                    assert_eq!(got[row * cols + col], want, "{rows}×{cols}, {rows_setting:?}: cell ({row}, {col})");
                }
            }
        }
    }
}
