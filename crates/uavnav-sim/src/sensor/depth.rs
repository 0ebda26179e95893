//! The forward depth camera and its five band risks (Eq. 7).
//!
//! The camera is fixed to the body at pitch 0: `width × height` pixels, a
//! horizontal field of view `hfov`, the vertical one following from the
//! aspect ratio, and *planar* depth (distance along the optical axis), capped
//! at `range`. The image is cut into `bands` equal vertical bands and
//! `p_i = 1 − min(d_min,i, range)/range`, `d_min,i` the smallest depth in band i
//! (band 1 is the leftmost), as the public SB3/AirSim code computes it from
//! AirSim's depth image (which reads the top 40 of its 60 rows; our rows
//! are the whole image or, as a variant, those above the horizon:
//! `camera::CameraRows`). With the forward component of a pixel's ray 1
//! (`camera.rs`), the ray parameter *is* the planar depth.
//!
//! Why this is fast: only the band minimum is needed, and a minimum of minima
//! can be taken in any order, so occlusion never has to be resolved. For each
//! obstacle near the view we take every image column it can cover; in that
//! column's vertical plane an upright extrusion is a rectangle in
//! (depth, height) and a sphere is a disc, and the smallest depth over the
//! column's 60 rays follows in closed form from the one or two rows next to
//! the rectangle's front edge (or the disc's nearest point). The brute-force
//! per-pixel ray caster in the tests is the reference this must match.
//!
//! The camera's parameters and pixel geometry are `camera.rs`, the solids
//! it sees `solid.rs`; the
//! closed-form column minimum and its per-shape cases here are one
//! derivation and read together.

use super::camera::{CameraRows, DepthCamera, Pinhole};
use super::solid::{Footprint, Solid, Solids};
use crate::geometry::index::Visited;
use glam::{DVec2, DVec3};

/// Per-column minima and index marks, reused from step to step.
#[derive(Clone, Debug, Default)]
pub struct SensorScratch {
    column_min: Vec<f64>,
    candidates: Vec<u32>,
    visited: Visited,
}

/// The camera's pose in the world frame for one frame, and its pinhole.
pub(super) struct Frame {
    pub(super) pos: DVec3,
    pub(super) fwd: DVec2,
    pub(super) right: DVec2,
    pub(super) lens: Pinhole,
}

impl Frame {
    pub(super) fn new(camera: &DepthCamera, pos: DVec3, yaw: f64) -> Self {
        let (s, c) = yaw.sin_cos();
        Frame { pos, fwd: DVec2::new(c, s), right: DVec2::new(s, -c), lens: camera.pinhole() }
    }

    /// The box around the view wedge out to `reach` ahead: everything the
    /// camera can see within that depth has its footprint box meet it.
    pub(super) fn view_box(&self, reach: f64) -> (DVec2, DVec2) {
        let (o, tu) = (self.pos.truncate(), self.lens.tan_half_h());
        let far_l = o + self.fwd * reach - self.right * (reach * tu);
        let far_r = o + self.fwd * reach + self.right * (reach * tu);
        (o.min(far_l).min(far_r), o.max(far_l).max(far_r))
    }

    /// World xy point to (forward, right) camera coordinates.
    pub(super) fn to_cam(&self, p: DVec2) -> (f64, f64) {
        let d = p - self.pos.truncate();
        (d.dot(self.fwd), d.dot(self.right))
    }
}

impl DepthCamera {
    /// The band risks `p_1..p_bands` seen from `pos` with heading `yaw`.
    /// `solids` are the world's obstacles at this instant; the ground
    /// `z = 0` is seen like any obstacle.
    pub fn band_risks(&self, solids: Solids, pos: DVec3, yaw: f64, scratch: &mut SensorScratch, out: &mut [f64]) {
        let (w, range) = (self.width, self.range);
        let frame = Frame::new(self, pos, yaw);
        let v_top = frame.lens.row_v(0);

        // Ground: the steepest row (the bottom one) meets it first, in every
        // column; rows above the horizon never meet it.
        let ground = match self.rows {
            CameraRows::AboveHorizon => f64::INFINITY,
            CameraRows::All if pos.z <= 0.0 => 0.0,
            CameraRows::All => pos.z / v_top,
        };
        scratch.column_min.clear();
        scratch.column_min.resize(w, ground.min(range));

        // Nothing beyond the ground's depth can lower a column's minimum, so
        // the view wedge only needs to reach that far (7.6 m at 5 m altitude).
        let reach_f = ground.min(range);
        // Candidates: everything whose footprint box meets the view wedge's box.
        let (lo, hi) = frame.view_box(reach_f);
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        solids.index.for_each_in_rect(lo, hi, &mut scratch.visited, |k| candidates.push(k));

        let reach = v_top * reach_f; // highest |z| offset that can still matter
        let column_min = &mut scratch.column_min;
        for &k in &candidates {
            self.lower_column_minima(&solids.fixed[k as usize], &frame, reach_f, reach, column_min);
        }
        for solid in solids.moving {
            self.lower_column_minima(solid, &frame, reach_f, reach, column_min);
        }
        scratch.candidates = candidates;

        out.iter_mut().for_each(|p| *p = range);
        for (col, &d) in scratch.column_min.iter().enumerate() {
            let b = self.band_of(col);
            out[b] = out[b].min(d);
        }
        for p in out.iter_mut() {
            *p = 1.0 - p.min(range) / range;
        }
    }

    /// Lowers each image column's minimum depth by what `solid` covers of
    /// it (in closed form, see the module's doc). `reach_f` is how far ahead
    /// anything can still matter and `reach` the highest |z| offset.
    fn lower_column_minima(&self, solid: &Solid, frame: &Frame, reach_f: f64, reach: f64, column_min: &mut [f64]) {
        let (pos, o, range) = (frame.pos, frame.pos.truncate(), self.range);
        match solid {
            Solid::Extrusion(e) => {
                let (zlo, zhi) = (e.z_min - pos.z, e.z_max - pos.z);
                if zlo > reach || zhi < -reach {
                    return;
                }
                let Some((c0, c1)) = self.columns_of_footprint(frame, &e.footprint, reach_f) else {
                    return;
                };
                for (col, best) in column_min.iter_mut().enumerate().take(c1 + 1).skip(c0) {
                    let h = frame.fwd + frame.right * frame.lens.column_u(col);
                    let Some((t_in, t_out)) = footprint_interval(o, h, &e.footprint) else {
                        continue;
                    };
                    let a = t_in.max(0.0);
                    let b = t_out.min(range);
                    if a >= *best || b < a {
                        continue;
                    }
                    let d = self.extrusion_column_min(&frame.lens, a, b, zlo, zhi);
                    if d < *best {
                        *best = d;
                    }
                }
            }
            Solid::Ball { center, radius } => {
                let rel = *center - pos;
                if rel.z - radius > reach || rel.z + radius < -reach {
                    return;
                }
                let fp = Footprint::Disc { center: center.truncate(), radius: *radius };
                let Some((c0, c1)) = self.columns_of_footprint(frame, &fp, reach_f) else {
                    return;
                };
                let (cf, cl) = frame.to_cam(center.truncate());
                for (col, best) in column_min.iter_mut().enumerate().take(c1 + 1).skip(c0) {
                    let d = self.ball_column_min(&frame.lens, frame.lens.column_u(col), cf, cl, rel.z, *radius);
                    if d < *best {
                        *best = d;
                    }
                }
            }
        }
    }

    /// The image columns a footprint can cover (conservative), or `None` if it
    /// is out of view or entirely farther than `reach` ahead.
    pub(super) fn columns_of_footprint(&self, frame: &Frame, fp: &Footprint, reach: f64) -> Option<(usize, usize)> {
        let corners: [DVec2; 4] = match *fp {
            Footprint::Rect { center, ax, ay, hx, hy } => [
                center + ax * hx + ay * hy,
                center - ax * hx + ay * hy,
                center - ax * hx - ay * hy,
                center + ax * hx - ay * hy,
            ],
            Footprint::Disc { center, radius } => {
                // The disc's square in camera axes bounds it in every direction.
                let (f, r) = (frame.fwd * radius, frame.right * radius);
                [center + f + r, center + f - r, center - f + r, center - f - r]
            }
        };
        let tu = frame.lens.tan_half_h();
        let (mut f_min, mut f_max) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut u_min, mut u_max) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in corners {
            let (f, l) = frame.to_cam(p);
            f_min = f_min.min(f);
            f_max = f_max.max(f);
            if f > 0.0 {
                u_min = u_min.min(l / f);
                u_max = u_max.max(l / f);
            }
        }
        if f_max <= 0.0 || f_min >= reach {
            return None;
        }
        let last = self.width - 1;
        if f_min <= 0.0 {
            // Part of it is beside or behind the camera: every column may see it.
            return Some((0, last));
        }
        if u_max < -tu || u_min > tu {
            return None;
        }
        let col = |u: f64| (u / tu + 1.0) * 0.5 * self.width as f64 - 0.5;
        let c0 = (col(u_min).floor() - 1.0).max(0.0) as usize;
        let c1 = ((col(u_max).ceil() + 1.0).max(0.0) as usize).min(last);
        (c0 <= c1).then_some((c0, c1))
    }

    /// Index of the first row whose slope is `<= x` (rows go top to bottom,
    /// slopes decrease), in `0..=height`.
    fn first_row_at_or_below(&self, lens: &Pinhole, x: f64) -> usize {
        let h = self.height as f64;
        let r = ((h * (1.0 - x / lens.tan_half_v()) - 1.0) * 0.5).ceil();
        r.clamp(0.0, h) as usize
    }

    /// Smallest depth over one column's rows for an extrusion that the
    /// column's ground track crosses over depths `[a, b]`, its heights being
    /// `[lo, hi]` relative to the camera.
    fn extrusion_column_min(&self, lens: &Pinhole, a: f64, b: f64, lo: f64, hi: f64) -> f64 {
        let last = self.rows_read() - 1;
        let mut best = f64::INFINITY;
        let mut try_row = |r: usize| {
            let t = extrusion_row_hit(lens.row_v(r), a, b, lo, hi);
            if t < best {
                best = t;
            }
        };
        if a <= 0.0 {
            // Over the footprint: the steepest rows up or down reach it first.
            if lo <= 0.0 && hi >= 0.0 {
                return 0.0;
            }
            try_row(0);
            try_row(last);
        } else {
            // The rows on either side of the front edge's top (hi/a) and, in
            // the same way, of its bottom; `r_hi` is the first row at or below hi/a.
            let r_hi = self.first_row_at_or_below(lens, hi / a);
            for r in r_hi.saturating_sub(2).min(last)..=(r_hi + 1).min(last) {
                try_row(r);
            }
        }
        best
    }

    /// Smallest depth over one column's rows for a ball whose centre is at
    /// (`cf` forward, `cl` right, `cz` up) from the camera.
    fn ball_column_min(&self, lens: &Pinhole, u: f64, cf: f64, cl: f64, cz: f64, radius: f64) -> f64 {
        // The column's rays lie in a vertical plane; `s` is horizontal
        // distance along it, so a ray of vertical slope v has height (v/L)·s
        // and planar depth s/L, where L = |forward + u·right|.
        let l = (1.0 + u * u).sqrt();
        let s_c = (cf + u * cl) / l;
        let delta2 = cf * cf + cl * cl - s_c * s_c;
        let rho2 = radius * radius - delta2;
        if rho2 <= 0.0 {
            return f64::INFINITY;
        }
        let c = cf * cf + cl * cl + cz * cz - radius * radius;
        if c <= 0.0 {
            return 0.0; // camera inside the ball
        }
        let rho = rho2.sqrt();
        let row_hit = |v: f64| -> f64 {
            let m = v / l;
            let a = 1.0 + m * m;
            let b = s_c + m * cz;
            let disc = b * b - a * c;
            if disc < 0.0 {
                return f64::INFINITY;
            }
            let sq = disc.sqrt();
            let (s_in, s_out) = ((b - sq) / a, (b + sq) / a);
            if s_out < 0.0 {
                f64::INFINITY
            } else {
                s_in.max(0.0) / l
            }
        };
        let mut best = f64::INFINITY;
        if s_c - rho > 1e-9 {
            // The disc's nearest point (s_c − ρ, cz) is in view; the entry
            // depth is unimodal in the slope, so the rows around it win.
            let v_star = cz / (s_c - rho) * l;
            // Below the rows read, the nearest of them (the last) wins.
            let (r, last) = (self.first_row_at_or_below(lens, v_star), self.rows_read() - 1);
            for r in r.saturating_sub(2).min(last)..=(r + 1).min(last) {
                best = best.min(row_hit(lens.row_v(r)));
            }
        } else {
            for r in 0..self.rows_read() {
                best = best.min(row_hit(lens.row_v(r)));
            }
        }
        best
    }
}

/// Depth interval of a column's ground track over a footprint.
pub(super) fn footprint_interval(o: DVec2, h: DVec2, fp: &Footprint) -> Option<(f64, f64)> {
    match *fp {
        Footprint::Rect { center, ax, ay, hx, hy } => {
            let rel = o - center;
            let (ox, oy, dx, dy) = (rel.dot(ax), rel.dot(ay), h.dot(ax), h.dot(ay));
            let (a0, a1) = slab_1d(ox, dx, hx)?;
            let (b0, b1) = slab_1d(oy, dy, hy)?;
            let (t0, t1) = (a0.max(b0), a1.min(b1));
            (t0 <= t1).then_some((t0, t1))
        }
        Footprint::Disc { center, radius } => crate::geometry::query::disc_interval(o - center, h, radius),
    }
}

fn slab_1d(o: f64, d: f64, h: f64) -> Option<(f64, f64)> {
    if d == 0.0 {
        (o.abs() <= h).then_some((f64::NEG_INFINITY, f64::INFINITY))
    } else {
        let (a, b) = ((-h - o) / d, (h - o) / d);
        Some((a.min(b), a.max(b)))
    }
}

/// First depth in `[a, b]` at which a ray of slope `v` is within heights
/// `[lo, hi]`, or infinity.
pub(super) fn extrusion_row_hit(v: f64, a: f64, b: f64, lo: f64, hi: f64) -> f64 {
    let (t0, t1) = if v > 0.0 {
        (a.max(lo / v), b.min(hi / v))
    } else if v < 0.0 {
        (a.max(hi / v), b.min(lo / v))
    } else if lo <= 0.0 && hi >= 0.0 {
        (a, b)
    } else {
        return f64::INFINITY;
    };
    if t0 <= t1 {
        t0
    } else {
        f64::INFINITY
    }
}
