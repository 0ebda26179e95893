//! PX4's offboard pair (`px4_msgs` release/1.15, through its uXRCE-DDS
//! bridge on `/fmu/in/...`): `OffboardControlMode` says which setpoint
//! fields PX4 is to track (here: velocity), and must arrive at 2 Hz or more
//! for PX4 to stay in offboard mode; `TrajectorySetpoint` carries them, in
//! NED (metres, m/s, rad), every field not controlled NaN. Timestamps are
//! microseconds.

use super::Message;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OffboardControlMode {
    pub timestamp: u64,
    pub position: bool,
    pub velocity: bool,
    pub acceleration: bool,
    pub attitude: bool,
    pub body_rate: bool,
    pub thrust_and_torque: bool,
    pub direct_actuator: bool,
}

impl Message for OffboardControlMode {
    const PACKAGE: &'static str = "px4_msgs";
    const NAME: &'static str = "OffboardControlMode";
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectorySetpoint {
    pub timestamp: u64,
    pub position: [f32; 3],
    pub velocity: [f32; 3],
    pub acceleration: [f32; 3],
    pub jerk: [f32; 3],
    pub yaw: f32,
    pub yawspeed: f32,
}

impl Message for TrajectorySetpoint {
    const PACKAGE: &'static str = "px4_msgs";
    const NAME: &'static str = "TrajectorySetpoint";
}
