//! AirSim's `Scene` image from our exact per-pixel depth: a plain shaded
//! picture, no textures or lights — sky where nothing is within the range,
//! the ground and the obstacles (tinted by the height of the point seen)
//! fading into the sky with distance — and PNG encoding of 8-bit images, as
//! AirSim answers `compress = True`.

use glam::DVec3;
use uavnav_sim::sensor::DepthCamera;

pub const SKY: [u8; 3] = [170, 200, 235];
const GROUND: [f64; 3] = [110.0, 125.0, 95.0];
const LOW: [f64; 3] = [150.0, 140.0, 130.0];
const HIGH: [f64; 3] = [215.0, 210.0, 200.0];
/// Heights above which obstacle points take the `HIGH` tint, metres.
const TALL: f64 = 30.0;
/// A point seen within this of z = 0 is the ground, metres.
const GROUND_EPS: f64 = 1e-6;

/// The Scene image of the camera at `pos`, `yaw`, from its planar depth
/// (`sensor::pixel`), row-major from the top, RGB.
pub fn scene_rgb(cam: &DepthCamera, pos: DVec3, yaw: f64, planar: &[f64]) -> Vec<u8> {
    let (w, h) = (cam.width, cam.height);
    let (s, c) = yaw.sin_cos();
    let (fwd, right) = (DVec3::new(c, s, 0.0), DVec3::new(s, -c, 0.0));
    let mut out = Vec::with_capacity(w * h * 3);
    let lens = cam.pinhole();
    for r in 0..h {
        let v = lens.row_v(r);
        for col in 0..w {
            let d = planar[r * w + col];
            if d >= cam.range {
                out.extend_from_slice(&SKY);
                continue;
            }
            // The point seen: planar depth along forward + u·right + v·up.
            let z = (pos + d * (fwd + right * lens.column_u(col) + DVec3::Z * v)).z;
            let base = if z <= GROUND_EPS { GROUND } else { lerp(LOW, HIGH, (z / TALL).min(1.0)) };
            let fog = d / cam.range;
            for k in 0..3 {
                out.push((base[k] + (SKY[k] as f64 - base[k]) * fog).round() as u8);
            }
        }
    }
    out
}

fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

/// Channels swapped RGB ↔ BGR (AirSim's uncompressed Scene images are BGR).
pub fn swap_rb(mut px: Vec<u8>) -> Vec<u8> {
    for p in px.chunks_exact_mut(3) {
        p.swap(0, 2);
    }
    px
}

/// A PNG file of an RGB image (`png` crate).
pub fn png_rgb(rgb: &[u8], width: usize, height: usize) -> Result<Vec<u8>, String> {
    let mut file = Vec::new();
    let mut enc = png::Encoder::new(&mut file, width as u32, height as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(rgb).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sky_ground_and_obstacles_by_hand_and_the_png_decodes_back() {
        let cam =
            DepthCamera { width: 2, height: 2, ..uavnav_sim::ScenarioConfig::builtin("nh-center").unwrap().camera };
        let pos = DVec3::new(0.0, 0.0, 5.0);
        // Row 0 looks up (v > 0): sky and a wall at 7.5 m; row 1 looks down
        // (v < 0): the ground where the ray meets z = 0.
        let v1 = cam.pinhole().row_v(1);
        let ground = pos.z / -v1;
        let img = scene_rgb(&cam, pos, 0.0, &[cam.range, 0.5 * cam.range, ground, ground]);
        assert_eq!(&img[0..3], &SKY);
        let z_wall = pos.z + 0.5 * cam.range * cam.pinhole().row_v(0);
        let t = z_wall / TALL;
        let want: Vec<u8> =
            (0..3).map(|k| ((LOW[k] + (HIGH[k] - LOW[k]) * t) * 0.5 + SKY[k] as f64 * 0.5).round() as u8).collect();
        assert_eq!(&img[3..6], &want[..]);
        let fog = ground / cam.range;
        let want: Vec<u8> = (0..3).map(|k| (GROUND[k] + (SKY[k] as f64 - GROUND[k]) * fog).round() as u8).collect();
        assert_eq!(&img[6..9], &want[..]);

        let file = png_rgb(&img, 2, 2).unwrap();
        let mut reader = png::Decoder::new(std::io::Cursor::new(file)).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height, info.color_type), (2, 2, png::ColorType::Rgb));
        assert_eq!(&buf[..info.buffer_size()], &img[..]);
        assert_eq!(swap_rb(vec![1, 2, 3]), [3, 2, 1]);
    }
}
