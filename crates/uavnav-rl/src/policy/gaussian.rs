//! SAC's squashed-Gaussian actor (Eq. 31–35), as Stable-Baselines3 builds
//! it: `h = F(body(s))`, `μ = W_μ h + b_μ`, `log σ = clip(W_σ h + b_σ, −20, 2)`,
//! `u = μ + σ ⊙ ε`, `a = tanh(u)`, and
//! `log π(a|s) = Σ_i [log N(u_i; μ_i, σ_i) − log(1 − a_i² + 1e-6)]`.

use super::{Body, NetSpec};
use crate::nn::{Linear, Mlp, Name, Params, Scalar, Visitor};
use rand::Rng;

pub const LOG_STD_MIN: f64 = -20.0;
pub const LOG_STD_MAX: f64 = 2.0;
/// SB3's epsilon inside the tanh correction.
const SQUASH_EPS: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct GaussianActor<T: Scalar> {
    pub body: Body<T>,
    pub latent: Mlp<T>,
    pub mu: Linear<T>,
    pub log_std: Linear<T>,
    pub act_dim: usize,
    // Kept from the last `forward` for `backward`.
    batch: usize,
    /// The body's output (the latent MLP's input) of the last forward.
    f: Vec<T>,
    h: Vec<T>,
    eps: Vec<T>,
    std: Vec<T>,
    clamped: Vec<bool>,
    /// Squashed actions `a = tanh(u)` of the last forward, `[batch × k]`.
    pub actions: Vec<T>,
    /// `log π(a|s)` of the last forward, `[batch]`.
    pub log_prob: Vec<T>,
}

impl<T: Scalar> GaussianActor<T> {
    pub fn new(spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (obs_dim, act_dim) = (spec.obs_dim, spec.act_dim);
        let body = Body::new(spec.body, obs_dim, spec.dpca_hidden, rng);
        let mut sizes = vec![obs_dim];
        sizes.extend_from_slice(&spec.hidden);
        let latent = Mlp::new(&sizes, spec.activation, true, rng);
        let last = *sizes.last().expect("sizes has the input");
        GaussianActor {
            body,
            latent,
            mu: Linear::new(last, act_dim, true, rng),
            log_std: Linear::new(last, act_dim, true, rng),
            act_dim,
            batch: 0,
            f: Vec::new(),
            h: Vec::new(),
            eps: Vec::new(),
            std: Vec::new(),
            clamped: Vec::new(),
            actions: Vec::new(),
            log_prob: Vec::new(),
        }
    }

    /// Reparameterised sample with the given standard-normal noise `eps`
    /// (Eq. 34); fills `actions` and `log_prob`.
    pub fn forward(&mut self, batch: usize, obs: &[T], eps: &[T]) {
        let k = self.act_dim;
        self.batch = batch;
        self.f = self.body.forward(batch, obs);
        self.h.clear();
        self.h.extend_from_slice(self.latent.forward(batch, &self.f));
        let mut mu = Vec::new();
        let mut ls = Vec::new();
        self.mu.forward(batch, &self.h, &mut mu);
        self.log_std.forward(batch, &self.h, &mut ls);
        self.eps.clear();
        self.eps.extend_from_slice(eps);
        self.clamped.clear();
        self.std.clear();
        self.actions.clear();
        self.log_prob.clear();
        let half_log_2pi = T::of(0.5 * (2.0 * std::f64::consts::PI).ln());
        let (lo, hi) = (T::of(LOG_STD_MIN), T::of(LOG_STD_MAX));
        for b in 0..batch {
            let mut lp = T::zero();
            for i in 0..k {
                let j = b * k + i;
                let raw = ls[j];
                self.clamped.push(raw < lo || raw > hi);
                let l = raw.max(lo).min(hi);
                let s = l.exp();
                self.std.push(s);
                let u = mu[j] + s * eps[j];
                let a = u.tanh();
                self.actions.push(a);
                // log N(u; μ, σ) with (u − μ)/σ = ε.
                lp += -T::of(0.5) * eps[j] * eps[j] - l - half_log_2pi;
                lp -= (T::one() - a * a + T::of(SQUASH_EPS)).ln();
            }
            self.log_prob.push(lp);
        }
    }

    /// Backward of a loss given `∂L/∂a` `[batch × k]` and `∂L/∂log π` `[batch]`.
    #[allow(clippy::needless_range_loop)] // b and i index several arrays, as in the equations
    pub fn backward(&mut self, d_actions: &[T], d_log_prob: &[T]) {
        let k = self.act_dim;
        let mut d_mu = vec![T::zero(); self.batch * k];
        let mut d_ls = vec![T::zero(); self.batch * k];
        let two = T::of(2.0);
        for b in 0..self.batch {
            for i in 0..k {
                let j = b * k + i;
                let a = self.actions[j];
                let one_m = T::one() - a * a;
                // a = tanh(u); log π holds −log(1 − a² + ε), whose u-derivative is 2a(1 − a²)/(1 − a² + ε).
                let du = d_actions[j] * one_m + d_log_prob[b] * two * a * one_m / (one_m + T::of(SQUASH_EPS));
                d_mu[j] = du;
                // u = μ + σε with σ = e^{log σ}; log N contributes −log σ directly.
                d_ls[j] = if self.clamped[j] { T::zero() } else { du * self.std[j] * self.eps[j] - d_log_prob[b] };
            }
        }
        let mut dh = Vec::new();
        let mut tmp = Vec::new();
        let h = std::mem::take(&mut self.h);
        self.mu.backward(self.batch, &h, &d_mu, Some(&mut dh));
        self.log_std.backward(self.batch, &h, &d_ls, Some(&mut tmp));
        self.h = h;
        for (x, y) in dh.iter_mut().zip(&tmp) {
            *x += *y;
        }
        let want = !matches!(self.body, Body::Identity);
        if let Some(df) = self.latent.backward(&self.f, &dh, true, want) {
            self.body.backward(df);
        }
    }

    /// The deterministic action `tanh(μ)` for evaluation, into `out` (`[batch × k]`).
    pub fn act_mean(&mut self, batch: usize, obs: &[T], out: &mut Vec<T>) {
        let f = self.body.forward(batch, obs);
        let h = self.latent.forward(batch, &f).to_vec();
        self.mu.forward(batch, &h, out);
        out.iter_mut().for_each(|x| *x = x.tanh());
    }
}

impl<T: Scalar> Params<T> for GaussianActor<T> {
    fn visit(&mut self, prefix: &Name, f: &mut Visitor<T>) {
        self.body.visit(prefix, f);
        self.latent.visit(&prefix.join("latent_pi."), f);
        self.mu.visit(&prefix.join("mu."), f);
        self.log_std.visit(&prefix.join("log_std."), f);
    }
}
