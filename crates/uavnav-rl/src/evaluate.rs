//! Evaluating a learner: its deterministic policy as a simulator `Policy`,
//! run on fixed seed sets.

use crate::agent::Agent;
use uavnav_sim::rollout::Policy;

/// The learner's deterministic action (tanh(μ) for SAC, μ for TD3/DDPG).
pub struct Greedy<'a> {
    pub agent: &'a mut Agent<f32>,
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
