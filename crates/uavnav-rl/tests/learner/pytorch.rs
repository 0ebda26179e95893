//! SAC, TD3 and DDPG updates against PyTorch autograd (f64). The fixture is
//! made by `scripts/pytorch_reference.py` from the same initial weights,
//! batches and noise; these tests need no PyTorch.

use serde_json::Value;
use uavnav_rl::agent::Agent;
use uavnav_rl::config::{merge, parse_set, RunConfig};
use uavnav_rl::replay::Batch;

const FIXTURE: &str = include_str!("../fixtures/pytorch_reference.json");

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

fn agent(method: &str, fx: &Value) -> Agent<f64> {
    let d = &fx["dims"];
    let mut t = uavnav_rl::method::base_table(method).unwrap();
    t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    merge(&mut t, &parse_set(&format!("train.hidden={}", d["hidden"])).unwrap());
    merge(&mut t, &parse_set(&format!("dpca.hidden={}", d["dpca_hidden"])).unwrap());
    let cfg = RunConfig::from_table(t, "fixture").unwrap();
    let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(0);
    Agent::new(
        &cfg,
        &cfg.net_spec_of(d["obs"].as_u64().unwrap() as usize, d["act"].as_u64().unwrap() as usize, None).unwrap(),
        &mut rng,
    )
}

/// Overwrites every tensor named in `init`; all of them must exist here.
fn load(agent: &mut Agent<f64>, init: &Value) {
    let init = init.as_object().unwrap();
    let mut seen = 0;
    agent.visit_state(&mut |n, v| {
        if let Some(x) = init.get(n) {
            let x = floats(x);
            assert_eq!(x.len(), v.len(), "{n}: size");
            *v = x;
            seen += 1;
        }
    });
    assert_eq!(seen, init.len(), "some fixture tensors have no counterpart");
}

fn compare(agent: &mut Agent<f64>, after: &Value, what: &str) {
    let after = after.as_object().unwrap();
    let mut worst = 0.0f64;
    let mut matched = 0;
    agent.visit_state(&mut |n, v| {
        if let Some(x) = after.get(n) {
            matched += 1;
            assert_eq!(v.len(), floats(x).len());
            for (a, b) in v.iter().zip(floats(x)) {
                worst = worst.max((a - b).abs());
                assert!((a - b).abs() < 1e-12, "{what}: {n} differs from PyTorch: {a} vs {b}");
            }
        }
    });
    assert!(worst < 1e-12);
    assert_eq!(matched, after.len(), "{what}: not every PyTorch tensor was compared");
}

fn batch(b: &Value) -> Batch<f64> {
    let rewards = floats(&b["rewards"]);
    let n = rewards.len();
    Batch {
        len: n,
        index: (0..n).collect(),
        generation: vec![1; n],
        obs: floats(&b["obs"]),
        actions: floats(&b["actions"]),
        rewards,
        next_obs: floats(&b["next_obs"]),
        dones: floats(&b["dones"]),
        weights: floats(&b["weights"]),
    }
}

fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() < 1e-12 * (1.0 + b.abs()), "{what}: {a} vs PyTorch {b}");
}

#[test]
fn sac_with_dpca_and_per_weights_matches_pytorch() {
    let fx: Value = serde_json::from_str(FIXTURE).unwrap();
    let case = &fx["sac"];
    let mut a = agent("dpca-arf-per-sac", &fx);
    load(&mut a, &case["init"]);
    let Agent::Sac(sac) = &mut a else { panic!("not SAC") };
    for (k, step) in case["steps"].as_array().unwrap().iter().enumerate() {
        let s =
            sac.update_with_noise(&batch(&step["batch"]), &floats(&step["eps_pi"]), &floats(&step["eps_next"]), true);
        close(s.critic_loss, step["critic_loss"].as_f64().unwrap(), &format!("step {k} critic loss"));
        close(s.actor_loss.unwrap(), step["actor_loss"].as_f64().unwrap(), &format!("step {k} actor loss"));
        close(s.alpha.unwrap(), step["alpha"].as_f64().unwrap(), &format!("step {k} alpha"));
        for (x, y) in s.td_error.iter().zip(floats(&step["td_error"])) {
            close(*x, y, &format!("step {k} TD error (Eq. 49)"));
        }
    }
    compare(&mut a, &case["after"], "SAC after 3 updates");
}

fn td3_like(method: &str) {
    let fx: Value = serde_json::from_str(FIXTURE).unwrap();
    let case = &fx[method];
    let mut a = agent(method, &fx);
    load(&mut a, &case["init"]);
    let Agent::Td3(td3) = &mut a else { panic!("not TD3") };
    for (k, step) in case["steps"].as_array().unwrap().iter().enumerate() {
        let s = td3.update_with_noise(&batch(&step["batch"]), &floats(&step["noise"]), false);
        close(s.critic_loss, step["critic_loss"].as_f64().unwrap(), &format!("{method} step {k} critic loss"));
        match (s.actor_loss, step["actor_loss"].as_f64()) {
            (Some(x), Some(y)) => close(x, y, &format!("{method} step {k} actor loss")),
            (None, None) => {}
            (x, y) => panic!("{method} step {k}: actor updated {x:?} vs PyTorch {y:?}"),
        }
    }
    compare(&mut a, &case["after"], &format!("{method} after 4 updates"));
}

#[test]
fn td3_matches_pytorch_including_the_policy_delay() {
    td3_like("td3");
}

#[test]
fn ddpg_matches_pytorch() {
    td3_like("ddpg");
}
