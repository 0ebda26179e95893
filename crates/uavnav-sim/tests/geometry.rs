//! Property tests of the geometry queries against brute force.

use glam::{DVec2, DVec3};
use proptest::prelude::*;
use uavnav_sim::geometry::query::{ray_hit, signed_distance};
use uavnav_sim::geometry::{Aabb, Cylinder, GridIndex, OrientedBox, Primitive, Sphere};

fn primitive() -> impl Strategy<Value = Primitive> {
    prop_oneof![
        (-5.0..5.0f64, -5.0..5.0f64, 0.0..6.0f64, 0.2..3.0f64, 0.2..3.0f64, 0.2..3.0f64, -3.2..3.2f64).prop_map(
            |(x, y, z, hx, hy, hz, yaw)| Primitive::Box(OrientedBox {
                center: DVec3::new(x, y, z),
                half_extents: DVec3::new(hx, hy, hz),
                yaw
            })
        ),
        (-5.0..5.0f64, -5.0..5.0f64, 0.2..3.0f64, 0.0..4.0f64, 0.3..6.0f64).prop_map(|(x, y, r, z0, h)| {
            Primitive::Cylinder(Cylinder { center: DVec2::new(x, y), radius: r, z_min: z0, z_max: z0 + h })
        }),
        (-5.0..5.0f64, -5.0..5.0f64, 0.0..6.0f64, 0.2..3.0f64)
            .prop_map(|(x, y, z, r)| Primitive::Sphere(Sphere { center: DVec3::new(x, y, z), radius: r })),
    ]
}

/// Whether `p` is inside the solid, decided from the definition of each shape.
fn inside(p: DVec3, prim: &Primitive) -> bool {
    match prim {
        Primitive::Box(b) => {
            let (ax, ay) = b.axes();
            let d = p - b.center;
            let l = DVec3::new(d.truncate().dot(ax), d.truncate().dot(ay), d.z);
            l.abs().cmple(b.half_extents).all()
        }
        Primitive::Cylinder(c) => (p.truncate() - c.center).length() <= c.radius && p.z >= c.z_min && p.z <= c.z_max,
        Primitive::Sphere(s) => (p - s.center).length() <= s.radius,
    }
}

/// Points covering the surface, and the largest distance from any surface
/// point to the nearest sample.
fn surface_samples(prim: &Primitive) -> (Vec<DVec3>, f64) {
    let n = 60;
    let grid = |k: usize| (0..=k).map(move |i| i as f64 / k as f64 * 2.0 - 1.0);
    let mut pts = Vec::new();
    match prim {
        Primitive::Box(b) => {
            let (ax, ay) = b.axes();
            let h = b.half_extents;
            let world = |l: DVec3| b.center + (ax * l.x + ay * l.y).extend(0.0) + DVec3::Z * l.z;
            for a in grid(n) {
                for c in grid(n) {
                    for s in [-1.0, 1.0] {
                        pts.push(world(DVec3::new(s * h.x, a * h.y, c * h.z)));
                        pts.push(world(DVec3::new(a * h.x, s * h.y, c * h.z)));
                        pts.push(world(DVec3::new(a * h.x, c * h.y, s * h.z)));
                    }
                }
            }
            (pts, h.max_element() * 2.0 / n as f64)
        }
        Primitive::Cylinder(c) => {
            for i in 0..4 * n {
                let a = i as f64 / (4 * n) as f64 * std::f64::consts::TAU;
                let dir = DVec2::new(a.cos(), a.sin());
                for k in grid(n) {
                    let z = c.z_min + (k + 1.0) / 2.0 * (c.z_max - c.z_min);
                    pts.push((c.center + dir * c.radius).extend(z));
                    let r = (k + 1.0) / 2.0 * c.radius;
                    pts.push((c.center + dir * r).extend(c.z_min));
                    pts.push((c.center + dir * r).extend(c.z_max));
                }
            }
            (
                pts,
                (c.radius * std::f64::consts::TAU / (4 * n) as f64).max((c.z_max - c.z_min).max(c.radius) / n as f64)
                    * 1.5,
            )
        }
        Primitive::Sphere(s) => {
            for i in 0..=2 * n {
                let th = std::f64::consts::PI * i as f64 / (2 * n) as f64;
                for j in 0..4 * n {
                    let ph = std::f64::consts::TAU * j as f64 / (4 * n) as f64;
                    pts.push(s.center + DVec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * s.radius);
                }
            }
            (pts, s.radius * std::f64::consts::PI / (2 * n) as f64 * 1.5)
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// |signed distance| equals the distance to the nearest of many points
    /// sampled on the surface (to the sampling resolution), and its sign says
    /// whether `p` is inside.
    #[test]
    fn signed_distance_is_the_distance_to_the_surface(prim in primitive(), px in -9.0..9.0f64, py in -9.0..9.0f64, pz in -2.0..10.0f64) {
        let p = DVec3::new(px, py, pz);
        let d = signed_distance(p, &prim);
        prop_assert_eq!(d <= 0.0, inside(p, &prim) || d.abs() < 1e-12);
        let (points, spacing) = surface_samples(&prim);
        let brute = points.iter().map(|q| (*q - p).length()).fold(f64::INFINITY, f64::min);
        prop_assert!((brute - d.abs()).abs() <= spacing, "sdf {} brute {} spacing {}", d, brute, spacing);
    }

    /// The first hit is where a fine march along the ray first enters the solid.
    #[test]
    fn ray_hit_is_the_first_entry(prim in primitive(), o in prop::array::uniform3(-9.0..9.0f64), d in prop::array::uniform3(-1.0..1.0f64)) {
        let (o, d) = (DVec3::from(o), DVec3::from(d));
        prop_assume!(d.length() > 0.1);
        let step = 0.002 / d.length();
        let mut marched = None;
        let mut t = 0.0;
        while t < 40.0 {
            if inside(o + d * t, &prim) {
                marched = Some(t);
                break;
            }
            t += step;
        }
        match (ray_hit(o, d, &prim), marched) {
            (Some(a), Some(b)) => prop_assert!((a - b).abs() <= 2.0 * step, "hit {} march {}", a, b),
            (None, None) => {}
            // A grazing ray can touch a sliver the march steps over.
            (Some(a), None) => prop_assert!(signed_distance(o + d * a, &prim).abs() < 1e-6),
            (None, Some(b)) => prop_assert!(false, "missed, but the march entered at {}", b),
        }
    }

    #[test]
    // Boxes and queries reach past the ±60 m grid: the border cells hold what lies outside.
    fn grid_reports_everything_that_overlaps(boxes in prop::collection::vec((-90.0..90.0f64, -90.0..90.0f64, 0.1..10.0f64), 1..80),
                                             q in (-100.0..100.0f64, -100.0..100.0f64, 0.0..30.0f64, 0.0..30.0f64)) {
        let aabbs: Vec<Aabb> = boxes.iter().map(|&(x, y, h)| Aabb { min: DVec3::new(x - h, y - h, 0.0), max: DVec3::new(x + h, y + h, 1.0) }).collect();
        let grid = GridIndex::build(&aabbs, DVec2::splat(-60.0), DVec2::splat(60.0), 8.0);
        let (min, max) = (DVec2::new(q.0, q.1), DVec2::new(q.0 + q.2, q.1 + q.3));
        let mut got = Vec::new();
        grid.for_each_in_rect(min, max, &mut Default::default(), |k| got.push(k as usize));
        for (k, b) in aabbs.iter().enumerate() {
            let overlaps = b.min.x <= max.x && b.max.x >= min.x && b.min.y <= max.y && b.max.y >= min.y;
            prop_assert!(!overlaps || got.contains(&k));
        }
        let mut dedup = got.clone();
        dedup.sort();
        dedup.dedup();
        prop_assert_eq!(dedup.len(), got.len());
    }
}
