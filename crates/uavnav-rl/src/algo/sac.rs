//! Soft Actor-Critic with automatic temperature (Section 4.5, Eq. 45–54), in
//! Stable-Baselines3's update order: temperature, critics, actor, targets.
//!
//! With a shared image encoder (`ImageInput::shared`) the critics read the
//! actor's features without training it, as SB3 does.
//!
//! Two conventions follow SB3, on which the paper's public code builds: the
//! critic loss is `½ Σ_i` of the per-critic losses of Eq. 47/48, and the
//! temperature loss of Eq. 53 is taken on `log α` (`−log α · (log π + H̄)`).

use super::{first_non_finite, Scalar1, UpdateStats};
use crate::policy::critic::{Critics, CriticsTape};
use crate::policy::encoder::Encoder;
use crate::policy::gaussian::{GaussianActor, GaussianTape};
use crate::policy::NetSpec;
use crate::replay::Batch;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use uavnav_nn::{Access, Adam, Name, Params, Scalar, Visitor};

#[derive(Clone, Debug, PartialEq)]
pub struct SacConfig {
    pub gamma: f64,
    pub tau: f64,
    pub lr: f64,
    /// H̄; SB3's "auto" is −dim(A).
    pub target_entropy: f64,
    pub initial_alpha: f64,
}

#[derive(Clone, Debug)]
pub struct Sac<T: Scalar> {
    pub(crate) cfg: SacConfig,
    pub(crate) actor: GaussianActor<T>,
    pub(crate) critics: Critics<T>,
    pub(crate) critics_target: Critics<T>,
    pub(crate) log_alpha: Scalar1<T>,
    pub(crate) actor_opt: Adam<T>,
    pub(crate) critic_opt: Adam<T>,
    pub(crate) alpha_opt: Adam<T>,
    tapes: SacTapes<T>,
}

/// The passes of one update, each on a tape of its own: a' from s' (Eq. 45),
/// a^π from s (Eq. 51), the target critics, the critics.
#[derive(Clone, Debug, Default)]
struct SacTapes<T: Scalar> {
    /// Acting: exploration samples and greedy actions, batch 1 in training.
    act: GaussianTape<T>,
    next: GaussianTape<T>,
    pi: GaussianTape<T>,
    target: CriticsTape<T>,
    critics: CriticsTape<T>,
}

impl<T: Scalar> Sac<T> {
    pub fn actor(&self) -> &GaussianActor<T> {
        &self.actor
    }
    pub fn critics(&self) -> &Critics<T> {
        &self.critics
    }

    pub fn new(cfg: SacConfig, spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let mut actor = GaussianActor::new(spec, rng);
        let mut critics = Critics::new(2, spec, rng);
        // A shared encoder is the actor's; the target critics keep a copy (SB3).
        let critics_target = match actor.encoder().filter(|_| spec.shares_encoder()) {
            Some(e) => critics.clone().with_encoder(e.clone()),
            None => {
                let mut t = critics.clone();
                t.copy_from(&mut critics);
                t
            }
        };
        let mut log_alpha = Scalar1::new(T::of(cfg.initial_alpha.ln()));
        let actor_opt = Adam::new(cfg.lr, &mut actor);
        let critic_opt = Adam::new(cfg.lr, &mut critics);
        let alpha_opt = Adam::new(cfg.lr, &mut log_alpha);
        let tapes = SacTapes { act: actor.tape(), next: actor.tape(), pi: actor.tape(), ..Default::default() };
        Sac { cfg, actor, critics, critics_target, log_alpha, actor_opt, critic_opt, alpha_opt, tapes }
    }

    pub fn alpha(&self) -> f64 {
        self.log_alpha.value[0].f64().exp()
    }

    /// Samples of the policy for `batch` observations with noise `eps` (Eq. 34).
    pub fn sample(&mut self, batch: usize, obs: &[T], eps: &[T]) -> &[T] {
        self.actor.forward(&mut self.tapes.act, batch, obs, eps);
        self.tapes.act.actions()
    }

    /// The deterministic actions `tanh(μ)` for `batch` observations, into `out`.
    pub fn act_mean(&mut self, batch: usize, obs: &[T], out: &mut Vec<T>) {
        self.actor.act_mean(&mut self.tapes.act, batch, obs, out);
    }

    /// The DPCA gate of the last action taken, if the actor has one.
    pub fn gate(&self) -> Option<&[T]> {
        self.tapes.act.gate()
    }

    /// One gradient step with noise drawn from `rng`.
    /// `want_td`: compute the post-update TD errors of Eq. 49 (PER needs them).
    pub fn update(&mut self, batch: &Batch<T>, want_td: bool, rng: &mut impl Rng) -> UpdateStats {
        let n = batch.len * self.actor.act_dim();
        let mut normal = || -> Vec<T> { (0..n).map(|_| T::of(StandardNormal.sample(rng))).collect() };
        let eps_pi = normal();
        let eps_next = normal();
        self.update_with_noise(batch, &eps_pi, &eps_next, want_td)
    }

    /// One gradient step with the reparameterisation noise given: `eps_pi`
    /// for a^π (Eq. 51), `eps_next` for a' (Eq. 45).
    pub fn update_with_noise(&mut self, batch: &Batch<T>, eps_pi: &[T], eps_next: &[T], want_td: bool) -> UpdateStats {
        let b = batch.len;
        let inv_b = T::one() / T::of(b as f64);
        let gamma = T::of(self.cfg.gamma);

        let Sac { actor, critics, critics_target, log_alpha, actor_opt, critic_opt, alpha_opt, tapes, .. } = self;
        // With a shared encoder the critics read the actor's E(s) from the
        // a^π pass below, without its gradient (SB3's `set_grad_enabled(False)`).
        let shared = critics.encoder().is_none() && actor.encoder().is_some();

        // Eq. 45: a' ~ π(·|s'), and its log-probability.
        actor.forward(&mut tapes.next, b, &batch.next_obs, eps_next);
        let (next_actions, next_log_prob) = (tapes.next.actions(), tapes.next.log_prob());

        // Eq. 51: a^π ~ π(·|s), kept on its tape for the actor's update below.
        actor.forward(&mut tapes.pi, b, &batch.obs, eps_pi);
        let s_critic: &[T] = if shared { tapes.pi.features() } else { &batch.obs };

        // Eq. 53 on log α; α for this step is the value before the update.
        let alpha = T::of(log_alpha.value[0].f64().exp());
        let h_bar = T::of(self.cfg.target_entropy);
        log_alpha.grad[0] = -tapes.pi.log_prob().iter().map(|&l| l + h_bar).sum::<T>() * inv_b;
        let mut non_finite = None;
        first_non_finite(&mut non_finite, "log_alpha", alpha_opt.step(log_alpha));

        // Eq. 46: y = r + γ(1 − d)[min_i Q̄_i(s', a') − α log π(a'|s')].
        let q_next = critics_target.forward(&mut tapes.target, b, &batch.next_obs, next_actions);
        let y: Vec<T> = (0..b)
            .map(|j| {
                let min_q = q_next[0][j].min(q_next[1][j]);
                batch.rewards[j] + gamma * (T::one() - batch.dones[j]) * (min_q - alpha * next_log_prob[j])
            })
            .collect();

        // Eq. 47/48: ½ Σ_i (1/B) Σ_b w_b (Q_i(s_b, a_b) − y_b)².
        let q = critics.forward(&mut tapes.critics, b, s_critic, &batch.actions);
        let mut critic_loss = 0.0;
        let dq: Vec<Vec<T>> = q
            .iter()
            .map(|qi| {
                (0..b)
                    .map(|j| {
                        let e = qi[j] - y[j];
                        critic_loss += 0.5 * (batch.weights[j] * e * e).f64() / b as f64;
                        batch.weights[j] * e * inv_b
                    })
                    .collect()
            })
            .collect();
        critics.zero_grad();
        critics.backward(&mut tapes.critics, &dq);
        first_non_finite(&mut non_finite, "critic", critic_opt.step(critics));

        // Eq. 49: δ = y − min_i Q_i(s, a) with the updated critics.
        let td_error = if want_td {
            let q_after = critics.forward(&mut tapes.critics, b, s_critic, &batch.actions);
            (0..b).map(|j| (y[j] - q_after[0][j].min(q_after[1][j])).f64()).collect()
        } else {
            Vec::new()
        };

        // Eq. 52: L_π = (1/B) Σ_b [α log π(a^π_b|s_b) − min_i Q_i(s_b, a^π_b)].
        let q_pi = critics.forward(&mut tapes.critics, b, s_critic, tapes.pi.actions());
        let mut dq_pi = vec![vec![T::zero(); b]; 2];
        let mut actor_loss = 0.0;
        for j in 0..b {
            let i = if q_pi[0][j] <= q_pi[1][j] { 0 } else { 1 };
            dq_pi[i][j] = -inv_b;
            actor_loss += (alpha * tapes.pi.log_prob()[j] - q_pi[i][j]).f64() / b as f64;
        }
        let d_actions = critics.action_gradient(&mut tapes.critics, &dq_pi);
        let d_log_prob = vec![alpha * inv_b; b];
        actor.zero_grad();
        actor.backward(&mut tapes.pi, d_actions, &d_log_prob);
        first_non_finite(&mut non_finite, "actor", actor_opt.step(actor));

        // Eq. 54 (with a shared encoder, the target's copy follows the actor's).
        let tau = T::of(self.cfg.tau);
        match actor.encoder_mut().filter(|_| shared) {
            Some(encoder) => critics_target.polyak_from(&mut SharedCritics { encoder, critics }, tau),
            None => critics_target.polyak_from(critics, tau),
        }

        UpdateStats { critic_loss, actor_loss: Some(actor_loss), alpha: Some(alpha.f64()), td_error, non_finite }
    }
}

/// The actor's encoder, then the critics: the parameters SAC's target
/// critics hold with a shared encoder, in their order (a critic set visits
/// its encoder first), for Eq. 54.
struct SharedCritics<'a, T: Scalar> {
    encoder: &'a mut Encoder<T>,
    critics: &'a mut Critics<T>,
}

impl<T: Scalar> Params<T> for SharedCritics<'_, T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        self.encoder.visit_with(prefix, access, f);
        self.critics.visit_with(prefix, access, f);
    }
}
