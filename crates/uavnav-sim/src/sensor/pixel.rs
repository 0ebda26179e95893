//! The per-pixel depth image: every pixel's planar depth, exact, capped at
//! the camera's range (row-major, row 0 at the top, column 0 at the left).
//! The band sensor (`depth.rs`) never forms this image; imperfections that
//! act per pixel (noise, dropout, quantisation) and images served to other
//! programs need it. The per-column work is shared with `depth.rs`: an
//! obstacle's footprint meets a column's ground track over depths [a, b],
//! and each row's ray then enters the solid's height slab in closed form.

use super::camera::DepthCamera;
use super::depth::{extrusion_row_hit, footprint_interval, Frame};
use super::solid::{Footprint, Solid, Solids};
use crate::geometry::index::Visited;
use crate::geometry::{query, Primitive, Sphere};
use glam::{DVec2, DVec3};

/// Candidate marks and the pixels' ray slopes, reused from frame to frame.
#[derive(Clone, Debug, Default)]
pub struct PixelScratch {
    candidates: Vec<u32>,
    visited: Visited,
    /// `column_u` of every column and `row_v` of every row, once per image
    /// (not once per pixel and solid).
    us: Vec<f64>,
    vs: Vec<f64>,
}

/// The pixels' ray slopes: `u` per column, `v` per row.
struct Slopes<'a> {
    us: &'a [f64],
    vs: &'a [f64],
}

impl DepthCamera {
    /// Planar depth of every pixel seen from `pos` with heading `yaw` into
    /// `out` (`width × height`), the ground `z = 0` included.
    pub fn depth_image(&self, solids: Solids, pos: DVec3, yaw: f64, scratch: &mut PixelScratch, out: &mut [f64]) {
        let (w, h, range) = (self.width, self.height, self.range);
        assert_eq!(out.len(), w * h, "a depth image has width × height pixels");
        let frame = Frame::new(self, pos, yaw);
        let (mut us, mut vs) = (std::mem::take(&mut scratch.us), std::mem::take(&mut scratch.vs));
        us.clear();
        us.extend((0..w).map(|c| frame.lens.column_u(c)));
        vs.clear();
        vs.extend((0..h).map(|r| frame.lens.row_v(r)));
        for (r, &v) in vs.iter().enumerate() {
            let ground = if pos.z <= 0.0 {
                0.0
            } else if v < 0.0 {
                pos.z / -v
            } else {
                f64::INFINITY
            };
            out[r * w..(r + 1) * w].fill(ground.min(range));
        }
        // Everything whose footprint box meets the view wedge out to the range.
        let (lo, hi) = frame.view_box(range);
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        solids.index.for_each_in_rect(lo, hi, &mut scratch.visited, |k| candidates.push(k));
        let slopes = Slopes { us: &us, vs: &vs };
        for &k in &candidates {
            self.draw_solid(&solids.fixed[k as usize], &frame, &slopes, out);
        }
        for solid in solids.moving {
            self.draw_solid(solid, &frame, &slopes, out);
        }
        scratch.candidates = candidates;
        (scratch.us, scratch.vs) = (us, vs);
    }

    /// Lowers every pixel's depth to where its ray enters `solid`.
    fn draw_solid(&self, solid: &Solid, frame: &Frame, slopes: &Slopes, out: &mut [f64]) {
        let (w, h, range) = (self.width, self.height, self.range);
        let (pos, o) = (frame.pos, frame.pos.truncate());
        match solid {
            Solid::Extrusion(e) => {
                let Some((c0, c1)) = self.columns_of_footprint(frame, &e.footprint, range) else { return };
                let (zlo, zhi) = (e.z_min - pos.z, e.z_max - pos.z);
                for col in c0..=c1 {
                    let track: DVec2 = frame.fwd + frame.right * slopes.us[col];
                    let Some((t_in, t_out)) = footprint_interval(o, track, &e.footprint) else { continue };
                    let (a, b) = (t_in.max(0.0), t_out.min(range));
                    if b < a {
                        continue;
                    }
                    for r in 0..h {
                        let t = extrusion_row_hit(slopes.vs[r], a, b, zlo, zhi);
                        let px = &mut out[r * w + col];
                        if t < *px {
                            *px = t;
                        }
                    }
                }
            }
            Solid::Ball { center, radius } => {
                let fp = Footprint::Disc { center: center.truncate(), radius: *radius };
                let Some((c0, c1)) = self.columns_of_footprint(frame, &fp, range) else { return };
                let ball = Primitive::Sphere(Sphere { center: *center, radius: *radius });
                for col in c0..=c1 {
                    let track = frame.fwd + frame.right * slopes.us[col];
                    for r in 0..h {
                        let dir = track.extend(slopes.vs[r]);
                        if let Some(t) = query::ray_hit(pos, dir, &ball) {
                            let px = &mut out[r * w + col];
                            if t < *px {
                                *px = t;
                            }
                        }
                    }
                }
            }
        }
    }

    /// The band risks of a depth image (Eq. 7), over the rows the camera
    /// reads (`CameraRows`): `p_i = 1 − min(d_min,i, range)/range`.
    pub fn band_risks_of_image(&self, image: &[f64], out: &mut [f64]) {
        out.fill(self.range);
        for r in 0..self.rows_read() {
            for (col, &d) in image[r * self.width..(r + 1) * self.width].iter().enumerate() {
                let b = self.band_of(col);
                out[b] = out[b].min(d);
            }
        }
        for p in out.iter_mut() {
            *p = 1.0 - p.min(self.range) / self.range;
        }
    }
}
