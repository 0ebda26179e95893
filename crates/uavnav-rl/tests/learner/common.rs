//! What the learner's tests share: small run configs, resolved as a
//! command resolves them, trained on our simulator.

use uavnav_rl::config::{merge, parse_set, ResolvedRun, RunConfig};
use uavnav_rl::method::base_table;
pub use uavnav_sim::Simulator as SIM;

/// `method` on `scenario` at seed 3 with a small budget: 2 500 steps,
/// learning from step 400, evaluations every 1 000 on 2 episodes, 3 test
/// episodes, a replay of 1 500.
pub fn small(method: &str, scenario: &str) -> RunConfig {
    let mut t = base_table(method).unwrap();
    t.insert("scenario".into(), toml::Value::String(scenario.into()));
    t.insert("seed".into(), toml::Value::Integer(3));
    for kv in [
        "train.steps=2500",
        "train.learning_starts=400",
        "train.buffer_size=1500",
        "train.batch_size=32",
        "eval.every=1000",
        "eval.episodes=2",
        "eval.test_episodes=3",
    ] {
        merge(&mut t, &parse_set(kv).unwrap());
    }
    RunConfig::from_table(t, "test").unwrap()
}

/// `cfg` with its scenario resolved.
pub fn resolved(cfg: RunConfig) -> ResolvedRun {
    ResolvedRun::new(cfg).unwrap()
}
