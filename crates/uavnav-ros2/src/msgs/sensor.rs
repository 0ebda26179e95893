//! `sensor_msgs/Image` and `sensor_msgs/CameraInfo`: a depth image (REP
//! 118: planar depth along the optical axis, `32FC1` in metres or `16UC1`
//! in millimetres, 0 or NaN where there is no measurement) and its
//! camera's intrinsics.

use super::builtin::Header;
use super::Message;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Image {
    pub header: Header,
    pub height: u32,
    pub width: u32,
    pub encoding: String,
    pub is_bigendian: u8,
    /// Bytes per row.
    pub step: u32,
    /// As a CDR sequence: a `u32` length, then the bytes (serde_bytes would
    /// drop the length: the CDR codec writes `serialize_bytes` bare).
    pub data: Vec<u8>,
}

impl Message for Image {
    const PACKAGE: &'static str = "sensor_msgs";
    const NAME: &'static str = "Image";
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RegionOfInterest {
    pub x_offset: u32,
    pub y_offset: u32,
    pub height: u32,
    pub width: u32,
    pub do_rectify: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CameraInfo {
    pub header: Header,
    pub height: u32,
    pub width: u32,
    pub distortion_model: String,
    /// The distortion coefficients (all 0 for a rectified image).
    pub d: Vec<f64>,
    /// The intrinsic matrix K, row-major: fx 0 cx / 0 fy cy / 0 0 1.
    pub k: [f64; 9],
    pub r: [f64; 9],
    pub p: [f64; 12],
    pub binning_x: u32,
    pub binning_y: u32,
    pub roi: RegionOfInterest,
}

impl Message for CameraInfo {
    const PACKAGE: &'static str = "sensor_msgs";
    const NAME: &'static str = "CameraInfo";
}
