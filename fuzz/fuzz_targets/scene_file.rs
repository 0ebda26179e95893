//! Scene files: any bytes are parsed and validated; a scene that passes is
//! built into a world and flown for a few steps. Errors are fine, panics
//! (or unbounded allocations) are findings.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;
use std::sync::Arc;
use uavnav_sim::uav_env::UavEnv;
use uavnav_sim::scene::file;
use uavnav_sim::{Env, ScenarioConfig, World};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(scene) = file::parse(text, Path::new("fuzz.json")) else { return };
    let cfg = ScenarioConfig::builtin("simple-avoid").expect("preset");
    let Ok(mut env) = UavEnv::with_world(&cfg, Arc::new(World::new(scene))) else { return };
    env.reset(Some(1));
    for i in 0..20 {
        let a = [1.0, if i % 2 == 0 { 0.5 } else { -0.5 }];
        match env.step(&a) {
            Ok(s) if s.terminated || s.truncated => break,
            Ok(_) => assert!(env.observation().iter().all(|x| x.is_finite() && (0.0..=1.0).contains(x))),
            Err(_) => break,
        }
    }
});
