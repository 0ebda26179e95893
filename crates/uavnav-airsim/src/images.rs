//! `simGetImages`' images of our camera: the per-pixel depth of the same
//! ray caster the envs use, as AirSim's depth kinds (planar, perspective,
//! DepthVis) in floats or bytes, and the shaded Scene image, PNG-compressed
//! where asked (`docs/airsim.md`, Images).

use crate::frames::{to_ned, yaw_quaternion};
use crate::scene_image::{png_rgb, scene_rgb, swap_rb};
use crate::types::*;
use crate::vehicle::{nanos, Vehicle};
use uavnav_sim::sensor::DepthCamera;

/// The image `r` asks for, of `camera` on `vehicle` (`depth`: scratch).
pub fn render(
    vehicle: &mut Vehicle,
    camera: &DepthCamera,
    r: &ImageRequest,
    depth: &mut Vec<f64>,
) -> Result<ImageResponse, String> {
    let cam = *camera;
    let (w, h) = (cam.width, cam.height);
    depth.resize(w * h, 0.0);
    vehicle.depth_image(&cam, depth);
    let planar: &[f64] = depth;
    // Perspective depth: along each pixel's ray, |ray| = √(1 + u² + v²) per unit of planar depth.
    let lens = cam.pinhole();
    let perspective = |i: usize| {
        let (u, v) = (lens.column_u(i % w), lens.row_v(i / w));
        planar[i] * (1.0 + u * u + v * v).sqrt()
    };
    let mut resp = ImageResponse {
        image_data_uint8: Vec::new(),
        image_data_float: Vec::new(),
        camera_position: to_ned(vehicle.pos),
        camera_orientation: yaw_quaternion(vehicle.yaw),
        time_stamp: nanos(vehicle.t),
        message: String::new(),
        pixels_as_float: r.pixels_as_float,
        compress: r.compress,
        width: w as i64,
        height: h as i64,
        image_type: r.image_type,
    };
    if r.image_type == image_type::SCENE {
        if r.pixels_as_float {
            return Err("simGetImages: a Scene image is bytes: pixels_as_float must be False".into());
        }
        let rgb = scene_rgb(&cam, vehicle.pos, vehicle.yaw, planar);
        // Uncompressed, AirSim's channels are B, G, R; its PNG is RGB.
        resp.image_data_uint8 = if r.compress { png_rgb(&rgb, w, h)? } else { swap_rb(rgb) };
        return Ok(resp);
    }
    // The depth kinds, in metres: DepthVis shows the planar depth.
    let metres: Vec<f64> = match r.image_type {
        image_type::DEPTH_PLANAR | image_type::DEPTH_VIS => planar.to_vec(),
        image_type::DEPTH_PERSPECTIVE => (0..w * h).map(perspective).collect(),
        t => {
            return Err(format!(
                "simGetImages: image_type {t} is not served: Scene (0), DepthPlanar (1), DepthPerspective (2), DepthVis (3)"
            ))
        }
    };
    let unit = |d: f64| (d / cam.range).clamp(0.0, 1.0);
    match (r.pixels_as_float, r.image_type == image_type::DEPTH_VIS) {
        // Floats: metres, or DepthVis's 0 (near) to 1 (the range).
        (true, false) => resp.image_data_float = metres.iter().map(|&d| d as f32).collect(),
        (true, true) => resp.image_data_float = metres.iter().map(|&d| unit(d) as f32).collect(),
        (false, _) => {
            // Bytes: near black, the range white, three equal channels.
            let px: Vec<u8> = metres.iter().flat_map(|&d| [(255.0 * unit(d)).round() as u8; 3]).collect();
            resp.image_data_uint8 = if r.compress { png_rgb(&px, w, h)? } else { px };
        }
    }
    Ok(resp)
}
