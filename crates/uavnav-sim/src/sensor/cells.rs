//! The nearest planar depth in each cell of a grid over the image, exact
//! over the cell's solid angle — not over the rays through pixel centres,
//! between which a thin pole beyond a few metres can fall (rays 1° apart
//! are 10 cm apart at 6 m).
//!
//! A cell is a pyramid of directions from the camera: slopes
//! `u ∈ [u₀, u₁]` to the right and `v ∈ [v₀, v₁]` up (`camera.rs`: a
//! point at forward distance f, right r, up h is seen at u = r/f, v = h/f,
//! and f is its planar depth). Its minimum over a convex solid is the least
//! f over the solid ∩ pyramid, a linear function over a convex set:
//!
//! - an upright extrusion (box or disc footprint between two heights): the
//!   footprint clipped to the wedge u₀ ≤ r/f ≤ u₁ gives the interval of f
//!   it spans; the heights allow an interval of f (some z of the solid lies
//!   between zc + v₀f and zc + v₁f); the answer is the least f in both;
//! - a ball: its nearest point, if the pyramid holds it, else the least f
//!   over its circle on one of the pyramid's four faces — each the same
//!   two-dimensional problem, a disc in a wedge;
//! - the ground (z ≤ 0): the bottom slope v₀ meets it first, at zc/(−v₀).
//!
//! `disc_in_wedge` and `polygon_in_wedge` are those two-dimensional cores;
//! the tests check every case against rays cast through the cell.

use super::camera::DepthCamera;
use super::depth::Frame;
use super::solid::{Footprint, Solid, Solids};
use crate::geometry::index::Visited;
use glam::{DVec2, DVec3};

/// A cell's slopes: `u₀ < u₁` right, `v₀ < v₁` up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub u0: f64,
    pub u1: f64,
    pub v0: f64,
    pub v1: f64,
}

/// Candidate obstacles, reused from frame to frame.
#[derive(Clone, Debug, Default)]
pub struct CellScratch {
    cells: Vec<Cell>,
    candidates: Vec<u32>,
    visited: Visited,
}

impl DepthCamera {
    /// Cell (`row`, `col`) of a `rows × cols` grid over the image rows the
    /// camera reads (row 0 at the top, col 0 at the left): equal slopes,
    /// as the pinhole's pixels are, so a grid that divides the image
    /// covers whole pixels.
    pub fn cell(&self, rows: usize, cols: usize, row: usize, col: usize) -> Cell {
        let lens = self.pinhole();
        let (th, tv) = (lens.tan_half_h(), lens.tan_half_v());
        let bottom = tv * (1.0 - 2.0 * self.rows_read() as f64 / self.height as f64);
        let du = 2.0 * th / cols as f64;
        let dv = (tv - bottom) / rows as f64;
        Cell {
            u0: -th + du * col as f64,
            u1: -th + du * (col + 1) as f64,
            v0: tv - dv * (row + 1) as f64,
            v1: tv - dv * row as f64,
        }
    }

    /// The cells of a depth image of this camera (row-major `height ×
    /// width`): each the least depth of the pixels whose centres it holds,
    /// capped at the range — where there is no world to query exactly (a
    /// real camera's image, in the ROS 2 node and from AirSim). Cells split
    /// the slopes equally as pixels do, so pixel (i, j) of the rows read
    /// is in cell (⌊(i + ½)·rows/R⌋, ⌊(j + ½)·cols/W⌋); a grid the camera
    /// can give (`invalid_reason`) leaves no cell without a pixel. A thin
    /// pole between two pixels' rays is missed here, as in the image.
    pub fn cells_of_image(&self, image: &[f64], rows: usize, cols: usize, out: &mut [f64]) {
        let (w, r) = (self.width, self.rows_read());
        out[..rows * cols].iter_mut().for_each(|d| *d = self.range);
        for (i, line) in image[..r * w].chunks_exact(w).enumerate() {
            let row = ((2 * i + 1) * rows) / (2 * r);
            for (j, &d) in line.iter().enumerate() {
                let cell = &mut out[row * cols + ((2 * j + 1) * cols) / (2 * w)];
                *cell = cell.min(d);
            }
        }
    }

    /// The nearest planar depth in every cell of a `rows × cols` grid
    /// (row-major into `out`), capped at the range, seen from `pos` at
    /// heading `yaw` by the level camera; the ground is seen like any
    /// obstacle where the rows read reach below the horizon.
    #[allow(clippy::too_many_arguments)]
    pub fn cell_minima(
        &self,
        solids: Solids,
        pos: DVec3,
        yaw: f64,
        rows: usize,
        cols: usize,
        scratch: &mut CellScratch,
        out: &mut [f64],
    ) {
        let frame = Frame::new(self, pos, yaw);
        let range = self.range;
        let mut cells = std::mem::take(&mut scratch.cells);
        cells.clear();
        cells.extend((0..rows * cols).map(|k| self.cell(rows, cols, k / cols, k % cols)));
        for (d, cell) in out.iter_mut().zip(&cells) {
            *d = ground_min(pos.z, cell).min(range);
        }
        // Everything whose footprint box meets the view wedge's box to the range.
        let (lo, hi) = frame.view_box(range);
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        solids.index.for_each_in_rect(lo, hi, &mut scratch.visited, |k| candidates.push(k));
        let fixed = candidates.iter().map(|&k| &solids.fixed[k as usize]);
        for solid in fixed.chain(solids.moving) {
            let seen = Seen::of(solid, &frame);
            // Nothing of it is nearer than `near`: then it can lower no cell.
            if seen.near() >= out.iter().copied().fold(0.0, f64::max) {
                continue;
            }
            for (d, cell) in out.iter_mut().zip(&cells) {
                if let Some(f) = seen.min_in(cell) {
                    *d = d.min(f);
                }
            }
        }
        scratch.candidates = candidates;
        scratch.cells = cells;
    }
}

/// The least planar depth of the ground (z ≤ 0) in `cell` seen from height `zc`.
fn ground_min(zc: f64, cell: &Cell) -> f64 {
    match (zc <= 0.0, cell.v0 < 0.0) {
        (true, _) => 0.0,
        (false, true) => zc / -cell.v0,
        (false, false) => f64::INFINITY,
    }
}

/// A solid in the camera's coordinates (forward f, right r, up h from
/// the camera), for the cells of one frame.
#[derive(Clone, Copy, Debug)]
pub(super) enum Seen {
    Disc { f: f64, r: f64, radius: f64, below: f64, above: f64 },
    Rect { corners: [(f64, f64); 4], below: f64, above: f64 },
    Ball { c: DVec3, radius: f64 },
}

impl Seen {
    pub(super) fn of(solid: &Solid, frame: &Frame) -> Seen {
        let zc = frame.pos.z;
        match solid {
            Solid::Extrusion(e) => {
                let (below, above) = (e.z_min - zc, e.z_max - zc);
                match &e.footprint {
                    Footprint::Disc { center, radius } => {
                        let (f, r) = frame.to_cam(*center);
                        Seen::Disc { f, r, radius: *radius, below, above }
                    }
                    Footprint::Rect { center, ax, ay, hx, hy } => {
                        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                            .map(|(sx, sy)| frame.to_cam(*center + *ax * (sx * hx) + *ay * (sy * hy)));
                        Seen::Rect { corners, below, above }
                    }
                }
            }
            Solid::Ball { center, radius } => {
                let (f, r) = frame.to_cam(center.truncate());
                Seen::Ball { c: DVec3::new(f, r, center.z - zc), radius: *radius }
            }
        }
    }

    /// A lower bound of f over all of it.
    fn near(&self) -> f64 {
        match self {
            Seen::Disc { f, radius, .. } => f - radius,
            Seen::Rect { corners, .. } => corners.iter().map(|c| c.0).fold(f64::INFINITY, f64::min),
            Seen::Ball { c, radius } => c.x - radius,
        }
    }

    /// Its least planar depth in `cell`, if it reaches into it.
    pub(super) fn min_in(&self, cell: &Cell) -> Option<f64> {
        let (f_range, below, above) = match self {
            Seen::Ball { c, radius } => return ball_in_pyramid(*c, *radius, cell),
            Seen::Disc { f, r, radius, below, above } => {
                (disc_in_wedge(*f, *r, *radius, cell.u0, cell.u1)?, below, above)
            }
            Seen::Rect { corners, below, above } => (polygon_in_wedge(corners, cell.u0, cell.u1)?, below, above),
        };
        let (h_lo, h_hi) = heights_allow(*below, *above, cell)?;
        let (lo, hi) = (f_range.0.max(h_lo), f_range.1.min(h_hi));
        (lo <= hi).then_some(lo)
    }
}

/// The forward distances f at which some height in [`b`, `a`] (relative to
/// the camera) lies between v₀f and v₁f: an interval, if any.
fn heights_allow(b: f64, a: f64, cell: &Cell) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    // v₀ f ≤ a: the cell's bottom edge is below the solid's top.
    match cell.v0 {
        v if v > 0.0 => hi = hi.min(a / v),
        v if v < 0.0 => lo = lo.max(a / v),
        _ if a < 0.0 => return None,
        _ => {}
    }
    // v₁ f ≥ b: the cell's top edge is above the solid's bottom.
    match cell.v1 {
        v if v > 0.0 => lo = lo.max(b / v),
        v if v < 0.0 => hi = hi.min(b / v),
        _ if b > 0.0 => return None,
        _ => {}
    }
    (lo <= hi).then_some((lo, hi))
}

/// The range [min, max] of `a` over the disc of centre (`ca`, `cb`) and
/// `radius` within the wedge `k₀a ≤ b ≤ k₁a` (`k₀ < k₁`, so a ≥ 0 in it),
/// if they meet. The extremes of a linear function over that convex set lie
/// at the disc's own extremes (when in the wedge) or where the wedge's
/// edges enter and leave the disc.
pub(super) fn disc_in_wedge(ca: f64, cb: f64, radius: f64, k0: f64, k1: f64) -> Option<(f64, f64)> {
    let inside = |a: f64, b: f64| k0 * a <= b && b <= k1 * a;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut take = |a: f64| {
        lo = lo.min(a);
        hi = hi.max(a);
    };
    for a in [ca - radius, ca + radius] {
        if inside(a, cb) {
            take(a);
        }
    }
    // The edge b = k a (a ≥ 0) in the disc: (1 + k²)a² − 2(ca + k cb)a + |c|² − R² ≤ 0.
    for k in [k0, k1] {
        let (p, q, s) = (1.0 + k * k, ca + k * cb, ca * ca + cb * cb - radius * radius);
        let disc = q * q - p * s;
        if disc < 0.0 {
            continue;
        }
        let root = disc.sqrt();
        let (a1, a2) = ((q - root) / p, (q + root) / p);
        if a2 >= 0.0 {
            take(a1.max(0.0));
            take(a2);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// The range [min, max] of `a` over the convex polygon `corners` (in order)
/// clipped to the wedge `k₀a ≤ b ≤ k₁a`, if anything is left.
pub(super) fn polygon_in_wedge(corners: &[(f64, f64)], k0: f64, k1: f64) -> Option<(f64, f64)> {
    // Clipping a quadrilateral by two half-planes leaves at most 6 corners.
    const MAX: usize = 8;
    fn clip(poly: &[DVec2], side: impl Fn(DVec2) -> f64, out: &mut [DVec2; MAX]) -> usize {
        let mut n = 0;
        for (i, &p) in poly.iter().enumerate() {
            let q = poly[(i + 1) % poly.len()];
            let (sp, sq) = (side(p), side(q));
            if sp >= 0.0 && n < MAX {
                out[n] = p;
                n += 1;
            }
            if (sp >= 0.0) != (sq >= 0.0) && n < MAX {
                out[n] = p + (q - p) * (sp / (sp - sq));
                n += 1;
            }
        }
        n
    }
    let mut poly = [DVec2::ZERO; MAX];
    for (p, &(a, b)) in poly.iter_mut().zip(corners) {
        *p = DVec2::new(a, b);
    }
    let mut once = [DVec2::ZERO; MAX];
    let n = clip(&poly[..corners.len().min(MAX)], |p| p.y - k0 * p.x, &mut once);
    let n = clip(&once[..n], |p| k1 * p.x - p.y, &mut poly);
    let lo = poly[..n].iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
    let hi = poly[..n].iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// The least f over the ball (centre `c` = (f, r, h) from the camera) in
/// the cell's pyramid: its nearest point if the pyramid holds it, else the
/// least over its circles on the pyramid's faces.
pub(super) fn ball_in_pyramid(c: DVec3, radius: f64, cell: &Cell) -> Option<f64> {
    let near = c.x - radius;
    let holds = |f: f64, r: f64, h: f64| {
        f > 0.0 && cell.u0 * f <= r && r <= cell.u1 * f && cell.v0 * f <= h && h <= cell.v1 * f
    };
    if holds(near, c.y, c.z) {
        return Some(near);
    }
    let mut best: Option<f64> = None;
    let mut face = |d: f64, s: f64, ca: f64, cb: f64, k0: f64, k1: f64| {
        // The ball meets the face's plane (signed distance `d`) in a disc of
        // radius √(R² − d²) about its centre's projection (`ca`, `cb` in the
        // plane's coordinates, a = s·f along the edge direction).
        if d.abs() < radius {
            if let Some((a, _)) = disc_in_wedge(ca, cb, (radius * radius - d * d).sqrt(), k0, k1) {
                let f = a / s;
                best = Some(best.map_or(f, |b| b.min(f)));
            }
        }
    };
    for u in [cell.u0, cell.u1] {
        // The plane r = u f; in it, v₀f ≤ h ≤ v₁f.
        let s = (1.0 + u * u).sqrt();
        face((u * c.x - c.y) / s, s, (c.x + u * c.y) / s, c.z, cell.v0 / s, cell.v1 / s);
    }
    for v in [cell.v0, cell.v1] {
        // The plane h = v f; in it, u₀f ≤ r ≤ u₁f.
        let s = (1.0 + v * v).sqrt();
        face((v * c.x - c.z) / s, s, (c.x + v * c.z) / s, c.y, cell.u0 / s, cell.u1 / s);
    }
    best
}
