//! A trained run's policy outside training: the deterministic action for
//! observations (Python's `uavnav.load_policy`, onboard-style inference),
//! and its tensors under their PyTorch names (`uavnav.export_sb3`).

use crate::error::{AppError, Result};
use std::path::Path;
use uavnav_rl::agent::Agent;
use uavnav_rl::checkpoint::PolicySource;

/// A run's greedy policy: `tanh(μ)` for SAC's actor, μ for TD3's and DDPG's.
pub struct Policy {
    agent: Agent<f32>,
    pub obs_dim: usize,
    pub act_dim: usize,
    pub method: String,
    pub scenario: String,
}

impl Policy {
    /// From the run's newest complete checkpoint, or its `model.safetensors`
    /// where it keeps none (published runs).
    pub fn load(dir: &Path) -> Result<Self> {
        let (run, agent, _) = uavnav_rl::trainer::load_policy(dir)?;
        let spec = run.scenario().spec();
        let (cfg, obs_dim, act_dim) = (run.config(), spec.obs_dim, spec.act_dim);
        Ok(Policy { agent, obs_dim, act_dim, method: cfg.method.clone(), scenario: cfg.scenario.clone() })
    }

    /// The actions of `n` observations (`n × obs_dim`, row-major, finite)
    /// into `out` (`n × act_dim`).
    pub fn act(&mut self, n: usize, obs: &[f32], out: &mut Vec<f32>) -> Result<()> {
        if n == 0 || obs.len() != n * self.obs_dim {
            return Err(AppError::Invalid(format!(
                "{} observation values for {n} observations: expected {} per observation",
                obs.len(),
                self.obs_dim
            )));
        }
        if let Some(i) = obs.iter().position(|v| !v.is_finite()) {
            return Err(AppError::Invalid(format!("observation value {} at flat index {i} is not finite", obs[i])));
        }
        self.agent.act_greedy(n, obs, out);
        out.truncate(n * self.act_dim);
        Ok(())
    }
}

/// A run's tensors for another framework.
pub struct Tensors {
    /// The run's resolved config, as JSON.
    pub config: String,
    /// Where they were read from: `"checkpoint"` (every network with its
    /// target and the optimizer moments) or `"model"` (the networks and
    /// SAC's temperature, as `model.safetensors` keeps them).
    pub source: &'static str,
    /// Each tensor, flat, in PyTorch's row-major `[out, in]` order, under
    /// its PyTorch name.
    pub named: Vec<(String, Vec<f32>)>,
}

pub fn tensors(dir: &Path) -> Result<Tensors> {
    let (run, mut agent, source) = uavnav_rl::trainer::load_policy(dir)?;
    let mut out = Vec::new();
    let mut put = |name: &str, v: &mut Vec<f32>| out.push((name.to_string(), v.clone()));
    let kind = match source {
        PolicySource::Checkpoint(_) => {
            agent.visit_state(&mut put);
            "checkpoint"
        }
        PolicySource::Model(_) => {
            agent.visit_model(&mut put);
            "model"
        }
    };
    let config = serde_json::to_string(run.config()).map_err(|e| AppError::Failed(e.to_string()))?;
    Ok(Tensors { config, source: kind, named: out })
}
