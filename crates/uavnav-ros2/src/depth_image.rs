//! A `sensor_msgs/Image` as depth in metres, checked against what its
//! camera info says before a byte of it is read: its size, encoding, row
//! step and data length must agree (an image whose size disagrees with its
//! header is dropped, never read past its data).

use crate::camera::Intrinsics;
use crate::msgs::sensor::Image;

/// Why an image was dropped (one line for the node's log).
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("image dropped: {0}")]
pub struct ImageError(pub String);

/// The encodings taken: `32FC1` metres, `16UC1` millimetres (REP 118).
pub const ENCODINGS: [&str; 2] = ["32FC1", "16UC1"];

/// Whether `img` is an image of `camera` that can be read: its size,
/// encoding, row step and data length agree; the bytes per pixel.
pub fn check(img: &Image, camera: &Intrinsics) -> Result<usize, ImageError> {
    let bad = |m: String| Err(ImageError(m));
    if (img.width as usize, img.height as usize) != (camera.width, camera.height) {
        return bad(format!(
            "{}x{} disagrees with the camera info's {}x{}",
            img.width, img.height, camera.width, camera.height
        ));
    }
    let bytes = match img.encoding.as_str() {
        "32FC1" => 4,
        "16UC1" | "mono16" => 2,
        e => return bad(format!("encoding {e:?} is not a depth image: expected one of {}", ENCODINGS.join(", "))),
    };
    let (w, h, step) = (camera.width, camera.height, img.step as usize);
    if step < w * bytes || img.data.len() != step * h {
        return bad(format!(
            "{} bytes of data with step {step} disagree with {w}x{h} {} (expected step >= {} and step x height bytes)",
            img.data.len(),
            img.encoding,
            w * bytes
        ));
    }
    if !img.header.stamp.is_valid() {
        return bad(format!("stamp nanosec = {} is not a time (expected below 10^9)", img.header.stamp.nanosec));
    }
    Ok(bytes)
}

/// Writes `img`'s depth in metres into `out` (row-major, ∞ where there is
/// no measurement: 0, NaN, negative or infinite), if it is an image of
/// `camera` (`check`).
pub fn decode(img: &Image, camera: &Intrinsics, out: &mut Vec<f64>) -> Result<(), ImageError> {
    let bytes = check(img, camera)?;
    let (w, h, step) = (camera.width, camera.height, img.step as usize);
    out.clear();
    out.reserve(w * h);
    let big = img.is_bigendian != 0;
    for row in img.data.chunks_exact(step) {
        for px in row[..w * bytes].chunks_exact(bytes) {
            let d = if bytes == 4 {
                let b = [px[0], px[1], px[2], px[3]];
                (if big { f32::from_be_bytes(b) } else { f32::from_le_bytes(b) }) as f64
            } else {
                let b = [px[0], px[1]];
                (if big { u16::from_be_bytes(b) } else { u16::from_le_bytes(b) }) as f64 * 1e-3
            };
            out.push(if d > 0.0 && d.is_finite() { d } else { f64::INFINITY });
        }
    }
    Ok(())
}
