//! `uavnav ros2 node RUN_DIR`: a trained policy as a ROS 2 node (docs/ros2.md).

use anyhow::Result;
use clap::{Args, Subcommand};
use std::path::PathBuf;
use uavnav_app::ros2::{NodeSettings, Topics};
use uavnav_app::Stop;

#[derive(Subcommand)]
pub enum Ros2Cmd {
    /// Fly a trained policy: depth image, camera info, odometry and goal in, a velocity setpoint out.
    Node(NodeArgs),
}

#[derive(Args)]
pub struct NodeArgs {
    /// The run directory whose policy flies.
    pub run_dir: PathBuf,
    #[arg(long, default_value_t = Topics::default().image)]
    pub image_topic: String,
    #[arg(long, default_value_t = Topics::default().camera_info)]
    pub camera_info_topic: String,
    #[arg(long, default_value_t = Topics::default().odometry)]
    pub odometry_topic: String,
    #[arg(long, default_value_t = Topics::default().goal)]
    pub goal_topic: String,
    #[arg(long, default_value_t = Topics::default().setpoint)]
    pub setpoint_topic: String,
    /// The oldest an image or odometry may be, seconds; older, the node hovers.
    #[arg(long, default_value_t = 0.5)]
    pub max_age: f64,
    /// Seconds between control steps (default: the run's control period; 0: every image).
    #[arg(long)]
    pub period: Option<f64>,
    /// Also publish PX4's offboard pair (/fmu/in/offboard_control_mode, /fmu/in/trajectory_setpoint).
    #[arg(long)]
    pub px4: bool,
    /// Publish setpoints reliably (a world that waits on each one) instead of best effort.
    #[arg(long)]
    pub reliable: bool,
    /// The DDS domain (ROS_DOMAIN_ID).
    #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
    pub domain_id: u16,
}

pub fn run(c: Ros2Cmd, stop: &Stop) -> Result<()> {
    let Ros2Cmd::Node(a) = c;
    let topics = Topics {
        image: a.image_topic,
        camera_info: a.camera_info_topic,
        odometry: a.odometry_topic,
        goal: a.goal_topic,
        setpoint: a.setpoint_topic,
        ..Topics::default()
    };
    let s = NodeSettings {
        topics,
        max_age: a.max_age,
        period: a.period,
        px4: a.px4,
        reliable: a.reliable,
        domain_id: a.domain_id,
    };
    let r = uavnav_app::ros2::node(&a.run_dir, &s, stop, &mut |line| eprintln!("{line}"))?;
    let latency = r.latency().map_or(String::new(), |(median, p99)| {
        format!(
            "; image in to setpoint out: median {median:.2} ms, p99 {p99:.2} ms over {} steps",
            r.latencies_ms.len()
        )
    });
    eprintln!(
        "ros2 node: stopped after {} setpoints ({} of them hovers), {} messages dropped{latency}",
        r.setpoints, r.hovers, r.dropped
    );
    Ok(())
}
