//! `Env::step` with arbitrary action bytes, on all three scenarios: input
//! = scenario byte, 8 seed bytes, then f32 action components (any bits:
//! NaN, infinities, huge values). A refused action is fine; a panic, a
//! non-finite observation or one outside the declared bounds is a finding.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::{Mutex, OnceLock};
use uavnav_sim::registry::make_envs;
use uavnav_sim::Env;

fn envs() -> &'static Mutex<Vec<Box<dyn Env>>> {
    static ENVS: OnceLock<Mutex<Vec<Box<dyn Env>>>> = OnceLock::new();
    ENVS.get_or_init(|| {
        let mut v = Vec::new();
        for s in ["simple-avoid", "nh-center", "pendulum"] {
            v.push(make_envs(s, &Default::default(), 1).expect("scenario").remove(0));
        }
        Mutex::new(v)
    })
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 9 {
        return;
    }
    let mut envs = envs().lock().unwrap_or_else(|p| p.into_inner());
    let env = &mut envs[data[0] as usize % 3];
    let seed = u64::from_le_bytes(data[1..9].try_into().unwrap());
    env.reset(Some(seed));
    let spec = env.spec().clone();
    let floats: Vec<f32> = data[9..].chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect();
    for a in floats.chunks(spec.act_dim) {
        match env.step(a) {
            Ok(s) => {
                for (i, &x) in env.observation().iter().enumerate() {
                    assert!(x.is_finite() && x >= spec.obs_low[i] && x <= spec.obs_high[i], "obs {i} = {x}");
                }
                assert!(s.terms.total(&uavnav_sim::RewardWeights::REFERENCE).is_finite());
                if s.terminated || s.truncated {
                    env.reset(None);
                }
            }
            Err(_) => {
                // Refused (bad length, non-finite, or after the end): the env must still work.
                env.reset(None);
            }
        }
    }
});
