//! TD3 (Fujimoto et al.), as Stable-Baselines3 implements it: clipped double
//! Q targets with target-policy smoothing, delayed actor and target updates.
//! DDPG is this algorithm with one critic, no delay and no smoothing (`ddpg`).

use super::{first_non_finite, mean, UpdateStats};
use crate::policy::critic::{Critics, CriticsTape};
use crate::policy::deterministic::{DeterministicActor, DeterministicTape};
use crate::policy::encoder::EncoderTape;
use crate::policy::NetSpec;
use crate::replay::Batch;
use rand::Rng;
use rand_distr::{Distribution, Normal};
use uavnav_nn::{Adam, Params, Scalar};

#[derive(Clone, Debug, PartialEq)]
pub struct Td3Config {
    pub gamma: f64,
    pub tau: f64,
    pub lr: f64,
    pub n_critics: usize,
    pub policy_delay: u64,
    /// Std of the smoothing noise on target actions, and its clip.
    pub target_noise: f64,
    pub target_noise_clip: f64,
}

impl Td3Config {
    /// Table 1 with TD3's own defaults (TD3 paper; `configs/methods.toml` [td3]).
    pub fn td3(gamma: f64, tau: f64, lr: f64) -> Self {
        Td3Config { gamma, tau, lr, n_critics: 2, policy_delay: 2, target_noise: 0.2, target_noise_clip: 0.5 }
    }
}

#[derive(Clone, Debug)]
pub struct Td3<T: Scalar> {
    pub(crate) cfg: Td3Config,
    pub(crate) actor: DeterministicActor<T>,
    pub(crate) actor_target: DeterministicActor<T>,
    pub(crate) critics: Critics<T>,
    pub(crate) critics_target: Critics<T>,
    pub(crate) actor_opt: Adam<T>,
    pub(crate) critic_opt: Adam<T>,
    pub(crate) updates: u64,
    tapes: Td3Tapes<T>,
}

/// The passes of one update, each on a tape of its own.
#[derive(Clone, Debug, Default)]
struct Td3Tapes<T: Scalar> {
    /// Acting (batch 1 in training, the evaluation's batch in evaluation).
    act: DeterministicTape<T>,
    target_actor: DeterministicTape<T>,
    actor: DeterministicTape<T>,
    target: CriticsTape<T>,
    critics: CriticsTape<T>,
    /// The actor's E(s) for the critics, with a shared encoder.
    features: EncoderTape<T>,
}

impl<T: Scalar> Td3<T> {
    pub fn actor(&self) -> &DeterministicActor<T> {
        &self.actor
    }
    pub fn critics(&self) -> &Critics<T> {
        &self.critics
    }

    pub fn new(cfg: Td3Config, spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let mut actor = DeterministicActor::new(spec, rng);
        let mut critics = Critics::new(cfg.n_critics, spec, rng);
        let actor_target = actor.clone();
        let critics_target = critics.clone();
        let actor_opt = Adam::new(cfg.lr, &mut actor);
        let critic_opt = Adam::new(cfg.lr, &mut critics);
        let tapes = Td3Tapes {
            act: actor.tape(),
            target_actor: actor_target.tape(),
            actor: actor.tape(),
            ..Default::default()
        };
        Td3 { cfg, actor, actor_target, critics, critics_target, actor_opt, critic_opt, updates: 0, tapes }
    }

    /// The deterministic actions μ(s) for `batch` observations.
    pub fn act(&mut self, batch: usize, obs: &[T]) -> &[T] {
        self.actor.forward(&mut self.tapes.act, batch, obs)
    }

    /// The DPCA gate of the last action taken, if the actor has one.
    pub fn gate(&self) -> Option<&[T]> {
        self.tapes.act.gate()
    }

    /// `want_td`: compute the post-update TD errors (PER needs them).
    pub fn update(&mut self, batch: &Batch<T>, want_td: bool, rng: &mut impl Rng) -> UpdateStats {
        let n = batch.len * self.actor.act_dim();
        let noise: Vec<T> = if self.cfg.target_noise > 0.0 {
            let d = Normal::new(0.0, self.cfg.target_noise).expect("positive std");
            (0..n).map(|_| T::of(d.sample(rng))).collect()
        } else {
            vec![T::zero(); n]
        };
        self.update_with_noise(batch, &noise, want_td)
    }

    /// One gradient step with the (unclipped) target smoothing noise given.
    pub fn update_with_noise(&mut self, batch: &Batch<T>, noise: &[T], want_td: bool) -> UpdateStats {
        let b = batch.len;
        let inv_b = T::one() / T::of(b as f64);
        self.updates += 1;
        let c = T::of(self.cfg.target_noise_clip);

        // a' = clip(μ̄(s') + clip(ε, −c, c), −1, 1); y = r + γ(1 − d) min_i Q̄_i(s', a').
        let t = &mut self.tapes;
        let mut next_actions = self.actor_target.forward(&mut t.target_actor, b, &batch.next_obs).to_vec();
        for (a, e) in next_actions.iter_mut().zip(noise) {
            *a = (*a + e.max(-c).min(c)).max(-T::one()).min(T::one());
        }
        // With a shared encoder the critics read the actors' E(s) (SB3: the
        // target critics the target actor's), without their gradient.
        let shared = self.critics.encoder().is_none() && self.actor.encoder().is_some();
        let next_s: &[T] = if shared { t.target_actor.features() } else { &batch.next_obs };
        let q_next = self.critics_target.forward(&mut t.target, b, next_s, &next_actions);
        let gamma = T::of(self.cfg.gamma);
        let y: Vec<T> = (0..b)
            .map(|j| {
                let min_q = q_next.iter().map(|q| q[j]).fold(T::infinity(), |a, x| a.min(x));
                batch.rewards[j] + gamma * (T::one() - batch.dones[j]) * min_q
            })
            .collect();

        // Σ_i (1/B) Σ_b w_b (Q_i − y)² (SB3 sums the per-critic MSEs).
        let s_critic: &[T] = match self.actor.encoder().filter(|_| shared) {
            Some(e) => e.forward(&mut t.features, b, &batch.obs),
            None => &batch.obs,
        };
        let q = self.critics.forward(&mut t.critics, b, s_critic, &batch.actions);
        let mut critic_loss = 0.0;
        let two = T::of(2.0);
        let dq: Vec<Vec<T>> = q
            .iter()
            .map(|qi| {
                (0..b)
                    .map(|j| {
                        let e = qi[j] - y[j];
                        critic_loss += (batch.weights[j] * e * e).f64() / b as f64;
                        two * batch.weights[j] * e * inv_b
                    })
                    .collect()
            })
            .collect();
        self.critics.zero_grad();
        self.critics.backward(&mut t.critics, &dq);
        let mut non_finite = None;
        first_non_finite(&mut non_finite, "critic", self.critic_opt.step(&mut self.critics));

        let td_error = if want_td {
            let q_after = self.critics.forward(&mut t.critics, b, s_critic, &batch.actions);
            (0..b).map(|j| (y[j] - q_after.iter().map(|q| q[j]).fold(T::infinity(), |a, x| a.min(x))).f64()).collect()
        } else {
            Vec::new()
        };

        // Every `policy_delay` steps: L = −(1/B) Σ_b Q_1(s_b, μ(s_b)), then the targets.
        let mut actor_loss = None;
        if self.updates.is_multiple_of(self.cfg.policy_delay) {
            let actions = self.actor.forward(&mut t.actor, b, &batch.obs);
            let q_pi = self.critics.forward(&mut t.critics, b, s_critic, actions);
            actor_loss = Some(-mean(&q_pi[0]));
            let mut dq_pi = vec![vec![T::zero(); b]; self.cfg.n_critics];
            dq_pi[0] = vec![-inv_b; b];
            let d_actions = self.critics.action_gradient(&mut t.critics, &dq_pi);
            self.actor.zero_grad();
            self.actor.backward(&mut t.actor, d_actions);
            first_non_finite(&mut non_finite, "actor", self.actor_opt.step(&mut self.actor));
            let tau = T::of(self.cfg.tau);
            self.critics_target.polyak_from(&mut self.critics, tau);
            self.actor_target.polyak_from(&mut self.actor, tau);
        }
        UpdateStats { critic_loss, actor_loss, alpha: None, td_error, non_finite }
    }
}
