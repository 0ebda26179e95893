//! World geometry as plain types with query functions (the rapier/parry habit):
//! shapes in `shapes`, exact distance and ray queries in `query`, and the
//! uniform grid that makes queries cheap in `index`; moving solids in
//! `motion` and the continuous crash test against them in `sweep`.

pub mod index;
pub mod motion;
pub mod query;
pub mod shapes;
pub mod sweep;

pub use index::GridIndex;
pub use motion::{Mover, Path};
pub use shapes::{Aabb, Cylinder, OrientedBox, Primitive, Sphere};
