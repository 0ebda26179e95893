//! The UAV's perception: a forward depth camera reduced to five band risks,
//! or to the nearest depth in each cell of a grid (`cells`).
pub mod camera;
pub mod cells;
pub mod depth;
pub mod mounted;
pub mod pixel;
pub mod solid;
pub use camera::{CameraRows, DepthCamera, Observation};
pub use cells::{Cell, CellScratch};
pub use depth::SensorScratch;
pub use mounted::{MountedScratch, Obstacles};
pub use pixel::PixelScratch;
pub use solid::{Solid, Solids};
