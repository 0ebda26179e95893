//! Evaluating a learner: its deterministic policy as a simulator `Policy`,
//! run on fixed seed sets, with the DPCA gate averaged over every action.

use crate::agent::Agent;
use uavnav_sim::rollout::{self, BadAction, Episode, Policy};
use uavnav_sim::{Env, Stop};

/// The learner's deterministic action (tanh(μ) for SAC, μ for TD3/DDPG).
pub struct Greedy<'a> {
    agent: &'a mut Agent<f32>,
    buf: Vec<f32>,
}

impl<'a> Greedy<'a> {
    pub fn new(agent: &'a mut Agent<f32>) -> Self {
        Greedy { agent, buf: Vec::new() }
    }
}

impl Policy for Greedy<'_> {
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        self.agent.act_greedy(1, obs, &mut self.buf);
        action.copy_from_slice(&self.buf);
    }
}

/// Episodes of an evaluation and, for a DPCA actor, the mean gate g per
/// state feature over all of its actions (Eq. 29; what the gate attends to).
pub struct Evaluation {
    pub episodes: Vec<Episode>,
    pub mean_gate: Option<Vec<f64>>,
}

/// The greedy policy on the episodes `seeds`, recording trajectories if
/// asked; `None` if `stop` was requested before it ended.
pub fn evaluate(
    agent: &mut Agent<f32>,
    env: &mut dyn Env,
    seeds: impl IntoIterator<Item = u64>,
    record: bool,
    stop: &Stop,
) -> Result<Option<Evaluation>, BadAction> {
    let mut gate = GateMean { inner: Greedy::new(agent), sum: Vec::new(), n: 0 };
    let Some(episodes) = rollout::evaluate(env, &mut gate, seeds, record, stop)? else { return Ok(None) };
    let n = gate.n as f64;
    let mean_gate = (gate.n > 0).then(|| gate.sum.iter().map(|s| s / n).collect());
    Ok(Some(Evaluation { episodes, mean_gate }))
}

/// The greedy policy, summing the DPCA gate of every action taken.
struct GateMean<'a> {
    inner: Greedy<'a>,
    sum: Vec<f64>,
    n: u64,
}

impl Policy for GateMean<'_> {
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        self.inner.act(obs, action);
        if let Some(g) = self.inner.agent.gate() {
            if self.sum.is_empty() {
                self.sum = vec![0.0; g.len()];
            }
            for (s, x) in self.sum.iter_mut().zip(g) {
                *s += x;
            }
            self.n += 1;
        }
    }
}
