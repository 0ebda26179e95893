//! `uavnav ros2 node RUN_DIR`: a trained policy as a ROS 2 node
//! (`uavnav_ros2::node`), on the run's own task, camera and period.

use crate::error::{AppError, Result};
use std::path::Path;
use uavnav_ros2::node::{self, NodeConfig, NodeError, Report, Trained};
pub use uavnav_ros2::topics::Topics;
use uavnav_sim::Stop;

/// The node's settings; `period` `None`: the run's control period Δt.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeSettings {
    pub topics: Topics,
    pub max_age: f64,
    pub period: Option<f64>,
    pub px4: bool,
    pub reliable: bool,
    pub domain_id: u16,
}

/// Flies the run's policy as a ROS 2 node until `stop`; `log` is told what
/// it does (each line once, warnings at most once a second).
pub fn node(dir: &Path, s: &NodeSettings, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Report> {
    if !(s.max_age.is_finite() && s.max_age > 0.0) {
        return Err(AppError::Invalid(format!("--max-age = {} is not allowed: expected seconds > 0", s.max_age)));
    }
    if let Some(p) = s.period.filter(|p| !(p.is_finite() && *p >= 0.0 && *p <= 10.0)) {
        return Err(AppError::Invalid(format!("--period = {p} is not allowed: expected seconds in [0, 10]")));
    }
    if s.domain_id > 232 {
        return Err(AppError::Invalid(format!("--domain-id = {} is not allowed: expected 0 to 232", s.domain_id)));
    }
    let (run, mut agent, source) = uavnav_rl::trainer::load_policy(dir)?;
    let Some(scenario) = run.scenario().uav() else {
        return Err(AppError::Invalid(format!(
            "{}: scenario {} has no vehicle to fly",
            dir.display(),
            run.config().scenario
        )));
    };
    let spec = run.scenario().spec();
    let cfg = NodeConfig {
        topics: s.topics.clone(),
        max_age: s.max_age,
        period: s.period.unwrap_or(scenario.task.dt),
        px4: s.px4,
        reliable: s.reliable,
        domain_id: s.domain_id,
    };
    log(&format!("ros2 node: {} seed {} ({source})", run.config().method, run.config().seed));
    let trained =
        Trained { task: &scenario.task, camera: &scenario.camera, obs_dim: spec.obs_dim, act_dim: spec.act_dim };
    let mut policy = uavnav_rl::evaluate::Greedy::new(&mut agent);
    node::run(trained, &mut policy, &cfg, stop, log).map_err(|e| match e {
        NodeError::Camera(c) => AppError::Invalid(c.to_string()),
        NodeError::Dds(d) => AppError::Failed(d),
    })
}
