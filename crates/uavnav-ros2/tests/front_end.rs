//! The node's front end against the simulator: the env's own depth image,
//! sent as a ROS image of the trained camera, gives the env's observation;
//! a finer, wider camera's image is resampled as a brute-force reference
//! resamples it; cameras that cannot stand in for the trained one are
//! refused, and images that disagree with their header are dropped.

use glam::DVec3;
use uavnav_ros2::camera::{Intrinsics, Reprojection};
use uavnav_ros2::depth_image::decode;
use uavnav_ros2::front_end::{Estimate, FrontEnd};
use uavnav_ros2::msgs::sensor::{CameraInfo, Image};
use uavnav_sim::env::Env;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

fn info_of(i: &Intrinsics) -> CameraInfo {
    CameraInfo {
        width: i.width as u32,
        height: i.height as u32,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: [i.fx, 0.0, i.cx, 0.0, i.fy, i.cy, 0.0, 0.0, 1.0],
        ..CameraInfo::default()
    }
}

fn image_32fc1(w: usize, h: usize, depth: &[f64]) -> Image {
    Image {
        width: w as u32,
        height: h as u32,
        encoding: "32FC1".into(),
        step: 4 * w as u32,
        data: depth.iter().flat_map(|&d| (d as f32).to_le_bytes()).collect(),
        ..Image::default()
    }
}

fn image_16uc1(w: usize, h: usize, depth: &[f64]) -> Image {
    let mm = |d: f64| if d.is_finite() { (d * 1000.0).round().min(65535.0) as u16 } else { 0 };
    Image {
        width: w as u32,
        height: h as u32,
        encoding: "16UC1".into(),
        step: 2 * w as u32,
        data: depth.iter().flat_map(|&d| mm(d).to_le_bytes()).collect(),
        ..Image::default()
    }
}

fn estimate(env: &UavEnv) -> Estimate {
    let t = env.telemetry().unwrap();
    let (start, goal) = (DVec3::from_array(t.start), DVec3::from_array(t.goal));
    Estimate {
        position: DVec3::from_array(t.position),
        yaw: t.yaw,
        goal,
        d0: (goal - start).truncate().length(),
        command: [t.command[0], t.command[1]],
    }
}

/// Along flown episodes of nh-center, the env's exact image as a `32FC1`
/// image of the trained camera gives the env's observation, every
/// component; as `16UC1` millimetres, within the millimetre's share of the
/// range in the band risks.
#[test]
fn the_envs_own_image_gives_the_envs_observation() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let cam = cfg.camera;
    let info = info_of(&Intrinsics::of_camera(&cam));
    let mut front = FrontEnd::new(&cfg.task, &cam, &info).unwrap();
    let mut obs = vec![0.0f32; env.spec().obs_dim];
    let mut checked = 0;
    for seed in 0..4u64 {
        env.reset(Some(seed));
        for k in 0..40 {
            let img = env.depth_image().unwrap();
            let s = estimate(&env);
            front.observe(&image_32fc1(img.width, img.height, &img.depth), &s, &mut obs).unwrap();
            let want = env.observation();
            for (i, (a, b)) in obs.iter().zip(want).enumerate() {
                assert!((a - b).abs() <= 1e-6, "seed {seed} step {k}: component {i}: {a} vs {b}");
            }
            front.observe(&image_16uc1(img.width, img.height, &img.depth), &s, &mut obs).unwrap();
            for (i, (a, b)) in obs.iter().zip(want).enumerate().take(cam.bands) {
                assert!((a - b).abs() <= 0.5e-3 / cam.range as f32 + 1e-6, "16UC1: component {i}: {a} vs {b}");
            }
            checked += 1;
            let a = [((k as f32) * 0.37).sin(), 0.1, ((k as f32) * 0.21).cos()];
            if env.step(&a).unwrap().terminated {
                break;
            }
        }
    }
    assert!(checked > 60, "only {checked} states checked");
}

/// A brute-force reference of the resampling: each trained pixel is the
/// minimum over the camera pixels whose ray lies within its edges, or, if
/// none does, the camera pixel nearest its centre's ray.
fn reference(src: &Intrinsics, depth: &[f64], cam: &DepthCamera) -> Vec<f64> {
    let p = cam.pinhole();
    let (th, tv) = (p.tan_half_h(), p.tan_half_v());
    let (w, h) = (cam.width, cam.height);
    let mut out = vec![f64::INFINITY; w * h];
    for r in 0..h {
        let (y0, y1) = (tv * (2.0 * r as f64 / h as f64 - 1.0), tv * (2.0 * (r + 1) as f64 / h as f64 - 1.0));
        for c in 0..w {
            let (x0, x1) = (th * (2.0 * c as f64 / w as f64 - 1.0), th * (2.0 * (c + 1) as f64 / w as f64 - 1.0));
            let mut best: Option<f64> = None;
            let mut nearest = (f64::INFINITY, 0);
            let (xc, yc) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
            for j in 0..src.height {
                let y = (j as f64 - src.cy) / src.fy;
                for i in 0..src.width {
                    let x = (i as f64 - src.cx) / src.fx;
                    let d = depth[j * src.width + i];
                    if x >= x0 && x < x1 && y >= y0 && y < y1 {
                        best = Some(best.map_or(d, |b| b.min(d)));
                    }
                    let e = (x - xc).powi(2) * src.fx * src.fx + (y - yc).powi(2) * src.fy * src.fy;
                    if e < nearest.0 {
                        nearest = (e, j * src.width + i);
                    }
                }
            }
            out[r * w + c] = best.unwrap_or(depth[nearest.1]);
        }
    }
    out
}

/// Cameras finer and wider, and coarser, than the trained one, with their
/// principal points off the middle: the resampling equals the brute-force
/// reference pixel for pixel; the finer camera's band risks, from our own
/// renderer at the same pose, are at least the trained camera's (it sees
/// at least as near in each band's footprint) and close to them.
#[test]
fn other_cameras_are_resampled_as_a_brute_force_reference_does() {
    let cfg = ScenarioConfig::builtin("nh-center").unwrap();
    let cam = cfg.camera;
    let mut env = UavEnv::new(&cfg).unwrap();
    env.reset(Some(3));
    for _ in 0..15 {
        env.step(&[0.3, 0.0, 0.2]).unwrap();
    }
    let s = env.snapshot();
    let world = env.world();
    let view = uavnav_sim::world::View { pos: DVec3::from_array(s.pos), yaw: s.yaw, t: s.time };
    for (w, h, hfov) in [(240usize, 150usize, 110.0f64), (36, 30, 120.0)] {
        let fine = DepthCamera { width: w, height: h, hfov_deg: hfov, ..cam };
        let mut depth = vec![0.0; w * h];
        world.depth_image(&fine, view, &mut uavnav_sim::world::Scratch::default(), &mut depth);
        // Off-centre principal points: shifted by a few pixels.
        let mut src = Intrinsics::of_camera(&fine);
        src.cx += 2.5;
        src.cy -= 1.5;
        let rep = Reprojection::new(src, &cam).unwrap();
        let mut got = vec![0.0; cam.width * cam.height];
        rep.apply(&depth, &mut got);
        let want = reference(&src, &depth, &cam);
        assert_eq!(got, want, "{w}x{h}");
    }
    // The finer camera, centred: risks at least the trained camera's.
    let fine = DepthCamera { width: 450, height: 300, hfov_deg: 100.0, ..cam };
    let mut depth = vec![0.0; 450 * 300];
    world.depth_image(&fine, view, &mut uavnav_sim::world::Scratch::default(), &mut depth);
    let mut front = FrontEnd::new(&cfg.task, &cam, &info_of(&Intrinsics::of_camera(&fine))).unwrap();
    let mut obs = vec![0.0f32; env.spec().obs_dim];
    let st =
        Estimate { position: view.pos, yaw: view.yaw, goal: DVec3::new(50.0, 0.0, 5.0), d0: 50.0, command: [0.0; 2] };
    front.observe(&image_32fc1(450, 300, &depth), &st, &mut obs).unwrap();
    let trained = env.telemetry().unwrap().risks;
    for (b, (&fine, &t)) in front.risks().iter().zip(&trained).enumerate() {
        assert!(fine >= t - 1e-9 && fine - t < 0.05, "band {b}: {fine} against {t}");
    }
}

/// By hand: the trained camera is 90° across and 2·atan(tan 45° · 60/90) =
/// 67.4° down; a camera 80° across, or one of the same width but a shorter
/// image, is narrower and refused, naming both; a distorted image, a zero
/// focal length and an oversized image are refused too.
#[test]
fn cameras_that_cannot_stand_in_are_refused() {
    let cam = DepthCamera::default();
    let narrow = Intrinsics::of_camera(&DepthCamera { hfov_deg: 80.0, ..cam });
    let e = Reprojection::new(narrow, &cam).unwrap_err().to_string();
    assert!(e.contains("-40.0° to 40.0° across") && e.contains("(±45.0° across, ±33.7° down)"), "{e}");
    let short = Intrinsics::of_camera(&DepthCamera { height: 50, ..cam });
    assert!(Reprojection::new(short, &cam).unwrap_err().to_string().contains("narrower than the policy's"));
    let wide = Intrinsics::of_camera(&DepthCamera { hfov_deg: 100.0, height: 80, ..cam });
    assert!(Reprojection::new(wide, &cam).is_ok());
    let info = info_of(&Intrinsics::of_camera(&cam));
    let refused = |i: CameraInfo, needle: &str| {
        let e = Intrinsics::from_camera_info(&i).unwrap_err().to_string();
        assert!(e.contains(needle), "{e}");
    };
    refused(CameraInfo { d: vec![0.1, 0.0, 0.0, 0.0, 0.0], ..info.clone() }, "expected a rectified image");
    let mut k = info.k;
    k[0] = 0.0;
    refused(CameraInfo { k, ..info.clone() }, "fx, fy > 0");
    k[0] = f64::NAN;
    refused(CameraInfo { k, ..info.clone() }, "finite entries");
    refused(CameraInfo { width: 100_000, ..info.clone() }, "expected sides from 1 to 8192");
}

/// Images whose size disagrees with their header, or with the camera
/// info, are dropped; no measurement (0, NaN) reads as nothing seen (∞);
/// big-endian and padded rows are read as such.
#[test]
fn images_that_disagree_with_their_header_are_dropped() {
    let cam = Intrinsics { width: 2, height: 2, fx: 1.0, fy: 1.0, cx: 0.5, cy: 0.5 };
    let mut out = Vec::new();
    let good = image_32fc1(2, 2, &[1.0, 0.0, f64::NAN, 2.5]);
    decode(&good, &cam, &mut out).unwrap();
    assert_eq!(out, [1.0, f64::INFINITY, f64::INFINITY, 2.5]);
    let mut drop = |img: Image, needle: &str| {
        let e = decode(&img, &cam, &mut out).unwrap_err().to_string();
        assert!(e.starts_with("image dropped: ") && e.contains(needle), "{e}");
    };
    drop(Image { data: good.data[..12].to_vec(), ..good.clone() }, "12 bytes of data with step 8");
    drop(Image { step: 4, ..good.clone() }, "expected step >= 8");
    drop(Image { width: 3, ..good.clone() }, "3x2 disagrees with the camera info's 2x2");
    drop(Image { encoding: "rgb8".into(), ..good.clone() }, "expected one of 32FC1, 16UC1");
    // Rows padded to 6 bytes, big-endian millimetres.
    let data = [[0x03, 0xE8, 0x00, 0x00, 0xAA, 0xBB], [0x00, 0x01, 0x27, 0x10, 0xAA, 0xBB]].concat();
    let padded =
        Image { width: 2, height: 2, encoding: "16UC1".into(), is_bigendian: 1, step: 6, data, ..Image::default() };
    decode(&padded, &cam, &mut out).unwrap();
    assert_eq!(out, [1.0, f64::INFINITY, 0.001, 10.0]);
}

/// A policy that sees cells (a grid, an image): the env's own image gives
/// the env's rest of the state exactly, and cells that are the image's
/// pixel minima (`DepthCamera::cells_of_image`), 8 bits each — never
/// nearer than the env's exact minimum over the cell's solid angle (a
/// pixel's ray is one of the cell's directions), and more than half within two
/// levels of it (the bottom rows, where the ground is, differ most).
#[test]
fn a_policy_that_sees_cells_gets_the_images_pixel_minima() {
    use uavnav_sim::sensor::Observation;
    for (observation, cells) in [(Observation::Grid, [5, 5]), (Observation::Image, [12, 16])] {
        let mut cfg = ScenarioConfig::builtin("nh-center").unwrap();
        cfg.camera.observation = observation;
        let mut env = UavEnv::new(&cfg).unwrap();
        let cam = cfg.camera;
        let mut front = FrontEnd::new(&cfg.task, &cam, &info_of(&Intrinsics::of_camera(&cam))).unwrap();
        let n = cells[0] * cells[1];
        let mut obs = vec![0.0f32; env.spec().obs_dim];
        let (mut depths, mut want) = (vec![0.0; n], vec![0.0; n]);
        let (mut close, mut total) = (0, 0);
        env.reset(Some(3));
        for k in 0..40 {
            let img = env.depth_image().unwrap();
            front.observe(&image_32fc1(img.width, img.height, &img.depth), &estimate(&env), &mut obs).unwrap();
            cam.cells_of_image(&img.depth, cells[0], cells[1], &mut depths);
            cam.grid_features(&depths, &mut want);
            for (i, (a, b)) in obs.iter().zip(&want).enumerate() {
                assert_eq!(*a, *b as f32, "{observation:?} step {k}: cell {i}");
            }
            assert_eq!(&obs[n..], &env.observation()[n..], "the rest of the state");
            let exact = env.observation();
            for (i, (a, b)) in obs[..n].iter().zip(exact).enumerate() {
                assert!(*a >= *b - 1e-6, "{observation:?} step {k}: cell {i}: pixels {a} nearer than the exact {b}");
            }
            close += obs[..n].iter().zip(exact).filter(|(a, b)| (**a - **b).abs() <= 2.0 / 255.0).count();
            total += n;
            if env.step(&[0.3, 0.0, ((k as f32) * 0.2).sin()]).unwrap().terminated {
                break;
            }
        }
        assert!(close * 2 > total, "{observation:?}: {close} of {total} cells within two levels");
    }
}
