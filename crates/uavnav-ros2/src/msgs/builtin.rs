//! `builtin_interfaces/Time`, `std_msgs/Header`, `rosgraph_msgs/Clock`,
//! `std_msgs/Empty`.

use super::Message;
use serde::{Deserialize, Serialize};

/// A time: seconds and nanoseconds (ROS time, or simulated time with `/clock`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}

impl Time {
    /// The time `t` seconds after zero, to the nanosecond (`t` finite, ≥ 0).
    pub fn from_seconds(t: f64) -> Time {
        let ns = (t * 1e9).round() as i64;
        Time { sec: (ns / 1_000_000_000) as i32, nanosec: (ns % 1_000_000_000) as u32 }
    }

    pub fn seconds(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }

    /// Whether it is a time at all: nanoseconds below one second.
    pub fn is_valid(&self) -> bool {
        self.nanosec < 1_000_000_000
    }
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}

/// `/clock`: the simulated time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    pub clock: Time,
}

impl Message for Clock {
    const PACKAGE: &'static str = "rosgraph_msgs";
    const NAME: &'static str = "Clock";
}

/// `std_msgs/Empty`: rosidl gives an empty message one byte (its IDL's
/// `structure_needs_at_least_one_member`), which is what DDS carries.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Empty {
    pub structure_needs_at_least_one_member: u8,
}

impl Message for Empty {
    const PACKAGE: &'static str = "std_msgs";
    const NAME: &'static str = "Empty";
}
