//! The node's topics and their quality of service: inputs as ROS 2's
//! sensor-data profile (best effort, the last few samples, volatile) so a
//! late sample is dropped rather than waited for (a best-effort reader
//! matches writers of either kind); setpoints best effort for live flight;
//! the goal echo and PX4's pair reliable. In lockstep, where the world
//! waits on each setpoint, everything is reliable.

use rustdds::{policy, QosPolicies, QosPolicyBuilder};

/// Topic names (`uavnav ros2 node --image-topic ...`).
#[derive(Clone, Debug, PartialEq)]
pub struct Topics {
    pub image: String,
    pub camera_info: String,
    pub odometry: String,
    pub goal: String,
    pub setpoint: String,
    /// Where the node echoes each goal it accepts.
    pub goal_accepted: String,
    pub px4_mode: String,
    pub px4_setpoint: String,
    /// The world's simulated time and its reset requests (`uavnav ros2 sim`).
    pub clock: String,
    pub reset: String,
}

impl Default for Topics {
    /// A RealSense driver's depth topics, RViz's goal, PX4's bridge.
    fn default() -> Self {
        Topics {
            image: "/camera/depth/image_rect_raw".into(),
            camera_info: "/camera/depth/camera_info".into(),
            odometry: "/odom".into(),
            goal: "/goal_pose".into(),
            setpoint: "/uavnav/setpoint".into(),
            goal_accepted: "/uavnav/goal_accepted".into(),
            px4_mode: "/fmu/in/offboard_control_mode".into(),
            px4_setpoint: "/fmu/in/trajectory_setpoint".into(),
            clock: "/clock".into(),
            reset: "/uavnav/reset".into(),
        }
    }
}

/// ROS 2's `rmw_qos_profile_sensor_data`: best effort, keep last 5, volatile.
pub fn sensor_data() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(policy::Reliability::BestEffort)
        .history(policy::History::KeepLast { depth: 5 })
        .durability(policy::Durability::Volatile)
        .build()
}

/// Reliable, keep last `depth`, volatile (ROS 2's default profile is depth 10).
pub fn reliable(depth: i32) -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(policy::Reliability::Reliable { max_blocking_time: rustdds::Duration::from_millis(100) })
        .history(policy::History::KeepLast { depth })
        .durability(policy::Durability::Volatile)
        .build()
}

/// `/clock`: best effort, the last sample only (rclcpp's `ClockQoS`).
pub fn clock() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(policy::Reliability::BestEffort)
        .history(policy::History::KeepLast { depth: 1 })
        .durability(policy::Durability::Volatile)
        .build()
}
