//! World geometry as plain types with query functions (the rapier/parry habit):
//! shapes in `shapes`, exact distance and ray queries in `query`, and the
//! uniform grid that makes queries cheap in `index`.

pub mod index;
pub mod query;
pub mod shapes;

pub use index::GridIndex;
pub use shapes::{Aabb, Cylinder, OrientedBox, Primitive, Sphere};
