//! One learner behind one interface: SAC, or TD3 (DDPG being a TD3
//! configuration), built from a run's switches.

use crate::algo::sac::{Sac, SacConfig};
use crate::algo::td3::Td3;
use crate::algo::{ddpg, td3::Td3Config, AlgorithmKind, UpdateStats};
use crate::config::RunConfig;
use crate::policy::NetSpec;
use crate::replay::Batch;
use rand::{Rng, RngExt};
use rand_distr::{Distribution, Normal, StandardNormal};
use serde::{Deserialize, Serialize};
use uavnav_nn::{Adam, Name, Params, Scalar};

/// The scalar state of a learner: Adam's step counts (their bias
/// corrections depend on them) and TD3's update count (its policy delay).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Counters {
    Sac { actor_steps: u64, critic_steps: u64, alpha_steps: u64 },
    Td3 { actor_steps: u64, critic_steps: u64, updates: u64 },
}

#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // one learner per run: size does not matter
pub enum Agent<T: Scalar> {
    Sac(Sac<T>),
    Td3(Td3<T>),
}

impl<T: Scalar> Agent<T> {
    /// The learner of `cfg` on networks of shape `spec` (`RunConfig::net_spec`).
    pub fn new(cfg: &RunConfig, spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (t, act_dim) = (&cfg.train, spec.act_dim);
        match cfg.algorithm {
            AlgorithmKind::Sac => Agent::Sac(Sac::new(
                SacConfig {
                    gamma: t.gamma,
                    tau: t.tau,
                    lr: t.lr,
                    target_entropy: cfg.sac.target_entropy.unwrap_or(-(act_dim as f64)),
                    initial_alpha: cfg.sac.initial_alpha,
                },
                spec,
                rng,
            )),
            AlgorithmKind::Td3 | AlgorithmKind::Ddpg => {
                let c = if cfg.algorithm == AlgorithmKind::Td3 {
                    Td3Config {
                        policy_delay: cfg.td3.policy_delay,
                        target_noise: cfg.td3.target_noise,
                        target_noise_clip: cfg.td3.target_noise_clip,
                        ..Td3Config::td3(t.gamma, t.tau, t.lr)
                    }
                } else {
                    ddpg::config(t.gamma, t.tau, t.lr)
                };
                Agent::Td3(Td3::new(c, spec, rng))
            }
        }
    }

    pub fn act_dim(&self) -> usize {
        match self {
            Agent::Sac(s) => s.actor.act_dim(),
            Agent::Td3(t) => t.actor.act_dim(),
        }
    }

    /// An exploration action for one observation: a sample of the policy
    /// (SAC), or μ(s) plus Gaussian noise of std `noise`, clipped (TD3/DDPG).
    pub fn explore(&mut self, obs: &[T], noise: f64, rng: &mut impl Rng) -> Vec<T> {
        let k = self.act_dim();
        match self {
            Agent::Sac(s) => {
                let eps: Vec<T> = (0..k).map(|_| T::of(StandardNormal.sample(rng))).collect();
                s.sample(1, obs, &eps).to_vec()
            }
            Agent::Td3(t) => {
                let mut a = t.act(1, obs).to_vec();
                if noise > 0.0 {
                    let d = Normal::new(0.0, noise).expect("noise std >= 0");
                    for x in a.iter_mut() {
                        *x = (*x + T::of(d.sample(rng))).max(-T::one()).min(T::one());
                    }
                }
                a
            }
        }
    }

    /// The deterministic action for a batch of observations (evaluation).
    pub fn act_greedy(&mut self, batch: usize, obs: &[T], out: &mut Vec<T>) {
        match self {
            Agent::Sac(s) => s.act_mean(batch, obs, out),
            Agent::Td3(t) => {
                out.clear();
                out.extend_from_slice(t.act(batch, obs));
            }
        }
    }

    pub fn update(&mut self, batch: &Batch<T>, want_td: bool, rng: &mut impl Rng) -> UpdateStats {
        match self {
            Agent::Sac(s) => s.update(batch, want_td, rng),
            Agent::Td3(t) => t.update(batch, want_td, rng),
        }
    }

    /// The DPCA gate of the last action taken, if the actor has one.
    pub fn gate(&self) -> Option<Vec<f64>> {
        let g = match self {
            Agent::Sac(s) => s.gate(),
            Agent::Td3(t) => t.gate(),
        }?;
        Some(g.iter().map(|x| x.f64()).collect())
    }

    /// Visits every tensor of the learner's state under a stable name:
    /// the networks (PyTorch/SB3 names), their targets, and the optimizer
    /// moments. Checkpoints are written and read through this one list.
    pub fn visit_state(&mut self, f: &mut dyn FnMut(&str, &mut Vec<T>)) {
        self.visit(Part::State, f)
    }

    /// Visits the trained model only — the networks and SAC's temperature,
    /// without targets or optimizer moments — as `model.safetensors` holds it.
    pub fn visit_model(&mut self, f: &mut dyn FnMut(&str, &mut Vec<T>)) {
        self.visit(Part::Model, f)
    }

    fn visit(&mut self, part: Part, f: &mut dyn FnMut(&str, &mut Vec<T>)) {
        let all = part == Part::State;
        fn nets<T: Scalar>(prefix: &str, p: &mut dyn Params<T>, f: &mut dyn FnMut(&str, &mut Vec<T>)) {
            p.visit(&Name::root(prefix), &mut |n, v, _| f(&n.to_string(), v));
        }
        fn opt<T: Scalar>(prefix: &str, o: &mut Adam<T>, f: &mut dyn FnMut(&str, &mut Vec<T>)) {
            let (m, v) = o.moments_mut();
            for (i, m) in m.iter_mut().enumerate() {
                f(&format!("{prefix}.exp_avg.{i}"), m);
            }
            for (i, v) in v.iter_mut().enumerate() {
                f(&format!("{prefix}.exp_avg_sq.{i}"), v);
            }
        }
        match self {
            Agent::Sac(s) => {
                nets("actor.", &mut s.actor, f);
                nets("critic.", &mut s.critics, f);
                nets("", &mut s.log_alpha, f);
                if all {
                    nets("critic_target.", &mut s.critics_target, f);
                    opt("optim.actor", &mut s.actor_opt, f);
                    opt("optim.critic", &mut s.critic_opt, f);
                    opt("optim.ent_coef", &mut s.alpha_opt, f);
                }
            }
            Agent::Td3(t) => {
                nets("actor.", &mut t.actor, f);
                nets("critic.", &mut t.critics, f);
                if all {
                    nets("actor_target.", &mut t.actor_target, f);
                    nets("critic_target.", &mut t.critics_target, f);
                    opt("optim.actor", &mut t.actor_opt, f);
                    opt("optim.critic", &mut t.critic_opt, f);
                }
            }
        }
    }

    pub fn is_sac(&self) -> bool {
        matches!(self, Agent::Sac(_))
    }

    /// Optimizer step counters and TD3's update count (the scalar state).
    pub fn counters(&self) -> Counters {
        match self {
            Agent::Sac(s) => Counters::Sac {
                actor_steps: s.actor_opt.steps(),
                critic_steps: s.critic_opt.steps(),
                alpha_steps: s.alpha_opt.steps(),
            },
            Agent::Td3(t) => Counters::Td3 {
                actor_steps: t.actor_opt.steps(),
                critic_steps: t.critic_opt.steps(),
                updates: t.updates,
            },
        }
    }

    /// Restores [`Agent::counters`]; counters of the other algorithm are refused.
    pub fn set_counters(&mut self, c: &Counters) -> Result<(), &'static str> {
        match (self, *c) {
            (Agent::Sac(s), Counters::Sac { actor_steps, critic_steps, alpha_steps }) => {
                s.actor_opt.set_steps(actor_steps);
                s.critic_opt.set_steps(critic_steps);
                s.alpha_opt.set_steps(alpha_steps);
            }
            (Agent::Td3(t), Counters::Td3 { actor_steps, critic_steps, updates }) => {
                t.actor_opt.set_steps(actor_steps);
                t.critic_opt.set_steps(critic_steps);
                t.updates = updates;
            }
            _ => return Err("the counters are another algorithm's than this run's"),
        }
        Ok(())
    }
}

/// Which of the learner's tensors to visit.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    Model,
    State,
}

/// A uniform random action in [−1, 1]^k (before learning starts, as SB3).
pub fn random_action<T: Scalar>(k: usize, rng: &mut impl Rng) -> Vec<T> {
    (0..k).map(|_| T::of(rng.random_range(-1.0..1.0))).collect()
}
