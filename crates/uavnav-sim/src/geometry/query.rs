//! Exact queries on single primitives: signed distance from a point to the
//! surface (negative inside), the first ray parameter at which a ray is inside
//! a solid, and the 2D interval of a horizontal ray through an upright
//! footprint. Scene-level queries combine these through the grid index.

use super::shapes::{Cylinder, OrientedBox, Primitive};
use glam::{DVec2, DVec3};

/// Signed distance from `p` to the surface of `prim` (negative inside).
pub fn signed_distance(p: DVec3, prim: &Primitive) -> f64 {
    match prim {
        Primitive::Box(b) => box_sdf(p, b),
        Primitive::Cylinder(c) => cylinder_sdf(p, c),
        Primitive::Sphere(s) => (p - s.center).length() - s.radius,
    }
}

/// Distance from `p` to the ground plane `z = 0` (negative below it).
pub fn ground_distance(p: DVec3) -> f64 {
    p.z
}

fn box_local(p: DVec3, b: &OrientedBox) -> DVec3 {
    let (ax, ay) = b.axes();
    let d = p - b.center;
    let dxy = d.truncate();
    DVec3::new(dxy.dot(ax), dxy.dot(ay), d.z)
}

fn box_sdf(p: DVec3, b: &OrientedBox) -> f64 {
    let q = box_local(p, b).abs() - b.half_extents;
    q.max(DVec3::ZERO).length() + q.max_element().min(0.0)
}

fn cylinder_sdf(p: DVec3, c: &Cylinder) -> f64 {
    let radial = (p.truncate() - c.center).length() - c.radius;
    let half = 0.5 * (c.z_max - c.z_min);
    let vertical = (p.z - 0.5 * (c.z_min + c.z_max)).abs() - half;
    let q = DVec2::new(radial, vertical);
    q.max(DVec2::ZERO).length() + q.max_element().min(0.0)
}

/// The smallest `t >= 0` at which `origin + t·dir` lies in the closed solid,
/// or `None`. `dir` need not be unit length: `t` is in units of `dir`.
/// An origin inside the solid gives `Some(0.0)`.
pub fn ray_hit(origin: DVec3, dir: DVec3, prim: &Primitive) -> Option<f64> {
    let (t0, t1) = match prim {
        Primitive::Box(b) => {
            let o = box_local(origin, b);
            let (ax, ay) = b.axes();
            let dxy = dir.truncate();
            let d = DVec3::new(dxy.dot(ax), dxy.dot(ay), dir.z);
            slab(o, d, b.half_extents)?
        }
        Primitive::Cylinder(c) => {
            let (r0, r1) = disc_interval(origin.truncate() - c.center, dir.truncate(), c.radius)?;
            let (z0, z1) = interval_1d(origin.z, dir.z, c.z_min, c.z_max)?;
            (r0.max(z0), r1.min(z1))
        }
        Primitive::Sphere(s) => sphere_interval(origin - s.center, dir, s.radius)?,
    };
    entry(t0, t1)
}

/// The smallest `t >= 0` at which the ray is at or below the ground.
pub fn ray_hit_ground(origin: DVec3, dir: DVec3) -> Option<f64> {
    if origin.z <= 0.0 {
        Some(0.0)
    } else if dir.z < 0.0 {
        Some(-origin.z / dir.z)
    } else {
        None
    }
}

fn entry(t0: f64, t1: f64) -> Option<f64> {
    if t0 <= t1 && t1 >= 0.0 {
        Some(t0.max(0.0))
    } else {
        None
    }
}

/// Parameters where `o + t·d` is inside `[-h, h]` on every axis.
fn slab(o: DVec3, d: DVec3, h: DVec3) -> Option<(f64, f64)> {
    let mut t0 = f64::NEG_INFINITY;
    let mut t1 = f64::INFINITY;
    for i in 0..3 {
        let (a, b) = interval_1d(o[i], d[i], -h[i], h[i])?;
        t0 = t0.max(a);
        t1 = t1.min(b);
    }
    Some((t0, t1))
}

/// Parameters where `o + t·d` lies in `[lo, hi]` (1D).
fn interval_1d(o: f64, d: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    if d == 0.0 {
        if o >= lo && o <= hi {
            Some((f64::NEG_INFINITY, f64::INFINITY))
        } else {
            None
        }
    } else {
        let a = (lo - o) / d;
        let b = (hi - o) / d;
        Some((a.min(b), a.max(b)))
    }
}

/// Parameters where the 2D ray `o + t·d` is inside the disc of radius `r`
/// centred at the origin.
pub fn disc_interval(o: DVec2, d: DVec2, r: f64) -> Option<(f64, f64)> {
    let a = d.length_squared();
    let c = o.length_squared() - r * r;
    if a == 0.0 {
        return (c <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let b = o.dot(d);
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    Some(((-b - s) / a, (-b + s) / a))
}

fn sphere_interval(o: DVec3, d: DVec3, r: f64) -> Option<(f64, f64)> {
    let a = d.length_squared();
    let b = o.dot(d);
    let c = o.length_squared() - r * r;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    Some(((-b - s) / a, (-b + s) / a))
}

/// For an upright primitive (box or cylinder), the parameter interval where
/// the horizontal 2D ray `o + t·d` is over its footprint. Spheres are not
/// extrusions and give `None`.
pub fn footprint_interval(o: DVec2, d: DVec2, prim: &Primitive) -> Option<(f64, f64)> {
    match prim {
        Primitive::Box(b) => {
            let (ax, ay) = b.axes();
            let rel = o - b.center.truncate();
            let (ox, oy) = (rel.dot(ax), rel.dot(ay));
            let (dx, dy) = (d.dot(ax), d.dot(ay));
            let (a0, a1) = interval_1d(ox, dx, -b.half_extents.x, b.half_extents.x)?;
            let (b0, b1) = interval_1d(oy, dy, -b.half_extents.y, b.half_extents.y)?;
            let (t0, t1) = (a0.max(b0), a1.min(b1));
            (t0 <= t1).then_some((t0, t1))
        }
        Primitive::Cylinder(c) => disc_interval(o - c.center, d, c.radius),
        Primitive::Sphere(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;

    fn unit_box() -> Primitive {
        Primitive::Box(OrientedBox { center: DVec3::ZERO, half_extents: DVec3::ONE, yaw: 0.0 })
    }

    #[test]
    fn box_distance_by_hand() {
        let b = unit_box();
        assert!((signed_distance(DVec3::new(3.0, 0.0, 0.0), &b) - 2.0).abs() < 1e-12);
        // Corner region: distance to the corner (1,1,1) from (2,2,2) is sqrt(3).
        assert!((signed_distance(DVec3::splat(2.0), &b) - 3f64.sqrt()).abs() < 1e-12);
        // Inside: distance to the nearest face, negative.
        assert!((signed_distance(DVec3::new(0.5, 0.0, 0.0), &b) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn rotated_box_distance_by_hand() {
        // A 2 x 2 box turned by 45 degrees: its corner points along +x at sqrt(2).
        let b = Primitive::Box(OrientedBox {
            center: DVec3::ZERO,
            half_extents: DVec3::new(1.0, 1.0, 5.0),
            yaw: std::f64::consts::FRAC_PI_4,
        });
        assert!((signed_distance(DVec3::new(3.0, 0.0, 0.0), &b) - (3.0 - 2f64.sqrt())).abs() < 1e-12);
    }

    #[test]
    fn cylinder_distance_by_hand() {
        let c = Primitive::Cylinder(Cylinder { center: DVec2::new(1.0, 1.0), radius: 0.5, z_min: 0.0, z_max: 4.0 });
        assert!((signed_distance(DVec3::new(4.0, 5.0, 2.0), &c) - 4.5).abs() < 1e-12);
        // Above the top cap: straight down to it.
        assert!((signed_distance(DVec3::new(1.0, 1.0, 7.0), &c) - 3.0).abs() < 1e-12);
        // Off the rim diagonally: (0.5 radial, 1 vertical) -> sqrt(1.25).
        assert!((signed_distance(DVec3::new(2.0, 1.0, 5.0), &c) - 1.25f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn ray_hits_by_hand() {
        let b = unit_box();
        let t = ray_hit(DVec3::new(-5.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0), &b).unwrap();
        assert!((t - 2.0).abs() < 1e-12); // enters at x = -1, i.e. 4 m / 2 m per unit
        assert_eq!(ray_hit(DVec3::new(-5.0, 2.0, 0.0), DVec3::X, &b), None);
        assert_eq!(ray_hit(DVec3::new(5.0, 0.0, 0.0), DVec3::X, &b), None); // behind
        assert_eq!(ray_hit(DVec3::ZERO, DVec3::X, &b), Some(0.0)); // inside
        let s = Primitive::Sphere(Sphere { center: DVec3::new(0.0, 0.0, 10.0), radius: 2.0 });
        let t = ray_hit(DVec3::ZERO, DVec3::Z, &s).unwrap();
        assert!((t - 8.0).abs() < 1e-12);
        let c = Primitive::Cylinder(Cylinder { center: DVec2::ZERO, radius: 1.0, z_min: 0.0, z_max: 3.0 });
        // From above, looking down: hits the top cap.
        let t = ray_hit(DVec3::new(0.5, 0.0, 10.0), DVec3::NEG_Z, &c).unwrap();
        assert!((t - 7.0).abs() < 1e-12);
        assert!((ray_hit_ground(DVec3::new(0.0, 0.0, 5.0), DVec3::new(1.0, 0.0, -0.5)).unwrap() - 10.0).abs() < 1e-12);
    }
}
