//! `uavnav ros2 node RUN_DIR`: a trained policy as a ROS 2 node; `uavnav
//! ros2 sim SCENARIO`: our simulator as a ROS 2 world (docs/ros2.md).

use anyhow::Result;
use clap::{Args, Subcommand};
use std::path::PathBuf;
use uavnav_app::ros2::{NodeSettings, SimSettings, Topics};
use uavnav_app::Stop;
use uavnav_app::Summary;

#[derive(Subcommand)]
pub enum Ros2Cmd {
    /// Fly a trained policy: depth image, camera info, odometry and goal in, a velocity setpoint out.
    Node(NodeArgs),
    /// Our simulator as a ROS 2 world: depth image, camera info, odometry, goal and /clock out, a velocity setpoint in.
    Sim(SimArgs),
}

/// The topics both commands share.
#[derive(Args)]
pub struct TopicArgs {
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
}

impl TopicArgs {
    fn topics(self) -> Topics {
        Topics {
            image: self.image_topic,
            camera_info: self.camera_info_topic,
            odometry: self.odometry_topic,
            goal: self.goal_topic,
            setpoint: self.setpoint_topic,
            ..Topics::default()
        }
    }
}

#[derive(Args)]
pub struct NodeArgs {
    /// A run directory whose policy flies, or an exported POLICY.onnx (a build with `--features onnx`).
    pub run_dir: PathBuf,
    #[command(flatten)]
    pub topics: TopicArgs,
    /// The oldest an image or odometry may be, seconds; older, the node hovers.
    #[arg(long, default_value_t = 0.5)]
    pub max_age: f64,
    /// Seconds between control steps (default: the run's control period; 0: every image).
    #[arg(long)]
    pub period: Option<f64>,
    /// Also publish PX4's offboard pair (/fmu/in/offboard_control_mode, /fmu/in/trajectory_setpoint).
    #[arg(long)]
    pub px4: bool,
    /// Step with a world that waits on each setpoint (`uavnav ros2 sim --lockstep`): every topic reliable, one setpoint per image.
    #[arg(long)]
    pub lockstep: bool,
    /// The DDS domain (ROS_DOMAIN_ID).
    #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
    pub domain_id: u16,
}

#[derive(Args)]
pub struct SimArgs {
    /// A built-in scenario, a scenario .toml or a scene .json.
    pub scenario: String,
    /// An env option over the scenario's, e.g. --set env.wind_mean=[2,0,0] (repeatable).
    #[arg(long = "set", value_name = "env.KEY=VALUE")]
    pub set: Vec<String>,
    #[command(flatten)]
    pub topics: TopicArgs,
    /// Advance one step per setpoint stamped with the step's image (with `uavnav ros2 node --lockstep`).
    #[arg(long)]
    pub lockstep: bool,
    /// Test episodes (seeds 1000000, 1000001, ...), at most 10000.
    #[arg(long, default_value_t = 10)]
    pub episodes: usize,
    /// In real time: simulated seconds per second.
    #[arg(long, default_value_t = 1.0)]
    pub rate: f64,
    /// In real time: the oldest setpoint still flown, seconds; older, the vehicle hovers.
    #[arg(long, default_value_t = 0.5)]
    pub max_age: f64,
    /// In lockstep: seconds to wait for an answer before giving up.
    #[arg(long, default_value_t = 60.0)]
    pub max_wait: f64,
    /// Record the flight as a rosbag2 (MCAP) in this new directory.
    #[arg(long, value_name = "DIR")]
    pub record: Option<PathBuf>,
    /// Write the episodes (as eval_episodes.jsonl) to this new file.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
    /// The DDS domain (ROS_DOMAIN_ID).
    #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
    pub domain_id: u16,
}

pub fn run(c: Ros2Cmd, stop: &Stop) -> Result<()> {
    match c {
        Ros2Cmd::Node(a) => node(a, stop),
        Ros2Cmd::Sim(a) => sim(a, stop),
    }
}

fn sim(a: SimArgs, stop: &Stop) -> Result<()> {
    let s = SimSettings {
        topics: a.topics.topics(),
        lockstep: a.lockstep,
        episodes: a.episodes,
        max_age: a.max_age,
        rate: a.rate,
        max_wait: a.max_wait,
        record: a.record,
        out: a.out.clone(),
        domain_id: a.domain_id,
    };
    let f = uavnav_app::ros2::sim(&a.scenario, &a.set, &s, stop, &mut |line| eprintln!("{line}"))?;
    super::eval::report("ros2 sim", &a.scenario, &Summary::of(&f.episodes), a.json)?;
    if !a.json {
        println!("  episodes flown      {} of {}", f.episodes.len(), a.episodes);
        println!("  setpoints flown     {}", f.setpoints);
        println!("  messages dropped    {}", f.dropped);
        println!("  resets              {}", f.resets);
        if let Some(b) = &f.bag {
            println!("  recorded to         {}", b.display());
        }
        if let Some(o) = &a.out {
            println!("  episodes written to {}", o.display());
        }
    }
    Ok(())
}

fn node(a: NodeArgs, stop: &Stop) -> Result<()> {
    let s = NodeSettings {
        topics: a.topics.topics(),
        max_age: a.max_age,
        period: a.period,
        px4: a.px4,
        lockstep: a.lockstep,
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
