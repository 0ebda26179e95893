//! Latency per action at batch 1: our actor against the same actor exported
//! to ONNX and run by tract (`bench/onnx-latency` adds ONNX Runtime from
//! Python on the models this writes). Usage:
//! `cargo bench -p uavnav-onnx --bench onnx_latency -- OUT_DIR [ROUNDS]` (a bench
//! target, so that `cargo test` does not build it);
//! prints one JSON line per method and runner: median and range of the
//! rounds' mean µs per action.

use onnx_protobuf::Message;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::hint::black_box;
use std::time::Instant;
use tract_onnx::prelude::*;
use uavnav_onnx::{model, ExportOptions, Origin};
use uavnav_rl::agent::Agent;
use uavnav_rl::config::RunConfig;
use uavnav_rl::method::base_table;

const ACTIONS: usize = 20_000;

fn median_range(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0], v[v.len() - 1])
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = std::path::PathBuf::from(args.get(1).expect("usage: onnx_latency OUT_DIR [ROUNDS]"));
    let rounds: usize = args.get(2).map_or(7, |r| r.parse().expect("ROUNDS is a whole number"));
    std::fs::create_dir_all(&out).expect("OUT_DIR can be created");
    let resolved = uavnav_sim::Scenario::resolve("nh-center", &Default::default()).expect("nh-center");
    let scenario = resolved.uav().expect("a UAV scenario").clone();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    for method in ["sac", "dpca-arf-per-sac", "am-sac", "td3"] {
        let mut t = base_table(method).expect("a method of the table");
        t.insert("scenario".into(), "nh-center".into());
        t.insert("seed".into(), toml::Value::Integer(0));
        let cfg = RunConfig::from_table(t, "bench").expect("the defaults parse");
        let mut agent = Agent::<f32>::new(&cfg, &cfg.net_spec_of(10, 3, None).expect("a flat state"), &mut rng);
        let origin = Origin { method: method.into(), scenario: "nh-center".into(), ..Default::default() };
        let bytes = model(&agent, Some(&scenario), ExportOptions::default(), &origin)
            .expect("export")
            .write_to_bytes()
            .expect("encode");
        std::fs::write(out.join(format!("{method}.onnx")), &bytes).expect("write the model");
        let plan = tract_onnx::onnx()
            .model_for_read(&mut &bytes[..])
            .and_then(|m| m.with_input_fact(0, f32::fact([1, 10]).into()))
            .and_then(|m| m.into_optimized())
            .and_then(|m| m.into_runnable())
            .expect("tract loads the model");
        let obs: Vec<Vec<f32>> = (0..256).map(|_| (0..10).map(|_| rng.random_range(0.0f32..1.0)).collect()).collect();
        let (mut ours, mut tract) = (Vec::new(), Vec::new());
        let mut act = Vec::new();
        for _ in 0..rounds {
            let t0 = Instant::now();
            for i in 0..ACTIONS {
                agent.act_greedy(1, &obs[i % obs.len()], &mut act);
                black_box(&act);
            }
            ours.push(t0.elapsed().as_secs_f64() * 1e6 / ACTIONS as f64);
            let t0 = Instant::now();
            for i in 0..ACTIONS {
                let x = Tensor::from_shape(&[1, 10], &obs[i % obs.len()]).expect("shape");
                black_box(plan.run(tvec!(x.into_tvalue())).expect("tract runs"));
            }
            tract.push(t0.elapsed().as_secs_f64() * 1e6 / ACTIONS as f64);
        }
        for (runner, v) in [("ours", ours), ("tract", tract)] {
            let (m, lo, hi) = median_range(v);
            println!(r#"{{"method":"{method}","runner":"{runner}","us":{m:.3},"min":{lo:.3},"max":{hi:.3}}}"#);
        }
    }
}
