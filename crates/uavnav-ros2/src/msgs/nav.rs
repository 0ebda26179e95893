//! `nav_msgs/Odometry`: the state estimate. Its pose is in
//! `header.frame_id` (the world: `odom` or `map`, ENU by REP 105), its twist
//! in `child_frame_id` (the body, FLU by REP 103).

use super::builtin::Header;
use super::geometry::{PoseWithCovariance, TwistWithCovariance};
use super::Message;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    pub pose: PoseWithCovariance,
    pub twist: TwistWithCovariance,
}

impl Message for Odometry {
    const PACKAGE: &'static str = "nav_msgs";
    const NAME: &'static str = "Odometry";
}
