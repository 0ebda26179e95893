//! Image encoders in the learners: separate (SB3's default) or shared
//! (`encoder.shared`, SB3's `share_features_extractor = True`). With a
//! shared one the critics hold no encoder of their own (so the critics'
//! loss and optimiser never reach it), SAC's target critics keep a copy
//! that follows the actor's by Eq. 54, TD3's read the target actor's.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use uavnav_rl::agent::Agent;
use uavnav_rl::config::{merge, parse_set, RunConfig};
use uavnav_rl::replay::Batch;

const PIXELS: usize = 24;
const OBS: usize = PIXELS + 4;
const ACT: usize = 3;
const B: usize = 16;

fn agent(method: &str, shared: bool) -> (RunConfig, Agent<f64>) {
    let mut t = uavnav_rl::method::base_table(method).unwrap();
    t.insert("scenario".into(), toml::Value::String("nh-center".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    merge(&mut t, &parse_set(&format!("encoder.shared={shared}")).unwrap());
    let cfg = RunConfig::from_table(t, "test").unwrap();
    let net = cfg.net_spec_of(OBS, ACT, Some([4, 6])).unwrap();
    (cfg.clone(), Agent::<f64>::new(&cfg, &net, &mut Xoshiro256PlusPlus::seed_from_u64(1)))
}

fn state(a: &mut Agent<f64>) -> Vec<(String, Vec<f64>)> {
    let mut out = Vec::new();
    a.visit_state(&mut |n, v| out.push((n.to_string(), v.clone())));
    out
}

fn tensors<'a>(s: &'a [(String, Vec<f64>)], prefix: &str) -> Vec<&'a [f64]> {
    s.iter().filter(|(n, _)| n.starts_with(prefix)).map(|(_, v)| &v[..]).collect()
}

fn batch(r: &mut Xoshiro256PlusPlus) -> Batch<f64> {
    let mut u = |n: usize, lo: f64, hi: f64| -> Vec<f64> { (0..n).map(|_| r.random_range(lo..hi)).collect() };
    Batch {
        len: B,
        index: (0..B).collect(),
        generation: vec![1; B],
        obs: u(B * OBS, 0.0, 1.0),
        actions: u(B * ACT, -1.0, 1.0),
        rewards: u(B, -1.0, 1.0),
        next_obs: u(B * OBS, 0.0, 1.0),
        dones: vec![0.0; B],
        weights: vec![1.0; B],
    }
}

#[test]
fn who_holds_an_encoder() {
    let names = |method: &str, shared: bool| -> Vec<String> {
        let (_, mut a) = agent(method, shared);
        let mut v = Vec::new();
        a.visit_state(&mut |n, _| {
            if n.contains("features_extractor.cnn.0.weight") {
                v.push(n.split(".features_extractor").next().unwrap().to_string());
            }
        });
        v
    };
    assert_eq!(names("sac", false), ["actor", "critic", "critic_target"]);
    assert_eq!(names("sac", true), ["actor", "critic_target"]);
    assert_eq!(names("td3", false), ["actor", "critic", "actor_target", "critic_target"]);
    assert_eq!(names("td3", true), ["actor", "actor_target"]);
}

/// SAC with a shared encoder: at the start the target critics' copy is
/// the actor's encoder; after each update it is τ·(the actor's, updated) +
/// (1 − τ)·(its own before), Eq. 54 over the encoder the critics read.
#[test]
fn sac_target_critics_follow_the_shared_encoder() {
    let (cfg, mut a) = agent("sac", true);
    let tau = cfg.train.tau;
    let s = state(&mut a);
    assert_eq!(tensors(&s, "actor.features_extractor"), tensors(&s, "critic_target.features_extractor"));
    let mut r = Xoshiro256PlusPlus::seed_from_u64(2);
    for _ in 0..3 {
        let before = state(&mut a);
        let stats = a.update(&batch(&mut r), false, &mut r);
        assert!(stats.non_finite.is_none());
        let after = state(&mut a);
        let (actor_before, actor_after) =
            (tensors(&before, "actor.features_extractor"), tensors(&after, "actor.features_extractor"));
        assert_ne!(actor_before, actor_after, "the actor's loss trains the shared encoder");
        let (target_before, target_after) =
            (tensors(&before, "critic_target.features_extractor"), tensors(&after, "critic_target.features_extractor"));
        for ((t0, t1), e) in target_before.iter().zip(&target_after).zip(&actor_after) {
            for ((t0, t1), e) in t0.iter().zip(t1.iter()).zip(e.iter()) {
                assert!((t1 - (tau * e + (1.0 - tau) * t0)).abs() < 1e-12);
            }
        }
    }
}

/// TD3 with a shared encoder trains (its critics read the actors'
/// features, the delayed actor step moves the encoder, the target actor's
/// follows it).
#[test]
fn td3_with_a_shared_encoder_trains() {
    let (_, mut a) = agent("td3", true);
    let mut r = Xoshiro256PlusPlus::seed_from_u64(3);
    let first = state(&mut a);
    for _ in 0..4 {
        assert!(a.update(&batch(&mut r), true, &mut r).non_finite.is_none());
    }
    let last = state(&mut a);
    assert_ne!(tensors(&first, "actor.features_extractor"), tensors(&last, "actor.features_extractor"));
    assert_ne!(tensors(&first, "actor_target.features_extractor"), tensors(&last, "actor_target.features_extractor"));
}
