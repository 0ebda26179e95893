//! The exported ONNX graph, run by tract, acts as our policy: every method
//! of the table (every actor body, the Gaussian and the deterministic
//! actor) on 10 000 random observations, the physical-units option against
//! Eq. 36, and the front end against the env's own observation on the
//! images and poses of real flights.

use rand::{Rng, RngExt, SeedableRng};
use rand_distr::{Distribution, Normal};
use rand_xoshiro::Xoshiro256PlusPlus;
use tract_onnx::prelude::*;
use uavnav_onnx::{model, ExportOptions, Origin};
use uavnav_rl::agent::Agent;
use uavnav_rl::config::{merge, parse_set, RunConfig};
use uavnav_rl::method::{base_table, names};
use uavnav_sim::registry::{EnvOptions, Scenario, Simulator};
use uavnav_sim::Env;
use uavnav_sim::EnvFactory;

const TOL: f32 = 1e-5;

fn config(method: &str, scenario: &str) -> RunConfig {
    let mut t = base_table(method).unwrap();
    t.insert("scenario".into(), toml::Value::String(scenario.into()));
    merge(&mut t, &parse_set("seed=1").unwrap());
    RunConfig::from_table(t, "test").unwrap()
}

/// A learner of `method` whose weights are moved off their initialisation
/// (so that gates, attention and the squash all do something).
fn agent(cfg: &RunConfig, obs_dim: usize, act_dim: usize, rng: &mut impl Rng) -> Agent<f32> {
    let mut a = Agent::<f32>::new(cfg, &cfg.net_spec_of(obs_dim, act_dim, None).unwrap(), rng);
    let noise = Normal::new(0.0, 0.3).unwrap();
    a.visit_model(&mut |_, v| v.iter_mut().for_each(|x| *x += noise.sample(rng) as f32));
    a
}

fn exported(a: &Agent<f32>, cfg: &RunConfig, opts: ExportOptions) -> Vec<u8> {
    use onnx_protobuf::Message;
    let scenario = Scenario::resolve(&cfg.scenario, &cfg.env).unwrap().uav().cloned();
    let origin = Origin { method: cfg.method.clone(), scenario: cfg.scenario.clone(), ..Default::default() };
    model(a, scenario.as_ref(), opts, &origin).unwrap().write_to_bytes().unwrap()
}

/// Runs the model on named float inputs of the given shapes; returns its outputs.
fn run(bytes: &[u8], inputs: &[(&[usize], Vec<f32>)]) -> Vec<Vec<f32>> {
    let mut m = tract_onnx::onnx().model_for_read(&mut &bytes[..]).unwrap();
    for (i, (shape, _)) in inputs.iter().enumerate() {
        m.set_input_fact(i, f32::fact(shape.to_vec()).into()).unwrap();
    }
    let plan = m.into_optimized().unwrap().into_runnable().unwrap();
    let tensors: TVec<TValue> =
        inputs.iter().map(|(shape, data)| Tensor::from_shape(shape, data).unwrap().into_tvalue()).collect();
    let out = plan.run(tensors).unwrap();
    out.iter().map(|t| t.to_plain_array_view::<f32>().unwrap().iter().copied().collect()).collect()
}

fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

#[test]
fn every_method_acts_as_ours_on_random_observations() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    for scenario in ["nh-center", "simple-avoid"] {
        for method in names() {
            let cfg = config(&method, scenario);
            let spec = Scenario::resolve(scenario, &EnvOptions::default()).unwrap().spec().clone();
            let (d, k) = (spec.obs_dim, spec.act_dim);
            let mut a = agent(&cfg, d, k, &mut rng);
            let n = 10_000;
            // The observation's range [0, 1], and a margin past it.
            let obs: Vec<f32> = (0..n * d).map(|_| rng.random_range(-0.25f32..1.25)).collect();
            let mut ours = Vec::new();
            a.act_greedy(n, &obs, &mut ours);
            let theirs = run(&exported(&a, &cfg, ExportOptions::default()), &[(&[n, d], obs)]);
            let diff = max_diff(&ours, &theirs[0]);
            assert!(diff <= TOL, "{method} on {scenario}: tract differs from ours by {diff}");
            assert!(ours.iter().any(|x| x.abs() > 0.5), "{method}: a policy that barely acts tests little");
        }
    }
}

#[test]
fn physical_units_follow_eq_36() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
    let cfg = config("dpca-arf-per-sac", "nh-center");
    let task = Scenario::resolve("nh-center", &EnvOptions::default()).unwrap().uav().unwrap().task.clone();
    let mut a = agent(&cfg, 10, 3, &mut rng);
    let n = 500;
    let obs: Vec<f32> = (0..n * 10).map(|_| rng.random_range(0.0f32..1.0)).collect();
    let mut ours = Vec::new();
    a.act_greedy(n, &obs, &mut ours);
    let opts = ExportOptions { physical_units: true, ..Default::default() };
    let theirs = &run(&exported(&a, &cfg, opts), &[(&[n, 10], obs)])[0];
    for (a, t) in ours.chunks(3).zip(theirs.chunks(3)) {
        let c = uavnav_sim::dynamics::command(&task, &a.iter().map(|&x| x as f64).collect::<Vec<_>>());
        for (want, got) in [c.v_xy, c.v_z, c.omega].iter().zip(t) {
            assert!((*want as f32 - got).abs() <= 1e-5 * want.abs().max(1.0) as f32, "{want} vs {got}");
        }
    }
}

/// Flies random actions and, at every step, feeds the graph the camera's
/// image and the pose: its observation must be the env's, its action ours.
fn front_end_matches(scenario: &str, options: &str, method: &str) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(9);
    let mut cfg = config(method, scenario);
    cfg.env = toml::from_str(options).unwrap();
    let mut env = Simulator.make(&Scenario::resolve(scenario, &cfg.env).unwrap(), 1).unwrap().remove(0);
    let (d, k) = (env.spec().obs_dim, env.spec().act_dim);
    let mut a = agent(&cfg, d, k, &mut rng);
    let bytes = exported(&a, &cfg, ExportOptions { front_end: true, ..Default::default() });
    let (mut depth, mut state, mut obs) = (Vec::new(), [vec![], vec![], vec![], vec![], vec![]], Vec::new());
    let (mut w, mut h, mut n) = (0, 0, 0);
    for episode in 0..6 {
        env.reset(Some(100 + episode));
        for _ in 0..60 {
            let img = env.depth_image().unwrap();
            let t = env.telemetry().unwrap();
            (w, h) = (img.width, img.height);
            depth.extend(img.depth.iter().map(|&x| x as f32));
            let d0 = ((t.goal[0] - t.start[0]).powi(2) + (t.goal[1] - t.start[1]).powi(2)).sqrt();
            state[0].extend(t.position.map(|x| x as f32));
            state[1].push(t.yaw as f32);
            state[2].extend(t.goal.map(|x| x as f32));
            state[3].push(d0 as f32);
            state[4].extend([t.command[0] as f32, t.command[1] as f32]);
            obs.extend_from_slice(env.observation());
            n += 1;
            let act: Vec<f32> = (0..k).map(|_| rng.random_range(-1.0f32..1.0)).collect();
            let s = env.step(&act).unwrap();
            if s.terminated || s.truncated {
                break;
            }
        }
    }
    let [pos, yaw, goal, d0, cmd] = state;
    let inputs =
        [(&[n, h, w][..], depth), (&[n, 3], pos), (&[n, 1], yaw), (&[n, 3], goal), (&[n, 1], d0), (&[n, 2], cmd)];
    let out = run(&bytes, &inputs);
    let (their_obs, their_act) = (&out[0], &out[1]);
    let diff = max_diff(&obs, their_obs);
    assert!(diff <= TOL, "{scenario} {options}: the front end's observation differs from the env's by {diff}");
    let mut ours = Vec::new();
    a.act_greedy(n, &obs, &mut ours);
    // The observations agree to 1e-5; the policy may amplify that a little.
    let diff = max_diff(&ours, their_act);
    assert!(diff <= 1e-4, "{scenario}: the front end's action differs from ours by {diff}");
    assert!(n > 200, "only {n} steps flown");
}

#[test]
fn the_front_end_reads_images_and_poses_as_the_env_does() {
    front_end_matches("nh-center", "", "dpca-arf-per-sac");
    front_end_matches("simple-avoid", "", "sac");
    // The design variant that crops the ground: only the top rows are read.
    front_end_matches("nh-center", "camera_rows = \"above_horizon\"", "td3");
    // Moving obstacles are in the image like any other.
    front_end_matches("nh-center-dynamic", "", "am-sac");
}

/// An exported file read back (`runtime::load`, as `uavnav ros2 node
/// POLICY.onnx` does): the scenario's own task and camera, and, in
/// normalised or physical units, our actor's actions on random observations.
#[cfg(feature = "tract")]
#[test]
fn an_exported_file_reads_back_as_its_task_camera_and_actor() {
    use uavnav_sim::rollout::Policy;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let cfg = config("dpca-arf-per-sac", "nh-center");
    let scenario = Scenario::resolve("nh-center", &EnvOptions::default()).unwrap();
    let (d, k) = (scenario.spec().obs_dim, scenario.spec().act_dim);
    let mut a = agent(&cfg, d, k, &mut rng);
    let dir = tempfile::tempdir().unwrap();
    for physical_units in [false, true] {
        let path = dir.path().join(format!("p{physical_units}.onnx"));
        std::fs::write(&path, exported(&a, &cfg, ExportOptions { physical_units, front_end: false })).unwrap();
        let (e, mut policy) = uavnav_onnx::runtime::load(&path).unwrap();
        let uav = scenario.uav().unwrap();
        assert_eq!((&e.task, &e.camera, e.obs_dim, e.act_dim), (&uav.task, &uav.camera, d, k));
        for _ in 0..200 {
            let obs: Vec<f32> = (0..d).map(|_| rng.random_range(0.0f32..1.0)).collect();
            let (mut ours, mut theirs) = (Vec::new(), vec![0.0; k]);
            a.act_greedy(1, &obs, &mut ours);
            policy.act(&obs, &mut theirs);
            assert!(max_diff(&ours, &theirs) <= TOL, "physical {physical_units}: {ours:?} {theirs:?}");
        }
    }
    let front = dir.path().join("front.onnx");
    std::fs::write(&front, exported(&a, &cfg, ExportOptions { physical_units: false, front_end: true })).unwrap();
    let err = uavnav_onnx::runtime::load(&front).err().unwrap().to_string();
    assert!(err.contains("exported with --front-end"), "{err}");
}

/// Image policies (issue 36): the encoder exported as Conv, Relu, MaxPool,
/// GlobalAveragePool, Flatten (after a Transpose for our channels-last
/// flatten) and Concat acts as ours under tract, for both built-in
/// encoders and a flattening one, behind every actor.
#[test]
fn image_policies_act_as_ours() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let layouts = [
        ("small", vec!["encoder.layout=\"small\""]),
        ("cnn_gap", vec!["encoder.layout=\"cnn_gap\"", "env.cells=[24, 32]"]),
        (
            "flatten",
            vec!["encoder.stages=[{op = \"conv\", channels = 4, kernel = 3, stride = 2, padding = 1}, {op = \"max_pool\", k = 2}, {op = \"flatten\"}]"],
        ),
    ];
    for method in ["sac", "td3", "dpca-arf-per-sac"] {
        for (name, sets) in &layouts {
            let mut t = base_table(method).unwrap();
            t.insert("scenario".into(), toml::Value::String("nh-center".into()));
            let mut all = vec!["seed=1", "env.observation=\"image\""];
            all.extend(sets.iter().copied());
            for s in all {
                merge(&mut t, &parse_set(s).unwrap());
            }
            let cfg = RunConfig::from_table(t, "test").unwrap();
            let spec = Scenario::resolve("nh-center", &cfg.env).unwrap().spec().clone();
            let [rows, cols] = spec.image.expect("an image observation");
            let d = spec.obs_dim;
            let mut a = Agent::<f32>::new(&cfg, &cfg.net_spec(&spec).unwrap(), &mut rng);
            let noise = Normal::new(0.0, 0.3).unwrap();
            a.visit_model(&mut |_, v| v.iter_mut().for_each(|x| *x += noise.sample(&mut rng) as f32));
            let n = 500;
            let obs: Vec<f32> = (0..n * d)
                .map(|i| {
                    if i % d < rows * cols {
                        f32::from(rng.random_range(0..=255u8)) / 255.0
                    } else {
                        rng.random_range(0.0f32..1.0)
                    }
                })
                .collect();
            let mut ours = Vec::new();
            a.act_greedy(n, &obs, &mut ours);
            let theirs = run(&exported(&a, &cfg, ExportOptions::default()), &[(&[n, d], obs)]);
            let diff = max_diff(&ours, &theirs[0]);
            assert!(diff <= TOL, "{method} with the {name} encoder: tract differs from ours by {diff}");
            assert!(ours.iter().any(|x| x.abs() > 0.3), "{method}/{name}: a policy that barely acts tests little");
        }
    }
}
