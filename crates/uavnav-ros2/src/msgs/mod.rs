//! The ROS 2 messages the node and the world exchange, as serde records
//! whose fields are the `.msg` files' in order: DDS carries them in CDR
//! (XCDR1, little endian), which serialises a struct as its fields one
//! after the other, a fixed array as its elements, a sequence or string
//! with a `u32` length first. Each type names its DDS type
//! (`sensor_msgs::msg::dds_::Image_`, as rmw maps `sensor_msgs/msg/Image`).
//! The standard messages are ROS 2 Humble's through Jazzy's (unchanged
//! between them); PX4's are `px4_msgs` release/1.15.

pub mod builtin;
pub mod definitions;
pub mod geometry;
pub mod nav;
pub mod px4;
pub mod sensor;

/// A message type: its ROS package and name (`sensor_msgs`, `Image`).
pub trait Message: serde::Serialize + serde::de::DeserializeOwned + 'static {
    const PACKAGE: &'static str;
    const NAME: &'static str;
}

/// CDR's encapsulation header for little-endian XCDR1 (`CDR_LE`), which a
/// serialized message (in DDS and in a rosbag2 file) starts with.
pub const CDR_LE: [u8; 4] = [0, 1, 0, 0];

/// A message as its serialized bytes: the header, then little-endian CDR.
pub fn to_cdr<M: Message>(m: &M) -> Vec<u8> {
    let mut out = CDR_LE.to_vec();
    out.extend(cdr_encoding::to_vec::<M, byteorder::LittleEndian>(m).expect("our messages serialise"));
    out
}

/// A message from its serialized bytes (`to_cdr`'s), if they are one.
pub fn from_cdr<M: Message>(bytes: &[u8]) -> Result<M, String> {
    match bytes {
        [0, 1, _, _, body @ ..] => {
            cdr_encoding::from_bytes::<M, byteorder::LittleEndian>(body).map(|(m, _)| m).map_err(|e| e.to_string())
        }
        [0, 0, _, _, body @ ..] => {
            cdr_encoding::from_bytes::<M, byteorder::BigEndian>(body).map(|(m, _)| m).map_err(|e| e.to_string())
        }
        _ => Err("not CDR (no XCDR1 encapsulation header)".into()),
    }
}
