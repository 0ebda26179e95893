//! Obstacles as the camera sees them: each primitive prepared once per
//! world (its footprint's axes and its height range), and the set of them
//! at one instant, the fixed ones behind their grid index and the moving
//! ones placed where they are then.

use crate::geometry::{GridIndex, Primitive};
use glam::{DVec2, DVec3};

/// A primitive prepared for the camera: trigonometry done once per world.
#[derive(Clone, Copy, Debug)]
pub enum Solid {
    Extrusion(Extrusion),
    Ball { center: DVec3, radius: f64 },
}

/// An upright solid: a footprint (box or disc) between two heights.
#[derive(Clone, Copy, Debug)]
pub struct Extrusion {
    pub footprint: Footprint,
    pub z_min: f64,
    pub z_max: f64,
}

#[derive(Clone, Copy, Debug)]
pub enum Footprint {
    /// Rectangle: centre, unit axes, half extents.
    Rect {
        center: DVec2,
        ax: DVec2,
        ay: DVec2,
        hx: f64,
        hy: f64,
    },
    Disc {
        center: DVec2,
        radius: f64,
    },
}

impl From<&Primitive> for Solid {
    fn from(p: &Primitive) -> Self {
        match p {
            Primitive::Box(b) => {
                let (ax, ay) = b.axes();
                Solid::Extrusion(Extrusion {
                    footprint: Footprint::Rect {
                        center: b.center.truncate(),
                        ax,
                        ay,
                        hx: b.half_extents.x,
                        hy: b.half_extents.y,
                    },
                    z_min: b.center.z - b.half_extents.z,
                    z_max: b.center.z + b.half_extents.z,
                })
            }
            Primitive::Cylinder(c) => Solid::Extrusion(Extrusion {
                footprint: Footprint::Disc { center: c.center, radius: c.radius },
                z_min: c.z_min,
                z_max: c.z_max,
            }),
            Primitive::Sphere(s) => Solid::Ball { center: s.center, radius: s.radius },
        }
    }
}

/// The obstacles as the camera sees them at one instant: the fixed ones
/// behind their grid index, and the moving ones placed at that instant (few,
/// so not indexed).
#[derive(Clone, Copy, Debug)]
pub struct Solids<'a> {
    pub fixed: &'a [Solid],
    pub index: &'a GridIndex,
    pub moving: &'a [Solid],
}
