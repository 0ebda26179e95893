//! Every backward pass against central finite differences, in f64.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_nn::attention::{AttentionTape, SelfAttention};
use uavnav_nn::dpca::{Dpca, DpcaTape};
use uavnav_nn::scale::{Scale, ScaleTape};
use uavnav_nn::{Activation, Linear, Mlp, MlpTape, Name, Params};
use uavnav_rl::policy::critic::{Critics, CriticsTape};
use uavnav_rl::policy::deterministic::DeterministicActor;
use uavnav_rl::policy::gaussian::GaussianActor;
use uavnav_rl::policy::{BodyKind, NetSpec};

fn spec(
    obs_dim: usize,
    act_dim: usize,
    hidden: &[usize],
    activation: Activation,
    body: BodyKind,
    dpca_hidden: usize,
) -> NetSpec {
    NetSpec { obs_dim, act_dim, hidden: hidden.to_vec(), activation, body, dpca_hidden, image: None }
}

const H: f64 = 1e-6;

fn rng() -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(17)
}

fn randv(r: &mut Xoshiro256PlusPlus, n: usize) -> Vec<f64> {
    (0..n).map(|_| r.random_range(-1.0..1.0)).collect()
}

/// Compares the analytic parameter gradients of `m` (after `backward` filled
/// them) with central differences of `loss(m)`.
fn check_params<M: Params<f64>>(m: &mut M, loss: &mut dyn FnMut(&mut M) -> f64, what: &str) {
    let mut analytic = Vec::new();
    m.visit(&Name::ROOT, &mut |n, _, g| analytic.push((n.to_string(), g.clone())));
    let mut worst = 0.0f64;
    for (t, (name, grads)) in analytic.iter().enumerate() {
        for i in 0..grads.len() {
            let bump = |m: &mut M, d: f64| {
                let mut k = 0;
                m.visit(&Name::ROOT, &mut |_, p, _| {
                    if k == t {
                        p[i] += d;
                    }
                    k += 1;
                });
            };
            bump(m, H);
            let up = loss(m);
            bump(m, -2.0 * H);
            let down = loss(m);
            bump(m, H);
            let fd = (up - down) / (2.0 * H);
            let err = (fd - grads[i]).abs() / (1.0 + fd.abs());
            worst = worst.max(err);
            assert!(err < 1e-6, "{what}: {name}[{i}] analytic {} finite difference {fd}", grads[i]);
        }
    }
    assert!(worst < 1e-6);
}

fn check_input(x: &mut [f64], analytic: &[f64], loss: &mut dyn FnMut(&[f64]) -> f64, what: &str) {
    for i in 0..x.len() {
        x[i] += H;
        let up = loss(x);
        x[i] -= 2.0 * H;
        let down = loss(x);
        x[i] += H;
        let fd = (up - down) / (2.0 * H);
        assert!(
            (fd - analytic[i]).abs() / (1.0 + fd.abs()) < 1e-6,
            "{what}: input[{i}] analytic {} fd {fd}",
            analytic[i]
        );
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[test]
fn linear() {
    let mut r = rng();
    let (b, i, o) = (5, 4, 3);
    let mut l = Linear::<f64>::new(i, o, true, &mut r);
    let mut x = randv(&mut r, b * i);
    let c = randv(&mut r, b * o);
    let mut y = Vec::new();
    l.forward(b, &x, &mut y);
    // By hand for one entry: y[0][0] = b_0 + Σ_j x[0][j] w[0][j].
    let by_hand = l.bias()[0] + (0..i).map(|j| x[j] * l.weight()[j]).sum::<f64>();
    assert!((y[0] - by_hand).abs() < 1e-14);
    let mut dx = Vec::new();
    l.zero_grad();
    l.backward(b, &x, &c, Some(&mut dx));
    let xx = x.clone();
    check_params(
        &mut l,
        &mut |l| {
            let mut y = Vec::new();
            l.forward(b, &xx, &mut y);
            dot(&y, &c)
        },
        "linear",
    );
    let l2 = l.clone();
    check_input(
        &mut x,
        &dx,
        &mut |x| {
            let mut y = Vec::new();
            l2.forward(b, x, &mut y);
            dot(&y, &c)
        },
        "linear",
    );
}

#[test]
fn mlp_tanh_and_relu() {
    for act in [Activation::Tanh, Activation::Relu] {
        for last in [false, true] {
            let mut r = rng();
            let mut m = Mlp::<f64>::new(&[6, 8, 5, 3], act, last, &mut r);
            let b = 7;
            let mut x = randv(&mut r, b * 6);
            let c = randv(&mut r, b * 3);
            let mut t = MlpTape::default();
            m.forward(&mut t, b, &x);
            m.zero_grad();
            let dx = m.backward(&mut t, &x, &c, true, true).unwrap().to_vec();
            let xx = x.clone();
            check_params(&mut m, &mut |m| dot(m.forward(&mut t, b, &xx), &c), &format!("mlp {act:?} last={last}"));
            let m2 = m.clone();
            check_input(&mut x, &dx, &mut |x| dot(m2.forward(&mut t, b, x), &c), "mlp");
        }
    }
}

#[test]
fn dpca_gate() {
    let mut r = rng();
    let d = 10;
    let mut g = Dpca::<f64>::new(d, 5, &mut r);
    let b = 6;
    let mut f: Vec<f64> = (0..b * d).map(|_| r.random_range(0.0..1.0)).collect();
    let c = randv(&mut r, b * d);
    let mut t = DpcaTape::default();
    let out = g.forward(&mut t, b, &f).to_vec();
    // Eq. 29-30 by hand for sample 0: g = σ(Φ(f) + Φ(max(f)·1)), f̃ = f ⊙ g.
    let mut pt = MlpTape::default();
    let mut phi = |x: &[f64], m: &Mlp<f64>| m.forward(&mut pt, 1, x).to_vec();
    let phi_net = g.phi().clone();
    let f0 = &f[..d];
    let m0 = f0.iter().cloned().fold(f64::MIN, f64::max);
    let z1 = phi(f0, &phi_net);
    let z2 = phi(&vec![m0; d], &phi_net);
    for j in 0..d {
        let gate = 1.0 / (1.0 + (-(z1[j] + z2[j])).exp());
        assert!((out[j] - f0[j] * gate).abs() < 1e-14);
        assert!((t.gate()[j] - gate).abs() < 1e-14 && gate > 0.0 && gate < 1.0);
    }
    g.zero_grad();
    let df = g.backward(&mut t, &c, true).unwrap().to_vec();
    let ff = f.clone();
    check_params(&mut g, &mut |g| dot(g.forward(&mut t, b, &ff), &c), "dpca");
    let g2 = g.clone();
    check_input(&mut f, &df, &mut |x| dot(g2.forward(&mut t, b, x), &c), "dpca");
}

#[test]
fn scale_gate() {
    let mut r = rng();
    let (d, b) = (6, 4);
    let mut g = Scale::<f64>::new(d);
    // Move w off its start (0, where σ' is largest) so the check sees a
    // general point: w_j = j/2 − 1.
    g.visit(&Name::ROOT, &mut |_, w, _| w.iter_mut().enumerate().for_each(|(j, x)| *x = j as f64 / 2.0 - 1.0));
    let mut f = randv(&mut r, b * d);
    let c = randv(&mut r, b * d);
    let mut t = ScaleTape::default();
    let out = g.forward(&mut t, b, &f).to_vec();
    for (i, (o, x)) in out.iter().zip(&f).enumerate() {
        let w = (i % d) as f64 / 2.0 - 1.0;
        assert!((o - x / (1.0 + (-w).exp())).abs() < 1e-14, "f̃ = σ(w) ⊙ f at {i}");
    }
    g.zero_grad();
    let df = g.backward(&mut t, &c, true).unwrap().to_vec();
    let ff = f.clone();
    check_params(&mut g, &mut |g| dot(g.forward(&mut t, b, &ff), &c), "scale");
    let g2 = g.clone();
    check_input(&mut f, &df, &mut |x| dot(g2.forward(&mut t, b, x), &c), "scale");
}

/// wide-sac's actor has DPCA's actor's parameter count, to within half a
/// unit of its first layer, counted over the parameters each visits.
#[test]
fn wide_actor_matches_dpca_parameter_count() {
    let count = |body, hidden: &[usize], d, k| {
        let mut a = GaussianActor::<f64>::new(&spec(d, k, hidden, Activation::Tanh, body, (d / 2).max(4)), &mut rng());
        let mut n = 0;
        a.visit(&Name::ROOT, &mut |_, p, _| n += p.len());
        n as i64
    };
    for (d, k, hidden) in [(10, 3, vec![64, 32, 16]), (9, 2, vec![64, 32, 16]), (13, 3, vec![8]), (3, 1, vec![64, 64])]
    {
        let (mlp, dpca, wide) = (
            count(BodyKind::Mlp, &hidden, d, k),
            count(BodyKind::Dpca, &hidden, d, k),
            count(BodyKind::Wide, &hidden, d, k),
        );
        let unit = (d + 1 + hidden.get(1).copied().unwrap_or(2 * k)) as i64;
        assert!(
            wide >= mlp && (wide - dpca).abs() * 2 <= unit,
            "d={d} {hidden:?}: mlp {mlp}, dpca {dpca}, wide {wide}"
        );
    }
}

#[test]
fn self_attention() {
    let mut r = rng();
    let n = 8;
    let mut a = SelfAttention::<f64>::new(n, &mut r);
    let b = 4;
    let mut s = randv(&mut r, b * n);
    let c = randv(&mut r, b * n);
    let mut t = AttentionTape::default();
    let out = a.forward(&mut t, b, &s).to_vec();
    // Rows of A are distributions.
    for row in t.attention().chunks(n) {
        assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
    assert_eq!(out.len(), b * n);
    a.zero_grad();
    let ds = a.backward(&mut t, &c, true).unwrap().to_vec();
    let ss = s.clone();
    check_params(&mut a, &mut |a| dot(a.forward(&mut t, b, &ss), &c), "attention");
    let a2 = a.clone();
    check_input(&mut s, &ds, &mut |x| dot(a2.forward(&mut t, b, x), &c), "attention");
}

/// The gradients a body's parameters get (all in `m.visit` order).
fn grads_of<M: Params<f64>>(m: &mut M) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    m.visit(&Name::ROOT, &mut |_, _, g| out.push(g.clone()));
    out
}

/// Training never asks a body for its input gradient (the extractor before
/// it is the identity); skipping it must leave every parameter gradient as
/// it was, bit for bit, and the skipped backward returns nothing.
#[test]
fn bodies_without_their_input_gradient_learn_the_same() {
    let mut r = rng();
    let (d, b) = (7, 5);
    let f = randv(&mut r, b * d);
    let c = randv(&mut r, b * d);
    let dpca = Dpca::<f64>::new(d, 4, &mut r);
    let attention = SelfAttention::<f64>::new(d, &mut r);
    let mut scale = Scale::<f64>::new(d);
    scale.visit(&Name::ROOT, &mut |_, w, _| w.iter_mut().enumerate().for_each(|(j, x)| *x = j as f64 / 3.0 - 1.0));
    let both = |want: bool| {
        let (mut g, mut a, mut s) = (dpca.clone(), attention.clone(), scale.clone());
        let (mut tg, mut ta, mut ts) = (DpcaTape::default(), AttentionTape::default(), ScaleTape::default());
        g.forward(&mut tg, b, &f);
        a.forward(&mut ta, b, &f);
        s.forward(&mut ts, b, &f);
        let given = [
            g.backward(&mut tg, &c, want).is_some(),
            a.backward(&mut ta, &c, want).is_some(),
            s.backward(&mut ts, &c, want).is_some(),
        ];
        assert_eq!(given, [want; 3], "an input gradient is returned exactly when asked");
        [grads_of(&mut g), grads_of(&mut a), grads_of(&mut s)]
    };
    let (with, without) = (both(true), both(false));
    for (name, (w, wo)) in ["dpca", "attention", "scale"].iter().zip(with.iter().zip(&without)) {
        assert!(w.iter().flatten().any(|&x| x != 0.0), "{name}: the gradients are not all zero");
        assert_eq!(w, wo, "{name}: parameter gradients with and without the input gradient");
    }
}

#[test]
fn gaussian_actor_all_bodies() {
    for body in [BodyKind::Mlp, BodyKind::Dpca, BodyKind::Attention, BodyKind::Scale, BodyKind::Wide] {
        let mut r = rng();
        let (d, k, b) = (10, 3, 5);
        let mut actor = GaussianActor::<f64>::new(&spec(d, k, &[8, 6], Activation::Tanh, body, 5), &mut r);
        let obs: Vec<f64> = (0..b * d).map(|_| r.random_range(0.0..1.0)).collect();
        let eps = randv(&mut r, b * k);
        let ca = randv(&mut r, b * k);
        let cl = randv(&mut r, b);
        let mut t = actor.tape();
        actor.forward(&mut t, b, &obs, &eps);
        // log π by hand for sample 0 (Eq. 34-35 with the tanh correction).
        {
            let mut mu = Vec::new();
            let mut ls = Vec::new();
            let (mut bt, mut lt) = (actor.body().tape(), MlpTape::default());
            let f = actor.body().forward(&mut bt, b, &obs);
            let h = actor.latent().forward(&mut lt, b, f).to_vec();
            let (mu_head, log_std_head) = actor.heads();
            mu_head.forward(b, &h, &mut mu);
            log_std_head.forward(b, &h, &mut ls);
            let mut lp = 0.0;
            for i in 0..k {
                let l = ls[i].clamp(-20.0, 2.0);
                let u = mu[i] + l.exp() * eps[i];
                assert!((t.actions()[i] - u.tanh()).abs() < 1e-14);
                lp += -0.5 * ((u - mu[i]) / l.exp()).powi(2) - l - 0.5 * (2.0 * std::f64::consts::PI).ln();
                lp -= (1.0 - u.tanh().powi(2) + 1e-6).ln();
            }
            assert!((t.log_prob()[0] - lp).abs() < 1e-12);
        }
        actor.zero_grad();
        actor.backward(&mut t, &ca, &cl);
        let (oo, ee) = (obs.clone(), eps.clone());
        check_params(
            &mut actor,
            &mut |a| {
                a.forward(&mut t, b, &oo, &ee);
                dot(t.actions(), &ca) + dot(t.log_prob(), &cl)
            },
            &format!("gaussian actor {body:?}"),
        );
    }
}

#[test]
fn deterministic_actor_and_critics() {
    let mut r = rng();
    let (d, k, b) = (8, 2, 6);
    for act in [Activation::Tanh, Activation::Relu] {
        let mut actor = DeterministicActor::<f64>::new(&spec(d, k, &[7, 5], act, BodyKind::Dpca, 4), &mut r);
        let obs = randv(&mut r, b * d);
        let c = randv(&mut r, b * k);
        let mut t = actor.tape();
        let a = actor.forward(&mut t, b, &obs);
        assert!(a.iter().all(|x| x.abs() < 1.0));
        actor.zero_grad();
        actor.backward(&mut t, &c);
        let oo = obs.clone();
        check_params(&mut actor, &mut |m| dot(m.forward(&mut t, b, &oo), &c), &format!("deterministic {act:?}"));
    }
    let mut critics = Critics::<f64>::new(2, &spec(d, k, &[7, 5], Activation::Tanh, BodyKind::Mlp, 4), &mut r);
    let obs = randv(&mut r, b * d);
    let mut act = randv(&mut r, b * k);
    let c: Vec<Vec<f64>> = (0..2).map(|_| randv(&mut r, b)).collect();
    let mut t = CriticsTape::default();
    critics.forward(&mut t, b, &obs, &act);
    critics.zero_grad();
    critics.backward(&mut t, &c);
    let (oo, aa) = (obs.clone(), act.clone());
    check_params(
        &mut critics,
        &mut |m| {
            let q = m.forward(&mut t, b, &oo, &aa);
            dot(&q[0], &c[0]) + dot(&q[1], &c[1])
        },
        "critics",
    );
    // The action gradient leaves parameter gradients alone.
    let mut before = Vec::new();
    critics.visit(&Name::ROOT, &mut |_, _, g| before.push(g.clone()));
    critics.forward(&mut t, b, &obs, &act);
    let da = critics.action_gradient(&mut t, &c).to_vec();
    let mut after = Vec::new();
    critics.visit(&Name::ROOT, &mut |_, _, g| after.push(g.clone()));
    assert_eq!(before, after);
    let c2 = critics.clone();
    check_input(
        &mut act,
        &da,
        &mut |a| {
            let q = c2.forward(&mut t, b, &oo, a);
            dot(&q[0], &c[0]) + dot(&q[1], &c[1])
        },
        "critic action gradient",
    );
}

/// SAC's actor loss (Eq. 52) gives each row a gradient from one critic: the
/// action gradient then goes back through each critic's own rows only. It
/// equals finite differences (f64), and in f32 it has the bits of the
/// whole-batch pass through each network with the zeros left in.
#[test]
fn critics_action_gradient_with_one_critic_per_row() {
    let (d, k, b) = (4, 2, 23);
    let mut r = rng();
    let mut critics = Critics::<f64>::new(2, &spec(d, k, &[7, 5], Activation::Tanh, BodyKind::Mlp, 4), &mut r);
    let obs = randv(&mut r, b * d);
    let mut act = randv(&mut r, b * k);
    // Each row's gradient goes to critic 0 or 1.
    let picks: Vec<(usize, f64)> =
        (0..b).map(|_| (usize::from(r.random_range(0.0..1.0) < 0.4), r.random_range(-1.0..1.0))).collect();
    let c: Vec<Vec<f64>> = (0..2).map(|i| picks.iter().map(|&(w, g)| if w == i { g } else { 0.0 }).collect()).collect();
    let mut t = CriticsTape::default();
    critics.forward(&mut t, b, &obs, &act);
    let da = critics.action_gradient(&mut t, &c).to_vec();
    let c2 = critics.clone();
    check_input(
        &mut act,
        &da,
        &mut |a| {
            let q = c2.forward(&mut t, b, &obs, a);
            dot(&q[0], &c[0]) + dot(&q[1], &c[1])
        },
        "critic action gradient, one critic per row",
    );

    let mut critics = Critics::<f32>::new(2, &spec(d, k, &[64, 32, 16], Activation::Tanh, BodyKind::Mlp, 4), &mut r);
    let (obs, act): (Vec<f32>, Vec<f32>) = (
        randv(&mut r, b * d).iter().map(|&x| x as f32).collect(),
        randv(&mut r, b * k).iter().map(|&x| x as f32).collect(),
    );
    let c: Vec<Vec<f32>> = c.iter().map(|ci| ci.iter().map(|&x| x as f32).collect()).collect();
    let mut t = CriticsTape::default();
    critics.forward(&mut t, b, &obs, &act);
    let da = critics.action_gradient(&mut t, &c).to_vec();
    let input: Vec<f32> =
        (0..b).flat_map(|j| obs[j * d..(j + 1) * d].iter().chain(&act[j * k..(j + 1) * k]).copied()).collect();
    let mut whole = vec![0.0f32; b * k];
    for (net, ci) in critics.nets().iter().zip(&c) {
        let (mut net, mut tape) = (net.clone(), MlpTape::default());
        net.forward(&mut tape, b, &input);
        for (a, g) in whole.iter_mut().zip(net.input_gradient(&mut tape, ci, d..d + k)) {
            *a += *g;
        }
    }
    assert!(da.iter().zip(&whole).all(|(x, y)| x.to_bits() == y.to_bits()), "{da:?} vs {whole:?}");
}

/// A backward reads only the pass its tape holds: without a forward, after
/// another network's forward (a target is a clone, and another network), or
/// twice after one forward, it fails in every build.
#[test]
fn a_backward_needs_its_own_forward_on_its_tape() {
    let mut r = rng();
    let (b, x) = (3, randv(&mut r, 3 * 4));
    let dy = randv(&mut r, 3 * 2);
    let mut m = Mlp::<f64>::new(&[4, 5, 2], Activation::Tanh, false, &mut r);
    let target = m.clone();
    let fails = |f: &mut dyn FnMut()| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).is_err();
    let mut t = MlpTape::default();
    assert!(fails(&mut || {
        m.clone().backward(&mut MlpTape::default(), &x, &dy, true, false);
    }));
    target.forward(&mut t, b, &x);
    assert!(fails(&mut || {
        m.clone().backward(&mut t.clone(), &x, &dy, true, false);
    }));
    m.forward(&mut t, b, &x);
    m.backward(&mut t, &x, &dy, true, false);
    assert!(fails(&mut || {
        m.clone().backward(&mut t.clone(), &x, &dy, true, false);
    }));
    // The same for an actor: its greedy action is not a pass to differentiate.
    let mut actor = GaussianActor::<f64>::new(&spec(4, 2, &[5], Activation::Tanh, BodyKind::Dpca, 4), &mut r);
    let mut at = actor.tape();
    actor.act_mean(&mut at, b, &x, &mut Vec::new());
    assert!(fails(&mut || actor.clone().backward(&mut at.clone(), &dy, &[0.0; 3])));
    actor.forward(&mut at, b, &x, &dy);
    actor.backward(&mut at, &dy, &[0.0; 3]);
}

/// With an image at the start of the state, the actors and critics learn
/// their encoders: every parameter, the CNN's included, against central
/// differences (a 4×6 image, a convolution with stride and padding, a
/// pool, global average pooling, then DPCA or nothing over [E(image), rest]).
#[test]
fn image_encoders_learn_through_every_network() {
    use uavnav_nn::StageSpec;
    use uavnav_rl::policy::encoder::ImageInput;
    let stages = vec![
        StageSpec::Conv { channels: 3, kernel: 3, stride: 1, padding: 1 },
        StageSpec::MaxPool { k: 2 },
        StageSpec::Conv { channels: 4, kernel: 2, stride: 2, padding: 1 },
        StageSpec::Gap,
    ];
    let (pixels, rest, k, b) = (24, 4, 3, 4);
    let d = pixels + rest;
    for body in [BodyKind::Mlp, BodyKind::Dpca] {
        let mut net = spec(d, k, &[8, 6], Activation::Tanh, body, 5);
        net.image = Some(ImageInput { size: [4, 6], stages: stages.clone(), shared: false });
        assert_eq!(net.feature_dim(), 4 + rest);
        let mut r = rng();
        let obs: Vec<f64> = (0..b * d).map(|_| r.random_range(0.0..1.0)).collect();
        let (eps, ca, cl) = (randv(&mut r, b * k), randv(&mut r, b * k), randv(&mut r, b));

        let mut actor = GaussianActor::<f64>::new(&net, &mut r);
        assert!(actor.encoder().is_some());
        let mut t = actor.tape();
        actor.forward(&mut t, b, &obs, &eps);
        actor.zero_grad();
        actor.backward(&mut t, &ca, &cl);
        check_params(
            &mut actor,
            &mut |a| {
                a.forward(&mut t, b, &obs, &eps);
                dot(t.actions(), &ca) + dot(t.log_prob(), &cl)
            },
            &format!("gaussian actor with an encoder, {body:?}"),
        );

        let mut det = DeterministicActor::<f64>::new(&net, &mut r);
        let mut t = det.tape();
        det.forward(&mut t, b, &obs);
        det.zero_grad();
        det.backward(&mut t, &ca);
        check_params(
            &mut det,
            &mut |a| dot(a.forward(&mut t, b, &obs), &ca),
            &format!("deterministic actor with an encoder, {body:?}"),
        );
    }
    let mut net = spec(d, k, &[8, 6], Activation::Relu, BodyKind::Mlp, 5);
    net.image = Some(ImageInput { size: [4, 6], stages, shared: false });
    let mut r = rng();
    let obs: Vec<f64> = (0..b * d).map(|_| r.random_range(0.0..1.0)).collect();
    let act = randv(&mut r, b * k);
    let dq = vec![randv(&mut r, b), randv(&mut r, b)];
    let mut critics = Critics::<f64>::new(2, &net, &mut r);
    let mut t = CriticsTape::default();
    critics.forward(&mut t, b, &obs, &act);
    critics.zero_grad();
    critics.backward(&mut t, &dq);
    check_params(
        &mut critics,
        &mut |c| {
            let q = c.forward(&mut t, b, &obs, &act);
            dot(&q[0], &dq[0]) + dot(&q[1], &dq[1])
        },
        "twin critics with an encoder",
    );
}
