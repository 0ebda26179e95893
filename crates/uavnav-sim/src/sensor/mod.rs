//! The UAV's perception: a forward depth camera reduced to five band risks.
pub mod depth;
pub use depth::{DepthCamera, SensorScratch, Solid};
