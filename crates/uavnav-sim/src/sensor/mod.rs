//! The UAV's perception: a forward depth camera reduced to five band risks.
pub mod camera;
pub mod depth;
pub mod pixel;
pub use camera::{CameraRows, DepthCamera};
pub use depth::{SensorScratch, Solid, Solids};
pub use pixel::PixelScratch;
