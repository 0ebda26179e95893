//! The f32 learners, which are the ones that train, against the f64 ones,
//! which `pytorch.rs` checks against PyTorch: same initial weights, same
//! batches and noise, at the real sizes (nh-center's 22 inputs, [64, 32, 16],
//! batch 128), so every f32-only path (the AVX kernels of gemm, the
//! vectorised tanh/exp, the strided action-gradient product) is covered.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_rl::agent::Agent;
use uavnav_rl::config::RunConfig;
use uavnav_rl::replay::Batch;

const OBS: usize = 22;
const ACT: usize = 3;
const B: usize = 128;

fn agents(method: &str) -> (Agent<f64>, Agent<f32>) {
    let mut t = uavnav_rl::method::base_table(method).unwrap();
    t.insert("scenario".into(), toml::Value::String("nh-center".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    let cfg = RunConfig::from_table(t, "test").unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
    let mut wide = Agent::<f64>::new(&cfg, &cfg.net_spec_of(OBS, ACT, None).unwrap(), &mut rng);
    let mut narrow = Agent::<f32>::new(&cfg, &cfg.net_spec_of(OBS, ACT, None).unwrap(), &mut rng);
    let mut init = Vec::new();
    wide.visit_state(&mut |_, v| init.push(v.clone()));
    let mut i = 0;
    narrow.visit_state(&mut |_, v| {
        *v = init[i].iter().map(|&x| x as f32).collect();
        i += 1;
    });
    (wide, narrow)
}

/// A random batch in f64 and the same numbers in f32; PER-like weights.
fn batches(r: &mut Xoshiro256PlusPlus) -> (Batch<f64>, Batch<f32>) {
    let mut u = |n: usize, lo: f64, hi: f64| -> Vec<f64> { (0..n).map(|_| r.random_range(lo..hi)).collect() };
    let wide = Batch {
        len: B,
        index: (0..B).collect(),
        generation: vec![1; B],
        obs: u(B * OBS, 0.0, 1.0),
        actions: u(B * ACT, -1.0, 1.0),
        rewards: u(B, -1.5, 0.5),
        next_obs: u(B * OBS, 0.0, 1.0),
        dones: u(B, 0.0, 1.0).into_iter().map(|x| if x < 0.05 { 1.0 } else { 0.0 }).collect(),
        weights: u(B, 0.2, 1.0),
    };
    let f = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();
    let narrow = Batch {
        len: B,
        index: wide.index.clone(),
        generation: wide.generation.clone(),
        obs: f(&wide.obs),
        actions: f(&wide.actions),
        rewards: f(&wide.rewards),
        next_obs: f(&wide.next_obs),
        dones: f(&wide.dones),
        weights: f(&wide.weights),
    };
    (wide, narrow)
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol * (1.0 + b.abs()), "{what}: f32 {a} vs f64 {b}");
}

/// 60 updates; then every weight and target within 1e-5 and every optimizer
/// moment within 1e-4 of the f64 value, relative above 1 (measured worst:
/// 6e-7 for weights, 7e-6 for the moments of log α, whose gradient is a
/// sum of 128 log-probabilities).
fn tracks(method: &str) {
    let (mut wide, mut narrow) = agents(method);
    let mut r = Xoshiro256PlusPlus::seed_from_u64(9);
    for step in 0..60 {
        let (bw, bn) = batches(&mut r);
        let noise = r.random::<u64>();
        let sw = wide.update(&bw, true, &mut Xoshiro256PlusPlus::seed_from_u64(noise));
        let sn = narrow.update(&bn, true, &mut Xoshiro256PlusPlus::seed_from_u64(noise));
        let what = format!("{method} step {step}");
        close(sn.critic_loss, sw.critic_loss, 1e-4, &format!("{what} critic loss"));
        if let (Some(a), Some(b)) = (sn.actor_loss, sw.actor_loss) {
            close(a, b, 1e-4, &format!("{what} actor loss"));
        }
        for (a, b) in sn.td_error.iter().zip(&sw.td_error) {
            close(*a, *b, 1e-4, &format!("{what} TD error"));
        }
    }
    let mut reference = Vec::new();
    wide.visit_state(&mut |n, v| reference.push((n.to_string(), v.clone())));
    let mut i = 0;
    narrow.visit_state(&mut |n, v| {
        let (name, x) = &reference[i];
        assert_eq!(n, name);
        let tol = if n.starts_with("optim.") { 1e-4 } else { 1e-5 };
        for (a, b) in v.iter().zip(x) {
            assert!((*a as f64 - b).abs() < tol * (1.0 + b.abs()), "{method}: {n} drifted from f64: {a} vs {b}");
        }
        i += 1;
    });
    assert_eq!(i, reference.len());
}

#[test]
fn f32_sac_tracks_f64() {
    tracks("sac");
}

#[test]
fn f32_dpca_sac_with_per_weights_tracks_f64() {
    tracks("dpca-arf-per-sac");
}

#[test]
fn f32_attention_sac_tracks_f64() {
    tracks("am-sac");
}

#[test]
fn f32_td3_tracks_f64() {
    tracks("td3");
}

/// Exploration and evaluation act on one observation at a time: a batch of
/// one must give each row of the batched forward.
#[test]
fn one_observation_gives_the_row_of_a_batch() {
    let (_, mut narrow) = agents("dpca-arf-per-sac");
    let Agent::Sac(s) = &mut narrow else { panic!("not SAC") };
    let mut r = Xoshiro256PlusPlus::seed_from_u64(3);
    let obs: Vec<f32> = (0..B * OBS).map(|_| r.random_range(0.0..1.0)).collect();
    let eps: Vec<f32> = (0..B * ACT).map(|_| r.random_range(-2.0..2.0)).collect();
    let (mut tape, mut one) = (s.actor().tape(), s.actor().tape());
    let (mut qt, mut qt1) = (Default::default(), Default::default());
    s.actor().forward(&mut tape, B, &obs, &eps);
    let (actions, log_prob) = (tape.actions(), tape.log_prob());
    let q = s.critics().forward(&mut qt, B, &obs, actions);
    for j in 0..B {
        let (o, a) = (&obs[j * OBS..(j + 1) * OBS], &actions[j * ACT..(j + 1) * ACT]);
        s.actor().forward(&mut one, 1, o, &eps[j * ACT..(j + 1) * ACT]);
        for i in 0..ACT {
            assert!((one.actions()[i] - actions[j * ACT + i]).abs() < 1e-6, "row {j}: action {i}");
        }
        assert!((one.log_prob()[0] - log_prob[j]).abs() < 1e-5 * (1.0 + log_prob[j].abs()), "row {j}: log π");
        let q1 = s.critics().forward(&mut qt1, 1, o, a);
        for k in 0..2 {
            assert!((q1[k][0] - q[k][j]).abs() < 1e-6, "row {j}: Q{k}");
        }
    }
}
