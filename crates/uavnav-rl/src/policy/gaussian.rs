//! SAC's squashed-Gaussian actor (Eq. 31–35), as Stable-Baselines3 builds
//! it: `h = F(body(E(s)))` (E the features extractor, `encoder.rs`), `μ = W_μ h + b_μ`, `log σ = clip(W_σ h + b_σ, −20, 2)`,
//! `u = μ + σ ⊙ ε`, `a = tanh(u)`, and
//! `log π(a|s) = Σ_i [log N(u_i; μ_i, σ_i) − log(1 − a_i² + 1e-6)]`.

use super::encoder::{Encoder, EncoderTape};
use super::{Body, BodyTape, NetSpec};
use rand::Rng;
use uavnav_nn::tape::{NetId, Stamp};
use uavnav_nn::{Access, Linear, Mlp, MlpTape, Name, Params, Scalar, Visitor};

pub const LOG_STD_MIN: f64 = -20.0;
pub const LOG_STD_MAX: f64 = 2.0;
/// SB3's epsilon inside the tanh correction.
const SQUASH_EPS: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct GaussianActor<T: Scalar> {
    /// E; `None` is the identity.
    encoder: Option<Encoder<T>>,
    body: Body<T>,
    latent: Mlp<T>,
    mu: Linear<T>,
    log_std: Linear<T>,
    act_dim: usize,
    id: NetId,
}

/// One pass of the actor: what the forward computed (features, latent,
/// noise, σ, which log σ were clipped, actions and log π) and the
/// backward's buffers.
#[derive(Clone, Debug, Default)]
pub struct GaussianTape<T: Scalar> {
    encoder: EncoderTape<T>,
    body: BodyTape<T>,
    /// The body's output (the latent MLP's input).
    f: Vec<T>,
    latent: MlpTape<T>,
    mu: Vec<T>,
    /// log σ, clamped to [LOG_STD_MIN, LOG_STD_MAX].
    ls: Vec<T>,
    eps: Vec<T>,
    /// ln(1 − a² + ε) of each action component.
    squash: Vec<T>,
    std: Vec<T>,
    clamped: Vec<bool>,
    actions: Vec<T>,
    log_prob: Vec<T>,
    d_mu: Vec<T>,
    d_ls: Vec<T>,
    dh: Vec<T>,
    tmp: Vec<T>,
    stamp: Stamp,
}

impl<T: Scalar> GaussianTape<T> {
    /// Squashed actions `a = tanh(u)`, `[batch × k]`.
    pub fn actions(&self) -> &[T] {
        &self.actions
    }
    /// `log π(a|s)`, `[batch]`.
    pub fn log_prob(&self) -> &[T] {
        &self.log_prob
    }
    /// The DPCA gate of this pass, if the actor has one.
    pub fn gate(&self) -> Option<&[T]> {
        self.body.gate()
    }
    /// With an encoder, `f = [E(s), rest]` of this pass.
    pub fn features(&self) -> &[T] {
        self.encoder.features()
    }
}

impl<T: Scalar> GaussianActor<T> {
    pub fn new(spec: &NetSpec, rng: &mut impl Rng) -> Self {
        let (dim, act_dim) = (spec.feature_dim(), spec.act_dim);
        let encoder = spec.encoder(rng);
        let body = Body::new(spec.body, dim, spec.dpca_hidden, rng);
        let mut sizes = vec![dim];
        sizes.extend_from_slice(&spec.actor_hidden());
        let latent = Mlp::new(&sizes, spec.activation, true, rng);
        let last = *sizes.last().expect("sizes has the input");
        GaussianActor {
            encoder,
            body,
            latent,
            mu: Linear::new(last, act_dim, true, rng),
            log_std: Linear::new(last, act_dim, true, rng),
            act_dim,
            id: NetId::new(),
        }
    }

    pub fn act_dim(&self) -> usize {
        self.act_dim
    }
    pub fn encoder(&self) -> Option<&Encoder<T>> {
        self.encoder.as_ref()
    }
    pub fn encoder_mut(&mut self) -> Option<&mut Encoder<T>> {
        self.encoder.as_mut()
    }
    pub fn body(&self) -> &Body<T> {
        &self.body
    }
    pub fn latent(&self) -> &Mlp<T> {
        &self.latent
    }
    /// The mean and log-σ heads.
    pub fn heads(&self) -> (&Linear<T>, &Linear<T>) {
        (&self.mu, &self.log_std)
    }

    /// A tape for this actor's passes.
    pub fn tape(&self) -> GaussianTape<T> {
        GaussianTape { body: self.body.tape(), ..Default::default() }
    }

    /// `h = F(body(E(s)))` into the tape.
    fn features(&self, tape: &mut GaussianTape<T>, batch: usize, obs: &[T]) {
        let e = match &self.encoder {
            Some(enc) => enc.forward(&mut tape.encoder, batch, obs),
            None => obs,
        };
        let f = self.body.forward(&mut tape.body, batch, e);
        tape.f.clear();
        tape.f.extend_from_slice(f);
        let h = self.latent.forward(&mut tape.latent, batch, &tape.f);
        self.mu.forward(batch, h, &mut tape.mu);
    }

    /// Reparameterised sample with the given standard-normal noise `eps`
    /// (Eq. 34); the tape holds `actions` and `log_prob`.
    pub fn forward(&self, tape: &mut GaussianTape<T>, batch: usize, obs: &[T], eps: &[T]) {
        let k = self.act_dim;
        self.features(tape, batch, obs);
        self.log_std.forward(batch, tape.latent.output(), &mut tape.ls);
        tape.eps.clear();
        tape.eps.extend_from_slice(eps);
        let (lo, hi) = (T::of(LOG_STD_MIN), T::of(LOG_STD_MAX));
        let GaussianTape { mu, ls, clamped, std, actions, squash, log_prob, .. } = tape;
        // Element-wise passes, so that exp, tanh and ln run vectorised.
        clamped.clear();
        clamped.extend(ls.iter().map(|&raw| raw < lo || raw > hi));
        ls.iter_mut().for_each(|l| *l = l.max(lo).min(hi));
        std.clear();
        std.extend_from_slice(ls);
        T::exp_slice(std);
        // u = μ + σε (Eq. 34), a = tanh(u).
        actions.clear();
        actions.extend(mu.iter().zip(std.iter()).zip(eps).map(|((&m, &s), &e)| m + s * e));
        T::squash_slice(actions);
        // ln(1 − a² + ε), the squash's correction to the density (Eq. 35).
        squash.clear();
        squash.extend(actions.iter().map(|&a| T::one() - a * a + T::of(SQUASH_EPS)));
        T::ln_slice(squash);
        // log N(u; μ, σ) with (u − μ)/σ = ε, minus the squash term.
        let half_log_2pi = T::of(0.5 * (2.0 * std::f64::consts::PI).ln());
        log_prob.clear();
        for b in 0..batch {
            let j = b * k..(b + 1) * k;
            let terms = eps[j.clone()].iter().zip(&ls[j.clone()]).zip(&squash[j]);
            log_prob.push(terms.map(|((&e, &l), &q)| -T::of(0.5) * e * e - l - half_log_2pi - q).sum());
        }
        tape.stamp.record(&self.id, batch);
    }

    /// Backward of a loss given `∂L/∂a` `[batch × k]` and `∂L/∂log π` `[batch]`.
    #[allow(clippy::needless_range_loop)] // b and i index several arrays, as in the equations
    pub fn backward(&mut self, tape: &mut GaussianTape<T>, d_actions: &[T], d_log_prob: &[T]) {
        let batch = tape.stamp.take(&self.id, "GaussianActor::backward");
        let k = self.act_dim;
        let GaussianTape { encoder, body, f, latent, eps, std, clamped, actions, d_mu, d_ls, dh, tmp, .. } = tape;
        d_mu.clear();
        d_mu.resize(batch * k, T::zero());
        d_ls.clear();
        d_ls.resize(batch * k, T::zero());
        let two = T::of(2.0);
        for b in 0..batch {
            for i in 0..k {
                let j = b * k + i;
                let a = actions[j];
                let one_m = T::one() - a * a;
                // a = tanh(u); log π holds −log(1 − a² + ε), whose u-derivative is 2a(1 − a²)/(1 − a² + ε).
                let du = d_actions[j] * one_m + d_log_prob[b] * two * a * one_m / (one_m + T::of(SQUASH_EPS));
                d_mu[j] = du;
                // u = μ + σε with σ = e^{log σ}; log N contributes −log σ directly.
                d_ls[j] = if clamped[j] { T::zero() } else { du * std[j] * eps[j] - d_log_prob[b] };
            }
        }
        let h = latent.output();
        self.mu.backward(batch, h, d_mu, Some(dh));
        self.log_std.backward(batch, h, d_ls, Some(tmp));
        for (x, y) in dh.iter_mut().zip(tmp.iter()) {
            *x += *y;
        }
        let learns = self.encoder.is_some();
        let want = !self.body.is_identity() || learns;
        if let Some(df) = self.latent.backward(latent, f, dh, true, want) {
            if let (Some(de), Some(enc)) = (self.body.backward(body, df, learns), &mut self.encoder) {
                enc.backward(encoder, de, enc.out_dim());
            }
        }
    }

    /// The deterministic action `tanh(μ)` for evaluation, into `out` (`[batch × k]`).
    pub fn act_mean(&self, tape: &mut GaussianTape<T>, batch: usize, obs: &[T], out: &mut Vec<T>) {
        self.features(tape, batch, obs);
        out.clear();
        out.extend_from_slice(&tape.mu);
        T::squash_slice(out);
        // Nothing to differentiate: a backward of this tape must fail.
        tape.stamp = Stamp::default();
    }
}

impl<T: Scalar> Params<T> for GaussianActor<T> {
    fn visit_with(&mut self, prefix: &Name, access: Access, f: &mut Visitor<T>) {
        if let Some(e) = &mut self.encoder {
            e.visit_with(prefix, access, f);
        }
        self.body.visit_with(prefix, access, f);
        self.latent.visit_with(&prefix.join("latent_pi."), access, f);
        self.mu.visit_with(&prefix.join("mu."), access, f);
        self.log_std.visit_with(&prefix.join("log_std."), access, f);
    }
}
