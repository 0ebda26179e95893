//! The node's topics and their quality of service: inputs as ROS 2's
//! sensor-data profile (best effort, the last few samples, volatile) so a
//! late sample is dropped rather than waited for; the goal reliable (it is
//! sent once); setpoints best effort for live flight, or reliable where the
//! world waits on each one (lockstep).

use rustdds::{policy, QosPolicies, QosPolicyBuilder};

/// Topic names (`uavnav ros2 node --image-topic ...`).
#[derive(Clone, Debug, PartialEq)]
pub struct Topics {
    pub image: String,
    pub camera_info: String,
    pub odometry: String,
    pub goal: String,
    pub setpoint: String,
    pub px4_mode: String,
    pub px4_setpoint: String,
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
            px4_mode: "/fmu/in/offboard_control_mode".into(),
            px4_setpoint: "/fmu/in/trajectory_setpoint".into(),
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
