//! A body-fixed camera's depth image. A quadrotor tilts to accelerate (10–20°
//! at cruise), and a camera fixed to its body tilts with it: its rows no
//! longer lie level, so the closed forms of `depth.rs` and `pixel.rs`
//! (each column a level ground track, each row a slope over it) do not
//! hold. Here every pixel's ray, the pinhole's (1, −u, v) in the camera's
//! FLU frame turned by the attitude, is cast in 3D against each obstacle
//! near enough to be seen; t along a ray whose forward component is 1 is
//! the planar depth, as everywhere else.

use super::camera::DepthCamera;
use crate::geometry::index::{GridIndex, Visited};
use crate::geometry::query::{ray_hit, ray_hit_ground};
use crate::geometry::Primitive;
use glam::{DQuat, DVec2, DVec3};

/// The candidates of one image, reused from image to image.
#[derive(Clone, Debug, Default)]
pub struct MountedScratch {
    candidates: Vec<Candidate>,
    visited: Visited,
}

/// An obstacle and its bounding sphere seen from the camera: the offset
/// `to` of its centre, its radius, and `near = |to| − radius`, the least
/// distance to any of it.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    prim: Primitive,
    to: DVec3,
    radius: f64,
    near: f64,
}

/// What a mounted image is cast against: the fixed obstacles with their
/// index, and the movers placed at the image's instant.
pub struct Obstacles<'a> {
    pub fixed: &'a [Primitive],
    pub index: &'a GridIndex,
    pub moving: &'a [Primitive],
}

impl DepthCamera {
    /// Planar depth of every pixel of the camera at `pos` with attitude `q`
    /// (camera FLU → world, ENU) into `out` (`width × height`, row 0 at the
    /// top), the ground `z = 0` included, capped at the range.
    pub fn mounted_depth_image(
        &self,
        obstacles: Obstacles,
        pos: DVec3,
        q: DQuat,
        scratch: &mut MountedScratch,
        out: &mut [f64],
    ) {
        let (w, range) = (self.width, self.range);
        assert_eq!(out.len(), w * self.height, "a depth image has width × height pixels");
        // Whatever a ray can reach within the range lies over this square.
        let (o, reach) = (pos.truncate(), DVec2::splat(range * self.max_ray_length()));
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        let bounded = |prim: Primitive| {
            let b = prim.aabb();
            let (to, radius) = (0.5 * (b.min + b.max) - pos, 0.5 * (b.max - b.min).length());
            Candidate { prim, to, radius, near: to.length() - radius }
        };
        obstacles.index.for_each_in_rect(o - reach, o + reach, &mut scratch.visited, |k| {
            candidates.push(bounded(obstacles.fixed[k as usize]));
        });
        candidates.extend(obstacles.moving.iter().map(|&m| bounded(m)));
        // Nearest first: a pixel stops at the first candidate that could
        // only lie beyond the depth it has found.
        candidates.sort_by(|a, b| a.near.total_cmp(&b.near));
        let lens = self.pinhole();
        for (r, row) in out.chunks_exact_mut(w).enumerate() {
            let v = lens.row_v(r);
            for (c, px) in row.iter_mut().enumerate() {
                let d = q * DVec3::new(1.0, -lens.column_u(c), v);
                let mut best = ray_hit_ground(pos, d).unwrap_or(f64::INFINITY).min(range);
                let (dd, len) = (d.length_squared(), d.length());
                for k in &candidates {
                    // t ≥ near/|d| anywhere on the sphere.
                    if k.near >= best * len {
                        break;
                    }
                    // The ray's line passes the sphere by more than its radius.
                    let along = k.to.dot(d);
                    if k.to.length_squared() - along * along / dd > k.radius * k.radius {
                        continue;
                    }
                    if let Some(t) = ray_hit(pos, d, &k.prim) {
                        best = best.min(t);
                    }
                }
                *px = best;
            }
        }
        scratch.candidates = candidates;
    }

    /// The longest ray to a planar depth of 1 (the image's corner).
    fn max_ray_length(&self) -> f64 {
        let lens = self.pinhole();
        (1.0 + lens.tan_half_h().powi(2) + lens.tan_half_v().powi(2)).sqrt()
    }
}
