//! Thin obstacles (issue 36): which observation keeps a pole of radius
//! 0.05–0.15 m straight ahead, to what distance, by hand — and the map
//! that has them (`nh-center-thin`).
//!
//! The camera (90 columns over 90°) casts its two middle rays at slopes
//! ±1/90 from the axis; a ray at angle θ passes a pole of radius r centred
//! on the axis at distance d when d·sin θ > r, so the band risks of Eq. 7
//! (and the pixel sensor, the same rays) lose the pole beyond
//! d = r / sin(atan(1/90)) ≈ 90·r: 4.5 m for r = 0.05, 9 m for 0.1, 13.5 m
//! for 0.15. The exact cell minima of a grid or an image find it at d − r
//! out to the range, whatever its width.

use glam::{DVec2, DVec3};
use uavnav_sim::env_options::Maps;
use uavnav_sim::geometry::{Cylinder, Primitive};
use uavnav_sim::registry::{EnvOptions, Scenario};
use uavnav_sim::sensor::{CameraRows, DepthCamera};
use uavnav_sim::world::{Scratch, View, World};

mod common;

#[test]
fn which_observations_keep_a_thin_pole_and_to_what_distance() {
    // Above the horizon only, so that the ground never stands in for the pole.
    let cam = DepthCamera { rows: CameraRows::AboveHorizon, ..DepthCamera::default() };
    assert_eq!((cam.width, cam.hfov_deg, cam.range), (90, 90.0, 15.0));
    let theta = (1.0f64 / 90.0).atan();
    let pos = DVec3::new(0.0, 0.0, 5.0);
    let view = View { pos, yaw: 0.0, t: 0.0 };
    let mut seen_to = Vec::new();
    for r in [0.05, 0.10, 0.15] {
        let reach = r / theta.sin();
        let mut farthest_band = 0.0f64;
        for d in (2..=28).map(|k| f64::from(k) * 0.5) {
            let pole = Primitive::Cylinder(Cylinder { center: DVec2::new(d, 0.0), radius: r, z_min: 0.0, z_max: 15.0 });
            let world = World::new(common::open_scene(DVec3::new(30.0, 0.0, 5.0), vec![pole]));
            let mut scratch = Scratch::default();
            // Bands: the middle band's risk, 1 − min(d, range)/range.
            let mut risks = vec![0.0; cam.bands];
            world.band_risks(&cam, view, &mut scratch, &mut risks);
            // Pixels: the same rays, as an image (its rows above the horizon).
            let mut image = vec![0.0; cam.width * cam.height];
            world.depth_image(&cam, view, &mut scratch, &mut image);
            let nearest_pixel = image[..cam.width * cam.rows_read()].iter().copied().fold(f64::INFINITY, f64::min);
            let band_sees = risks[2] > 0.0;
            assert_eq!(
                band_sees,
                nearest_pixel < cam.range,
                "r {r}, d {d}: the bands and the pixels are the same rays"
            );
            if (d - reach).abs() > 0.05 {
                assert_eq!(band_sees, d < reach, "r {r}, d {d}: the rays reach {reach:.2} m");
            }
            if band_sees {
                farthest_band = farthest_band.max(d);
            }
            // Grid 5 × 5 and image 12 × 16: the cells holding the axis find d − r.
            for (grid, axis_cols) in [((5, 5), vec![2]), ((12, 16), vec![7, 8])] {
                let rows = grid.0.min(cam.rows_read());
                let mut cells = vec![0.0; rows * grid.1];
                world.cell_minima(&cam, view, (rows, grid.1), &mut scratch, &mut cells);
                for row in 0..rows {
                    for &c in &axis_cols {
                        let got = cells[row * grid.1 + c];
                        assert!((got - (d - r)).abs() < 1e-9, "r {r}, d {d}, grid {grid:?}: cell ({row}, {c}) {got}");
                    }
                }
            }
        }
        seen_to.push((r, farthest_band));
    }
    // The bands keep the pole to 4.5, 9 and 13.5 m (the last sample before each reach).
    assert_eq!(seen_to, vec![(0.05, 4.5), (0.10, 9.0), (0.15, 13.5)]);
}

/// `nh-center-thin` is nh-center's map and 100 poles in its streets: radius
/// 0.05–0.15 m, from the ground to 8–15 m (across the 5 m flight altitude),
/// none within 6 m of the start; the same map every time.
#[test]
fn the_thin_obstacle_map_is_nh_center_and_its_poles() {
    let thin = Scenario::resolve("nh-center-thin", &EnvOptions::default()).unwrap();
    let base = Scenario::resolve("nh-center", &EnvOptions::default()).unwrap();
    let (t, b) = (thin.uav().unwrap(), base.uav().unwrap());
    let (scene, plain) = (t.scene(t.map.seed).unwrap(), b.scene(b.map.seed).unwrap());
    assert_eq!(scene.obstacles[..plain.obstacles.len()], plain.obstacles[..], "nh-center's map, unchanged");
    let poles = &scene.obstacles[plain.obstacles.len()..];
    assert_eq!(poles.len(), 100);
    for p in poles {
        let Primitive::Cylinder(c) = p else { panic!("a pole is a cylinder: {p:?}") };
        assert!((0.05..0.15).contains(&c.radius) && c.z_min == 0.0 && (8.0..15.0).contains(&c.z_max), "{c:?}");
        assert!(c.center.length() >= 6.0, "{c:?} stands at the start");
        // In a street: within 6 m of a centre line (multiples of 40 m) across it.
        let off = |v: f64| (v - (v / 40.0).round() * 40.0).abs();
        assert!(off(c.center.x).min(off(c.center.y)) <= 5.5, "{c:?} is off the streets");
    }
    assert_eq!(t.scene(t.map.seed).unwrap(), scene, "a function of the map seed");
    // The option on nh-center gives the same map; elsewhere it is refused.
    let opts = EnvOptions { maps: Maps { poles: Some(100), ..Default::default() }, ..Default::default() };
    let set = Scenario::resolve("nh-center", &opts).unwrap();
    assert_eq!(set.uav().unwrap().scene(1).unwrap().obstacles, scene.obstacles);
    let e = Scenario::resolve("simple-avoid", &opts).unwrap_err().to_string();
    assert!(e.contains("map.poles = 100 is not allowed: expected 0 unless map.generator = \"nh-center\""), "{e}");
}
