//! Map ranges: `map_seeds = [first, last]` draws each episode's map from
//! that range of generator seeds, the way a training set and a held-out
//! set of maps are declared.

use std::collections::BTreeSet;
use uavnav_sim::env::Env;
use uavnav_sim::env_options::Maps;
use uavnav_sim::registry::{make_envs, EnvOptions};
use uavnav_sim::scenario::Generator;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

fn env_on(range: [u64; 2]) -> UavEnv {
    let opts = EnvOptions { maps: Maps { map_seeds: Some(range) }, ..Default::default() };
    UavEnv::new(&opts.apply(ScenarioConfig::builtin("simple-avoid").unwrap())).unwrap()
}

/// Every map drawn is the generator's map of a seed in the range, all of
/// the range is drawn, and two disjoint ranges never share a map.
#[test]
fn maps_come_from_the_declared_range_only() {
    let mut env = env_on([10, 12]);
    let mut seen = BTreeSet::new();
    for episode in 0..60 {
        env.reset(Some(1_000_000 + episode));
        let seed = env.snapshot().map_seed.expect("a drawn map");
        assert_eq!(env.world().scene, Generator::SimpleAvoid.generate(seed), "episode {episode}");
        seen.insert(seed);
    }
    assert_eq!(seen, BTreeSet::from([10, 11, 12]));
    let (mut train, mut held_out) = (env_on([0, 99]), env_on([100, 199]));
    let draw = |env: &mut UavEnv| -> BTreeSet<u64> {
        (0..200)
            .map(|e| {
                env.reset(Some(e));
                env.snapshot().map_seed.unwrap()
            })
            .collect()
    };
    let (a, b) = (draw(&mut train), draw(&mut held_out));
    assert!(a.iter().all(|s| *s <= 99) && b.iter().all(|s| (100..=199).contains(s)));
    assert!(a.len() > 80 && b.len() > 80, "most of each range is drawn: {} and {}", a.len(), b.len());
}

#[test]
fn a_bad_range_is_refused() {
    let opts = EnvOptions { maps: Maps { map_seeds: Some([5, 2]) }, ..Default::default() };
    let err = make_envs("simple-avoid", &opts, 1).err().unwrap().to_string();
    assert!(err.contains("map.seeds = [5, 2] is not allowed: expected [first, last] with first <= last"), "{err}");
}
