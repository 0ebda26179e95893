//! AirSim's records as its RPC carries them: msgpack maps with AirSim's own
//! field names (`x_val`, `has_collided`, ...), as `airsim/types.py` and the
//! server's adaptors define them. Metres, seconds, NED, quaternions w, x, y, z.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vector3r {
    pub x_val: f64,
    pub y_val: f64,
    pub z_val: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quaternionr {
    pub w_val: f64,
    pub x_val: f64,
    pub y_val: f64,
    pub z_val: f64,
}

impl Default for Quaternionr {
    fn default() -> Self {
        Quaternionr { w_val: 1.0, x_val: 0.0, y_val: 0.0, z_val: 0.0 }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub position: Vector3r,
    pub orientation: Quaternionr,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollisionInfo {
    pub has_collided: bool,
    pub normal: Vector3r,
    pub impact_point: Vector3r,
    pub position: Vector3r,
    pub penetration_depth: f64,
    /// Nanoseconds of simulated time.
    pub time_stamp: u64,
    pub object_name: String,
    pub object_id: i64,
}

impl Default for CollisionInfo {
    fn default() -> Self {
        CollisionInfo {
            has_collided: false,
            normal: Vector3r::default(),
            impact_point: Vector3r::default(),
            position: Vector3r::default(),
            penetration_depth: 0.0,
            time_stamp: 0,
            object_name: String::new(),
            object_id: -1,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GeoPoint {
    pub latitude: f64,
    pub longitude: f64,
    pub altitude: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct KinematicsState {
    pub position: Vector3r,
    pub orientation: Quaternionr,
    pub linear_velocity: Vector3r,
    pub angular_velocity: Vector3r,
    pub linear_acceleration: Vector3r,
    pub angular_acceleration: Vector3r,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RcData {
    pub timestamp: u64,
    pub pitch: f64,
    pub roll: f64,
    pub throttle: f64,
    pub yaw: f64,
    pub switch1: u32,
    pub switch2: u32,
    pub switch3: u32,
    pub switch4: u32,
    pub switch5: u32,
    pub switch6: u32,
    pub switch7: u32,
    pub switch8: u32,
    pub is_initialized: bool,
    pub is_valid: bool,
}

/// `airsim.LandedState`: 0 landed, 1 flying.
pub const LANDED: i64 = 0;
pub const FLYING: i64 = 1;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MultirotorState {
    pub collision: CollisionInfo,
    pub kinematics_estimated: KinematicsState,
    pub gps_location: GeoPoint,
    pub timestamp: u64,
    pub landed_state: i64,
    pub rc_data: RcData,
    pub ready: bool,
    pub ready_message: String,
    pub can_arm: bool,
}

/// `airsim.YawMode`: a rate in deg/s, or an angle in degrees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct YawMode {
    pub is_rate: bool,
    pub yaw_or_rate: f64,
}

/// `airsim.ImageType`.
pub mod image_type {
    pub const SCENE: i64 = 0;
    pub const DEPTH_PLANAR: i64 = 1;
    pub const DEPTH_PERSPECTIVE: i64 = 2;
    pub const DEPTH_VIS: i64 = 3;
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImageRequest {
    pub camera_name: String,
    pub image_type: i64,
    pub pixels_as_float: bool,
    pub compress: bool,
}

/// What `simGetImages` answers per request (the server only writes these,
/// with [`ImageResponse::into_value`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImageResponse {
    #[serde(skip)]
    pub image_data_uint8: Vec<u8>,
    #[serde(skip)]
    pub image_data_float: Vec<f32>,
    pub camera_position: Vector3r,
    pub camera_orientation: Quaternionr,
    pub time_stamp: u64,
    pub message: String,
    pub pixels_as_float: bool,
    pub compress: bool,
    pub width: i64,
    pub height: i64,
    pub image_type: i64,
}

impl ImageResponse {
    /// The record as AirSim sends it, its pixels put into the map as values
    /// directly: a 90×60 float image through serde's bytes and back cost
    /// about as much as casting it. Bytes go as msgpack `bin` (the client
    /// reads them with `np.frombuffer`), floats as float32.
    pub fn into_value(self) -> Result<rmpv::Value, String> {
        use rmpv::Value;
        let mut v = crate::args::record(&self)?;
        let Value::Map(fields) = &mut v else { return Err("an image record is not a map".into()) };
        let floats = self.image_data_float.into_iter().map(Value::F32).collect();
        fields.insert(0, ("image_data_float".into(), Value::Array(floats)));
        fields.insert(0, ("image_data_uint8".into(), Value::Binary(self.image_data_uint8)));
        Ok(v)
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ProjectionMatrix {
    pub matrix: Vec<Vec<f64>>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CameraInfo {
    pub pose: Pose,
    pub fov: f64,
    pub proj_mat: ProjectionMatrix,
}
