//! Map ranges: `map_seeds = [first, last]` draws each episode's map from
//! that range of generator seeds, the way a training set and a held-out
//! set of maps are declared.

mod common;

use common::make_envs;
use std::collections::BTreeSet;
use uavnav_sim::env::Env;
use uavnav_sim::env_options::Maps;
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::scenario::Generator;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::ScenarioConfig;

fn env_on(range: [u64; 2]) -> UavEnv {
    let opts = EnvOptions { maps: Maps { map_seeds: Some(range), ..Default::default() }, ..Default::default() };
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
        assert_eq!(env.world().scene, Generator::SimpleAvoid.generate(seed, Default::default()), "episode {episode}");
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
    let opts = EnvOptions { maps: Maps { map_seeds: Some([5, 2]), ..Default::default() }, ..Default::default() };
    let err = make_envs("simple-avoid", &opts, 1).err().unwrap().to_string();
    assert!(err.contains("map.seeds = [5, 2] is not allowed: expected [first, last] with first <= last"), "{err}");
}

/// The levels: simple-avoid places 15 and 30 obstacles, and hard more than
/// medium; nh-center has more tall obstacles (tops above 18 m) and more
/// built volume the harder the level, on every seed tried; at every level the
/// start and goals stay clear (the env builds).
#[test]
fn difficulty_levels_grow_in_density_and_height() {
    use uavnav_sim::geometry::Primitive;
    use uavnav_sim::scene::difficulty::Difficulty::{self, Easy, Hard, Medium};
    let top = |p: &Primitive| p.aabb().max.z;
    for seed in 0..6 {
        let sa = |d: Difficulty| Generator::SimpleAvoid.generate(seed, d).obstacles.len();
        assert_eq!((sa(Easy), sa(Medium)), (15, 30), "seed {seed}");
        assert!(sa(Hard) > 30, "seed {seed}: {}", sa(Hard));
        let nh = |d: Difficulty| {
            let s = Generator::NhCenter.generate(seed, d);
            // Tall ones, and the volume of the bounding boxes below the 20 m ceiling.
            let volume: f64 = s
                .obstacles
                .iter()
                .map(|p| {
                    let b = p.aabb();
                    (b.max.x - b.min.x) * (b.max.y - b.min.y) * (b.max.z.min(20.0) - b.min.z).max(0.0)
                })
                .sum();
            (s.obstacles.iter().filter(|p| top(p) > 18.0).count(), volume as u64)
        };
        let (e, m, h) = (nh(Easy), nh(Medium), nh(Hard));
        assert!(e.0 < m.0 && m.0 < h.0 && e.1 < m.1 && m.1 < h.1, "seed {seed}: {e:?} {m:?} {h:?}");
        for (name, d) in [("simple-avoid", Hard), ("nh-center", Hard), ("nh-center", Easy)] {
            let mut cfg = ScenarioConfig::builtin(name).unwrap();
            cfg.map.seed = seed;
            cfg.map.difficulty = d;
            UavEnv::new(&cfg).unwrap_or_else(|e| panic!("{name} {d:?} seed {seed}: {e}"));
        }
    }
}
