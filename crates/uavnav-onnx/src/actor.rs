//! The deterministic actor of any method as ONNX nodes, layer by layer as
//! the networks compute it (`policy/`, `nn/`): the features extractor (the
//! state, or an image's encoder, `encoder.rs`), the body (identity, DPCA's
//! gate of Eq. 26–30, feature self-attention, the learned scale), the MLP,
//! and the squash — `tanh(μ)` for SAC's Gaussian actor (its evaluation
//! action), `tanh(F(s))` for TD3's and DDPG's. Initializers carry our
//! tensor names (`actor.latent_pi.0.weight`, ...), as `model.safetensors` does.

use super::graph::{int, ints, Graph};
use uavnav_nn::attention::SelfAttention;
use uavnav_nn::dpca::Dpca;
use uavnav_nn::scale::Scale;
use uavnav_nn::{Activation, Linear, Mlp};
use uavnav_rl::agent::Agent;
use uavnav_rl::policy::encoder::Encoder;
use uavnav_rl::policy::Body;

/// `tanh` of the actor's output for `obs` (`[batch, obs_dim]`): the action in [−1, 1].
pub fn actor(g: &mut Graph, agent: &Agent<f32>, obs: &str) -> String {
    match agent {
        Agent::Sac(s) => {
            let a = s.actor();
            let e = extractor(g, a.encoder(), obs);
            let f = body(g, a.body(), "actor.", &e);
            let h = mlp(g, a.latent(), "actor.latent_pi.", &f);
            let mu = linear(g, a.heads().0, "actor.mu.", &h);
            g.node("Tanh", &[&mu], vec![])
        }
        Agent::Td3(t) => {
            let a = t.actor();
            let e = extractor(g, a.encoder(), obs);
            let f = body(g, a.body(), "actor.", &e);
            let (net, tanh_after) = a.net();
            let y = mlp(g, net, "actor.mu.", &f);
            if tanh_after {
                g.node("Tanh", &[&y], vec![])
            } else {
                y
            }
        }
    }
}

/// E: the state itself, or an image's encoder (`encoder.rs`).
fn extractor(g: &mut Graph, e: Option<&Encoder<f32>>, obs: &str) -> String {
    match e {
        Some(e) => super::encoder::encoder(g, e, "actor.", obs),
        None => obs.to_string(),
    }
}

/// `y = x Wᵀ + b` as one `Gemm` (transB = 1; no C without a bias).
fn linear(g: &mut Graph, l: &Linear<f32>, prefix: &str, x: &str) -> String {
    let w = g.constant(&format!("{prefix}weight"), &[l.n_out(), l.n_in()], l.weight());
    if l.bias().is_empty() {
        return g.node("Gemm", &[x, &w], vec![int("transB", 1)]);
    }
    let b = g.constant(&format!("{prefix}bias"), &[l.n_out()], l.bias());
    g.node("Gemm", &[x, &w, &b], vec![int("transB", 1)])
}

/// The layers of an MLP with their activations (`Mlp::activated`).
fn mlp(g: &mut Graph, m: &Mlp<f32>, prefix: &str, x: &str) -> String {
    let mut y = x.to_string();
    for (i, l) in m.layers().iter().enumerate() {
        y = linear(g, l, &format!("{prefix}{i}."), &y);
        if m.activated(i) {
            let op = match m.activation() {
                Activation::Tanh => "Tanh",
                Activation::Relu => "Relu",
            };
            y = g.node(op, &[&y], vec![]);
        }
    }
    y
}

fn body(g: &mut Graph, b: &Body<f32>, prefix: &str, s: &str) -> String {
    match b {
        Body::Identity => s.to_string(),
        Body::Dpca(d) => dpca(g, d, &format!("{prefix}dpca."), s),
        Body::Attention(a) => attention(g, a, &format!("{prefix}attention."), s),
        Body::Scale(x) => scale(g, x, &format!("{prefix}scale."), s),
    }
}

/// Eq. 26–30: `m = max_j f_j`, `f̂ = m·1`, `g = σ(Φ(f) + Φ(f̂))`, `f̃ = f ⊙ g`.
fn dpca(g: &mut Graph, d: &Dpca<f32>, prefix: &str, f: &str) -> String {
    let phi = format!("{prefix}phi.");
    let m = g.node("ReduceMax", &[f], vec![ints("axes", &[1]), int("keepdims", 1)]);
    // m·1 has f's shape: m [batch, 1] broadcast against f·0.
    let zero = g.scalar("zero", 0.0);
    let f0 = g.node("Mul", &[f, &zero], vec![]);
    let f_hat = g.node("Add", &[&f0, &m], vec![]);
    // One Φ for both paths: the second reads the same initializers.
    let direct = mlp(g, d.phi(), &phi, f);
    let max_path = mlp(g, d.phi(), &phi, &f_hat);
    let z = g.node("Add", &[&direct, &max_path], vec![]);
    let gate = g.node("Sigmoid", &[&z], vec![]);
    g.node("Mul", &[f, &gate], vec![])
}

/// Feature-token self-attention (`nn/attention.rs`): `q, k, v = W s`,
/// `A_ij = softmax_j(q_i k_j / √n)`, output `s + A v`.
fn attention(g: &mut Graph, a: &SelfAttention<f32>, prefix: &str, s: &str) -> String {
    let [wq, wk, wv] = a.projections();
    let n = wq.n_in();
    let q = linear(g, wq, &format!("{prefix}q."), s);
    let k = linear(g, wk, &format!("{prefix}k."), s);
    let v = linear(g, wv, &format!("{prefix}v."), s);
    let ax2 = g.ints("axis2", &[2]);
    let ax1 = g.ints("axis1", &[1]);
    let q3 = g.node("Unsqueeze", &[&q, &ax2], vec![]); // [batch, n, 1]
    let k3 = g.node("Unsqueeze", &[&k, &ax1], vec![]); // [batch, 1, n]
    let v3 = g.node("Unsqueeze", &[&v, &ax2], vec![]); // [batch, n, 1]
    let outer = g.node("Mul", &[&q3, &k3], vec![]);
    let inv_sqrt_n = g.scalar("inv_sqrt_n", 1.0 / (n as f32).sqrt());
    let scores = g.node("Mul", &[&outer, &inv_sqrt_n], vec![]);
    let attn = g.node("Softmax", &[&scores], vec![int("axis", -1)]);
    let av = g.node("MatMul", &[&attn, &v3], vec![]);
    let av = g.node("Squeeze", &[&av, &ax2], vec![]);
    g.node("Add", &[s, &av], vec![])
}

/// `f̃ = σ(w) ⊙ f` (`nn/scale.rs`).
fn scale(g: &mut Graph, x: &Scale<f32>, prefix: &str, f: &str) -> String {
    let w = g.constant(&format!("{prefix}weight"), &[x.logits().len()], x.logits());
    let gate = g.node("Sigmoid", &[&w], vec![]);
    g.node("Mul", &[f, &gate], vec![])
}
