//! A depth camera's image on the pinhole the policy was trained with.
//!
//! A ROS depth image (REP 118) is planar depth along the optical axis, as
//! our camera's is, so a camera looking the same way needs no depth
//! conversion, only resampling: every pixel of the camera's (rectified)
//! image falls, by its ray's slopes, into one pixel of the trained image or
//! outside it; each trained pixel takes the minimum of the depths that fall
//! into it (min-pooling: the nearest thing in its footprint, which is what
//! the band risks of Eq. 7 look for), and one that no camera pixel's centre
//! falls into (a camera of coarser pixels) the depth of the camera pixel
//! under its own centre. A camera whose field of view does not cover the
//! trained one's is refused: part of what the policy learned to look at
//! would be missing.

use crate::msgs::sensor::CameraInfo;
use uavnav_sim::sensor::DepthCamera;

/// The largest image side accepted, pixels (a 4K depth camera is 3840).
pub const MAX_SIDE: u32 = 8192;

#[derive(Debug, thiserror::Error, PartialEq)]
#[error("camera info: {0}")]
pub struct CameraError(pub String);

/// A rectified pinhole camera: its image size and the intrinsic matrix's
/// focal lengths and principal point (pixels; pixel centres at whole numbers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intrinsics {
    pub width: usize,
    pub height: usize,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
}

impl Intrinsics {
    /// The camera a `CameraInfo` describes, if it is a rectified pinhole
    /// of a sane size (distortion all zero, no binning, no region of interest).
    pub fn from_camera_info(info: &CameraInfo) -> Result<Intrinsics, CameraError> {
        let bad = |m: String| Err(CameraError(m));
        if info.width == 0 || info.height == 0 || info.width > MAX_SIDE || info.height > MAX_SIDE {
            return bad(format!("{}x{} is not allowed: expected sides from 1 to {MAX_SIDE}", info.width, info.height));
        }
        let [fx, _, cx, _, fy, cy, ..] = info.k;
        if ![fx, fy, cx, cy].iter().all(|x| x.is_finite()) || fx <= 0.0 || fy <= 0.0 {
            return bad(format!("K = {:?} is not allowed: expected finite entries with fx, fy > 0", info.k));
        }
        if let Some(d) = info.d.iter().find(|d| **d != 0.0) {
            return bad(format!(
                "distortion coefficient {d} ({}): expected a rectified image (D all zero; a depth camera's image_rect)",
                info.distortion_model
            ));
        }
        if info.binning_x > 1 || info.binning_y > 1 || (info.roi.width != 0 && info.roi.width != info.width) {
            return bad("binning or a region of interest is not handled: expected the full image".into());
        }
        Ok(Intrinsics { width: info.width as usize, height: info.height as usize, fx, fy, cx, cy })
    }

    /// The pinhole of our camera `cam` as intrinsics: square pixels, the
    /// principal point at the image's middle (`Pinhole::column_u`, `row_v`).
    pub fn of_camera(cam: &DepthCamera) -> Intrinsics {
        let p = cam.pinhole();
        let (w, h) = (cam.width as f64, cam.height as f64);
        Intrinsics {
            width: cam.width,
            height: cam.height,
            fx: w / (2.0 * p.tan_half_h()),
            fy: h / (2.0 * p.tan_half_v()),
            cx: 0.5 * w - 0.5,
            cy: 0.5 * h - 0.5,
        }
    }

    /// The slopes the image's edges lie at: (left, right, top, bottom) in
    /// the optical frame (x right, y down), per unit of depth.
    fn edges(&self) -> [f64; 4] {
        [
            (-0.5 - self.cx) / self.fx,
            (self.width as f64 - 0.5 - self.cx) / self.fx,
            (-0.5 - self.cy) / self.fy,
            (self.height as f64 - 0.5 - self.cy) / self.fy,
        ]
    }
}

/// Where each camera pixel goes in the trained image.
#[derive(Clone, Debug)]
pub struct Reprojection {
    source: Intrinsics,
    /// Per camera pixel (row-major): the trained pixel it falls into, or `NONE`.
    into: Vec<u32>,
    /// Trained pixels no camera pixel falls into, with the camera pixel
    /// under their centre.
    filled: Vec<(u32, u32)>,
    target_pixels: usize,
}

const NONE: u32 = u32::MAX;

impl Reprojection {
    /// The resampling from `source` onto `target`; refused when the source
    /// does not cover the target's field of view.
    pub fn new(source: Intrinsics, target: &DepthCamera) -> Result<Reprojection, CameraError> {
        let p = target.pinhole();
        let (th, tv) = (p.tan_half_h(), p.tan_half_v());
        let [l, r, t, b] = source.edges();
        let tol = 1e-9;
        if l > -th + tol || r < th - tol || t > -tv + tol || b < tv - tol {
            let deg = |x: f64| x.atan().to_degrees();
            return Err(CameraError(format!(
                "the camera sees {:.1}° to {:.1}° across and {:.1}° to {:.1}° down, narrower than the policy's \
                 camera (±{:.1}° across, ±{:.1}° down): a camera that does not cover it is refused",
                deg(l),
                deg(r),
                deg(t),
                deg(b),
                deg(th),
                deg(tv)
            )));
        }
        let (w, h) = (target.width, target.height);
        // Trained pixel (column, row) of a ray with slopes (x right, y down).
        let cell = |x: f64, y: f64| -> Option<usize> {
            let c = ((x / th + 1.0) * 0.5 * w as f64).floor();
            let r = ((y / tv + 1.0) * 0.5 * h as f64).floor();
            (c >= 0.0 && r >= 0.0 && c < w as f64 && r < h as f64).then(|| r as usize * w + c as usize)
        };
        let mut into = vec![NONE; source.width * source.height];
        let mut covered = vec![false; w * h];
        for j in 0..source.height {
            let y = (j as f64 - source.cy) / source.fy;
            for i in 0..source.width {
                if let Some(k) = cell((i as f64 - source.cx) / source.fx, y) {
                    into[j * source.width + i] = k as u32;
                    covered[k] = true;
                }
            }
        }
        let intr = Intrinsics::of_camera(target);
        let mut filled = Vec::new();
        for (k, _) in covered.iter().enumerate().filter(|(_, c)| !**c) {
            let (x, y) = (((k % w) as f64 - intr.cx) / intr.fx, ((k / w) as f64 - intr.cy) / intr.fy);
            let i = (source.cx + x * source.fx).round().clamp(0.0, (source.width - 1) as f64) as usize;
            let j = (source.cy + y * source.fy).round().clamp(0.0, (source.height - 1) as f64) as usize;
            filled.push((k as u32, (j * source.width + i) as u32));
        }
        Ok(Reprojection { source, into, filled, target_pixels: w * h })
    }

    pub fn source(&self) -> &Intrinsics {
        &self.source
    }

    /// The trained image (planar depth, metres; ∞ where nothing was
    /// measured) of the camera's `depth` (row-major, metres, ∞ where nothing
    /// was measured).
    pub fn apply(&self, depth: &[f64], out: &mut [f64]) {
        debug_assert_eq!((depth.len(), out.len()), (self.into.len(), self.target_pixels));
        out.fill(f64::INFINITY);
        for (&k, &d) in self.into.iter().zip(depth) {
            if k != NONE && d < out[k as usize] {
                out[k as usize] = d;
            }
        }
        for &(k, s) in &self.filled {
            out[k as usize] = depth[s as usize];
        }
    }
}
