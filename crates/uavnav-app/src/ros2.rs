//! `uavnav ros2 node RUN_DIR`: a trained policy as a ROS 2 node
//! (`uavnav_ros2::node`), on the run's own task, camera and period; and
//! `uavnav ros2 sim SCENARIO`: the scenario's env as a ROS 2 world
//! (`uavnav_ros2::world`) on the test episodes, its episodes written as
//! `uavnav eval` writes them.

use crate::error::{AppError, Result};
use std::path::{Path, PathBuf};
use uavnav_envs::Backends;
use uavnav_rl::config::{env_options_with, limits};
use uavnav_ros2::bag::BagError;
use uavnav_ros2::node::{self, NodeConfig, NodeError, Report, Trained};
pub use uavnav_ros2::topics::Topics;
use uavnav_ros2::world::{self, Flown, Vehicle, WorldConfig, WorldError};
use uavnav_sim::rollout::TEST_SEED_BASE;
use uavnav_sim::{EnvFactory, Scenario, Stop};

/// The node's settings; `period` `None`: the run's control period Δt.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeSettings {
    pub topics: Topics,
    pub max_age: f64,
    pub period: Option<f64>,
    pub px4: bool,
    pub lockstep: bool,
    pub domain_id: u16,
}

fn check_domain(domain_id: u16) -> Result<()> {
    match domain_id {
        0..=232 => Ok(()),
        d => Err(AppError::Invalid(format!("--domain-id = {d} is not allowed: expected 0 to 232"))),
    }
}

/// Flies a policy as a ROS 2 node until `stop`: a run's (`source` a run
/// directory) or an exported model's (`source` a `.onnx` file, with the
/// `ros2-onnx` feature); `log` is told what it does (each line once,
/// warnings at most once a second).
pub fn node(source: &Path, s: &NodeSettings, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Report> {
    if !(s.max_age.is_finite() && s.max_age > 0.0) {
        return Err(AppError::Invalid(format!("--max-age = {} is not allowed: expected seconds > 0", s.max_age)));
    }
    if let Some(p) = s.period.filter(|p| !(p.is_finite() && *p >= 0.0 && *p <= 10.0)) {
        return Err(AppError::Invalid(format!("--period = {p} is not allowed: expected seconds in [0, 10]")));
    }
    check_domain(s.domain_id)?;
    let config = |dt: f64| NodeConfig {
        topics: s.topics.clone(),
        max_age: s.max_age,
        period: s.period.unwrap_or(dt),
        px4: s.px4,
        lockstep: s.lockstep,
        domain_id: s.domain_id,
    };
    let fly = |trained: Trained, policy: &mut dyn uavnav_sim::rollout::Policy, log: &mut dyn FnMut(&str)| {
        let cfg = config(trained.task.dt);
        node::run(trained, policy, &cfg, stop, log).map_err(|e| match e {
            NodeError::Camera(c) => AppError::Invalid(c.to_string()),
            NodeError::Dds(d) => AppError::Failed(d.to_string()),
        })
    };
    if source.extension().is_some_and(|e| e == "onnx") {
        return onnx_node(source, log, fly);
    }
    let (run, mut agent, from) = uavnav_rl::trainer::load_policy(source)?;
    let Some(scenario) = run.scenario().uav() else {
        return Err(AppError::Invalid(format!(
            "{}: scenario {} has no vehicle to fly",
            source.display(),
            run.config().scenario
        )));
    };
    let spec = run.scenario().spec();
    log(&format!("ros2 node: {} seed {} ({from})", run.config().method, run.config().seed));
    let trained =
        Trained { task: &scenario.task, camera: &scenario.camera, obs_dim: spec.obs_dim, act_dim: spec.act_dim };
    fly(trained, &mut uavnav_rl::evaluate::Greedy::new(&mut agent), log)
}

/// An exported model as the node's policy, run by tract.
#[cfg(feature = "ros2-onnx")]
fn onnx_node(
    path: &Path,
    log: &mut dyn FnMut(&str),
    fly: impl FnOnce(Trained, &mut dyn uavnav_sim::rollout::Policy, &mut dyn FnMut(&str)) -> Result<Report>,
) -> Result<Report> {
    let (e, mut policy) = uavnav_onnx::runtime::load(path).map_err(|e| AppError::Invalid(e.to_string()))?;
    log(&format!("ros2 node: {} seed {} ({}, run by tract)", e.method, e.seed, path.display()));
    let trained = Trained { task: &e.task, camera: &e.camera, obs_dim: e.obs_dim, act_dim: e.act_dim };
    fly(trained, &mut policy, log)
}

#[cfg(not(feature = "ros2-onnx"))]
fn onnx_node(
    path: &Path,
    _: &mut dyn FnMut(&str),
    _: impl FnOnce(Trained, &mut dyn uavnav_sim::rollout::Policy, &mut dyn FnMut(&str)) -> Result<Report>,
) -> Result<Report> {
    Err(AppError::Invalid(format!(
        "{}: this uavnav was built without ONNX input to the node; build it with `cargo build --release --features onnx` or pass a run directory",
        path.display()
    )))
}

/// The world's settings (`uavnav ros2 sim` flags).
#[derive(Clone, Debug, PartialEq)]
pub struct SimSettings {
    pub topics: Topics,
    pub lockstep: bool,
    /// Test episodes (seeds `TEST_SEED_BASE + i`).
    pub episodes: usize,
    pub max_age: f64,
    pub rate: f64,
    pub max_wait: f64,
    /// A rosbag2 directory to record to (must not exist).
    pub record: Option<PathBuf>,
    /// A JSON-lines file for the episodes (must not exist).
    pub out: Option<PathBuf>,
    pub domain_id: u16,
}

fn positive(flag: &str, x: f64, most: f64) -> Result<()> {
    match x.is_finite() && x > 0.0 && x <= most {
        true => Ok(()),
        false => Err(AppError::Invalid(format!("{flag} = {x} is not allowed: expected a number in (0, {most}]"))),
    }
}

/// A file or directory to be made: refused if it exists or its directory does not.
fn new_path(flag: &str, p: &Path) -> Result<()> {
    if p.exists() {
        return Err(AppError::Invalid(format!("{flag} {}: already exists; nothing is replaced", p.display())));
    }
    let parent = p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !parent.is_dir() {
        return Err(AppError::Invalid(format!(
            "{flag} {}: the directory {} does not exist",
            p.display(),
            parent.display()
        )));
    }
    Ok(())
}

/// Flies the scenario (with `set`'s env options) as a ROS 2 world until
/// its episodes end or `stop`; writes the finished episodes to `out`.
pub fn sim(scenario: &str, set: &[String], s: &SimSettings, stop: &Stop, log: &mut dyn FnMut(&str)) -> Result<Flown> {
    if s.episodes == 0 || s.episodes > limits::EPISODES {
        return Err(AppError::Invalid(format!(
            "--episodes = {} is not allowed: expected a whole number in [1, {}]",
            s.episodes,
            limits::EPISODES
        )));
    }
    positive("--max-age", s.max_age, 3600.0)?;
    positive("--rate", s.rate, 100.0)?;
    positive("--max-wait", s.max_wait, 3600.0)?;
    check_domain(s.domain_id)?;
    for (flag, p) in [("--record", &s.record), ("--out", &s.out)] {
        if let Some(p) = p {
            new_path(flag, p)?;
        }
    }
    let options = env_options_with(&Default::default(), set)?;
    let resolved = Scenario::resolve(scenario, &options)?;
    let Some(cfg) = resolved.uav() else {
        return Err(AppError::Invalid(format!("scenario {scenario} has no vehicle to fly: expected a UAV scenario")));
    };
    let mut env = Backends.make(&resolved, 1)?.remove(0);
    let wc = WorldConfig {
        topics: s.topics.clone(),
        frames: Default::default(),
        lockstep: s.lockstep,
        seeds: (0..s.episodes as u64).map(|i| TEST_SEED_BASE + i).collect(),
        max_age: s.max_age,
        rate: s.rate,
        max_wait: s.max_wait,
        record: s.record.clone(),
        domain_id: s.domain_id,
    };
    let v = Vehicle { env: env.as_mut(), task: &cfg.task, camera: &cfg.camera };
    let flown = world::run(v, &wc, stop, log).map_err(|e| match e {
        WorldError::Bag(b @ BagError::Exists(_)) => AppError::Invalid(b.to_string()),
        e => AppError::Failed(e.to_string()),
    })?;
    if let Some(out) = &s.out {
        let text = uavnav_rl::jsonl::lines(&flown.episodes);
        uavnav_sim::scene::file::write_atomic(out, text.as_bytes())
            .map_err(|e| AppError::File(format!("{}: cannot write: {e}", out.display())))?;
    }
    Ok(flown)
}
