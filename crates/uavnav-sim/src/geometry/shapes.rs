//! The primitives a scene is built from. The ground plane `z = 0` is implicit
//! in every scene and handled by the queries directly.
//!
//! Boxes rotate only about the vertical axis: every house, wall and fence of
//! the paper's scenes is upright, and vertical extrusions are what lets the
//! depth sensor work per image column analytically (see `sensor::depth`).

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// A box of half extents `half_extents`, centred at `center`, turned by `yaw`
/// (radians, counter-clockwise seen from above) about the vertical axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrientedBox {
    pub center: DVec3,
    pub half_extents: DVec3,
    /// Stored in files in degrees, used in radians.
    #[serde(rename = "yaw_deg", with = "crate::degrees", default)]
    pub yaw: f64,
}

/// An upright cylinder: a disc of `radius` around `center` (x, y), extruded
/// from `z_min` to `z_max` (trunks, poles, towers).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cylinder {
    pub center: DVec2,
    pub radius: f64,
    pub z_min: f64,
    pub z_max: f64,
}

/// A ball (tree canopies, lamp heads).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

/// One solid obstacle of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Primitive {
    Box(OrientedBox),
    Cylinder(Cylinder),
    Sphere(Sphere),
}

/// Axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub fn contains_xy(&self, p: DVec2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

impl OrientedBox {
    /// An axis-aligned box standing on `z = z_min`, handy for generators.
    pub fn upright(center_xy: DVec2, half_xy: DVec2, z_min: f64, z_max: f64, yaw: f64) -> Self {
        OrientedBox {
            center: DVec3::new(center_xy.x, center_xy.y, 0.5 * (z_min + z_max)),
            half_extents: DVec3::new(half_xy.x, half_xy.y, 0.5 * (z_max - z_min)),
            yaw,
        }
    }

    /// The box's local x and y axes in world coordinates.
    pub fn axes(&self) -> (DVec2, DVec2) {
        let (s, c) = self.yaw.sin_cos();
        (DVec2::new(c, s), DVec2::new(-s, c))
    }

    /// The four footprint corners, counter-clockwise.
    pub fn corners_xy(&self) -> [DVec2; 4] {
        let (ax, ay) = self.axes();
        let c = self.center.truncate();
        let (hx, hy) = (self.half_extents.x, self.half_extents.y);
        [c + ax * hx + ay * hy, c - ax * hx + ay * hy, c - ax * hx - ay * hy, c + ax * hx - ay * hy]
    }
}

impl Primitive {
    pub fn aabb(&self) -> Aabb {
        match self {
            Primitive::Box(b) => {
                let (s, c) = b.yaw.sin_cos();
                let h = b.half_extents;
                let ex = c.abs() * h.x + s.abs() * h.y;
                let ey = s.abs() * h.x + c.abs() * h.y;
                let e = DVec3::new(ex, ey, h.z);
                Aabb { min: b.center - e, max: b.center + e }
            }
            Primitive::Cylinder(c) => Aabb {
                min: DVec3::new(c.center.x - c.radius, c.center.y - c.radius, c.z_min),
                max: DVec3::new(c.center.x + c.radius, c.center.y + c.radius, c.z_max),
            },
            Primitive::Sphere(s) => {
                Aabb { min: s.center - DVec3::splat(s.radius), max: s.center + DVec3::splat(s.radius) }
            }
        }
    }

    /// Height of the top of the solid, used for shading maps.
    pub fn top(&self) -> f64 {
        self.aabb().max.z
    }

    /// Why a primitive is not a valid solid, if it is not.
    pub fn invalid_reason(&self) -> Option<String> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Primitive::Box(b) => {
                if !finite(&[
                    b.center.x,
                    b.center.y,
                    b.center.z,
                    b.half_extents.x,
                    b.half_extents.y,
                    b.half_extents.z,
                    b.yaw,
                ]) {
                    return Some("box has a non-finite number".into());
                }
                if b.half_extents.min_element() <= 0.0 {
                    return Some(format!("box half_extents must all be > 0, got {:?}", b.half_extents.to_array()));
                }
            }
            Primitive::Cylinder(c) => {
                if !finite(&[c.center.x, c.center.y, c.radius, c.z_min, c.z_max]) {
                    return Some("cylinder has a non-finite number".into());
                }
                if c.radius <= 0.0 {
                    return Some(format!("cylinder radius must be > 0, got {}", c.radius));
                }
                if c.z_max <= c.z_min {
                    return Some(format!("cylinder needs z_max > z_min, got z_min {} z_max {}", c.z_min, c.z_max));
                }
            }
            Primitive::Sphere(s) => {
                if !finite(&[s.center.x, s.center.y, s.center.z, s.radius]) {
                    return Some("sphere has a non-finite number".into());
                }
                if s.radius <= 0.0 {
                    return Some(format!("sphere radius must be > 0, got {}", s.radius));
                }
            }
        }
        None
    }
}
