//! The training loop end to end on small budgets: an interrupted and resumed
//! run ends bit-identical to an uninterrupted one, and bad settings are
//! rejected with the field, the value and what is allowed.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use uavnav_rl::config::{merge, parse_set, ConfigError, RunConfig};
use uavnav_rl::method::{base_table, names};
use uavnav_rl::trainer::{Progress, RunOutcome, Trainer};

fn small(method: &str, scenario: &str) -> RunConfig {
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

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

/// Stops the run at the first progress report at or after `at`.
struct StopAt<'a>(u64, &'a AtomicBool);
impl Progress for StopAt<'_> {
    fn step(&mut self, step: u64, _: u64) {
        if step >= self.0 {
            self.1.store(true, Ordering::SeqCst);
        }
    }
}

fn weights(t: &mut Trainer) -> Vec<(String, Vec<f32>)> {
    let mut out = Vec::new();
    t.agent_mut().visit_state(&mut |n, v| out.push((n.to_string(), v.clone())));
    out
}

/// Log lines without the wall-clock fields.
fn logs(d: &Path) -> Vec<serde_json::Value> {
    let mut out = Vec::new();
    for f in ["episodes.jsonl", "evals.jsonl", "test_episodes.jsonl"] {
        for l in std::fs::read_to_string(d.join(f)).unwrap().lines() {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            if let Some(o) = v.as_object_mut() {
                o.remove("wall_seconds");
                o.remove("steps_per_sec");
            }
            out.push(v);
        }
    }
    out
}

fn resume_is_exact(method: &str, scenario: &str) {
    let cfg = small(method, scenario);
    let a = dir();
    let mut ta = Trainer::create(cfg.clone(), a.path(), false).unwrap();
    let never = AtomicBool::new(false);
    let RunOutcome::Finished(sa) = ta.run(&never, &mut uavnav_rl::trainer::Quiet).unwrap() else { panic!("stopped") };

    let b = dir();
    let stop = AtomicBool::new(false);
    let mut tb = Trainer::create(cfg, b.path(), false).unwrap();
    // Interrupted mid-episode, between evaluations, after learning started.
    match tb.run(&stop, &mut StopAt(1000, &stop)).unwrap() {
        RunOutcome::Interrupted { step } => assert_eq!(step, 1000),
        RunOutcome::Finished(_) => panic!("not interrupted"),
    }
    drop(tb);
    let mut tb = Trainer::resume(b.path()).unwrap();
    assert_eq!(tb.step(), 1000);
    let RunOutcome::Finished(sb) = tb.run(&never, &mut uavnav_rl::trainer::Quiet).unwrap() else { panic!("stopped") };
    assert_eq!(sa, sb, "{method}: test metrics differ");
    assert!(weights(&mut ta) == weights(&mut tb), "{method}: weights differ after resume");
    assert_eq!(logs(a.path()), logs(b.path()), "{method}: logs differ after resume");
}

#[test]
fn resumed_sac_with_dpca_arf_per_is_bit_identical() {
    resume_is_exact("dpca-arf-per-sac", "simple-avoid");
}

#[test]
fn resumed_td3_and_am_sac_are_bit_identical() {
    resume_is_exact("td3", "nh-center");
    resume_is_exact("am-sac", "simple-avoid");
}

/// A run directory's evaluation records.
fn read_evals(d: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(d.join("evals.jsonl")).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn a_run_writes_its_files_and_the_schedule_in_force() {
    let cfg = small("arf-sac", "simple-avoid");
    let tmp = dir();
    let d = tmp.path();
    let mut t = Trainer::create(cfg, d, false).unwrap();
    t.run(&AtomicBool::new(false), &mut uavnav_rl::trainer::Quiet).unwrap();
    for f in [
        "config.toml",
        "episodes.jsonl",
        "evals.jsonl",
        "test.json",
        "test_episodes.jsonl",
        "model.safetensors",
        "checkpoint/agent.safetensors",
        "checkpoint/replay.safetensors",
        "checkpoint/state.json",
    ] {
        assert!(d.join(f).exists(), "{f} missing");
    }
    // ARF weights logged at steps 1000, 2000, 2500 of 2500: λ_g = 1.25 − 0.5ρ.
    let evals = read_evals(d);
    let steps: Vec<u64> = evals.iter().map(|e| e["step"].as_u64().unwrap()).collect();
    assert_eq!(steps, vec![1000, 2000, 2500]);
    for e in &evals {
        let rho = e["step"].as_f64().unwrap() / 2500.0;
        assert!((e["lambda"]["goal"].as_f64().unwrap() - (1.25 - 0.5 * rho)).abs() < 1e-12);
        assert!((e["lambda"]["obstacle"].as_f64().unwrap() - (0.5 + rho)).abs() < 1e-12);
    }
    // The test set has trajectories that start at the scenario's start.
    let first: serde_json::Value =
        serde_json::from_str(std::fs::read_to_string(d.join("test_episodes.jsonl")).unwrap().lines().next().unwrap())
            .unwrap();
    assert_eq!(first["seed"].as_u64().unwrap(), 1_000_000);
    assert_eq!(first["trajectory"][0], serde_json::json!([0.0, 0.0, 5.0]));
}

/// The `arf-final-sac` control holds ARF's final weights λ⁰ + k from the
/// first evaluation on: goal 1.25 − 0.5, the others 0.5 + 1.
#[test]
fn arf_final_holds_the_final_weights_throughout() {
    let cfg = small("arf-final-sac", "simple-avoid");
    let tmp = dir();
    let d = tmp.path();
    let mut t = Trainer::create(cfg, d, false).unwrap();
    t.run(&AtomicBool::new(false), &mut uavnav_rl::trainer::Quiet).unwrap();
    let evals = read_evals(d);
    assert_eq!(evals.len(), 3);
    for e in &evals {
        let l = &e["lambda"];
        let got = ["goal", "obstacle", "altitude", "heading"].map(|k| l[k].as_f64().unwrap());
        assert_eq!(got, [0.75, 1.5, 1.5, 1.5], "step {}", e["step"]);
    }
}

#[test]
fn every_method_of_the_file_is_in_the_table() {
    // The eight methods of the paper and the four controls, in the order of the method table.
    let want = [
        "sac",
        "per-sac",
        "arf-sac",
        "arf-per-sac",
        "dpca-arf-per-sac",
        "dpca-sac",
        "arf-final-sac",
        "scale-sac",
        "wide-sac",
        "am-sac",
        "td3",
        "ddpg",
    ];
    assert_eq!(names(), want);
    // Table 1 defaults for all.
    for m in want {
        let mut t = base_table(m).unwrap();
        t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
        t.insert("seed".into(), toml::Value::Integer(0));
        let c = RunConfig::from_table(t, "t").unwrap();
        let tr = &c.train;
        assert_eq!(
            (tr.lr, tr.batch_size, tr.gamma, tr.buffer_size, tr.learning_starts, tr.steps),
            (3e-4, 128, 0.99, 50_000, 2000, 200_000)
        );
        assert_eq!((tr.hidden.clone(), tr.tau, tr.train_freq, tr.gradient_steps), (vec![64, 32, 16], 0.005, 1, 1));
    }
}

#[test]
fn bad_settings_name_the_field_value_and_allowed() {
    let cases = [
        ("train.lr=0", "train.lr = 0"),
        ("train.lr=-1e-3", "train.lr = -0.001"),
        ("train.gamma=1.5", "train.gamma = 1.5"),
        ("train.batch_size=60000", "at most train.buffer_size"),
        ("train.learning_starts=300000", "less than train.steps"),
        ("train.steps=0", "train.steps = 0"),
        ("train.hidden=[]", "train.hidden = []"),
        ("train.lr=\"fast\"", "invalid type"),
        ("train.lrate=1", "unknown field `lrate`"),
        ("arf.k.goal=0.5", "k_g < 0"),
        ("actor_body=\"cnn\"", "unknown variant `cnn`"),
    ];
    for (kv, needle) in cases {
        let mut t = base_table("dpca-arf-per-sac").unwrap();
        t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
        t.insert("seed".into(), toml::Value::Integer(0));
        merge(&mut t, &parse_set(kv).unwrap());
        let e = RunConfig::from_table(t, "config").unwrap_err().to_string();
        assert!(e.contains(needle), "{kv}: `{e}` lacks `{needle}`");
        assert!(!e.contains('\n'));
    }
    // ARF coefficients are checked even for a method that does not use them.
    let mut t = base_table("sac").unwrap();
    t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    merge(&mut t, &parse_set("arf.k.obstacle=-1").unwrap());
    assert!(RunConfig::from_table(t, "config").unwrap_err().to_string().contains("k_o"));
    assert!(base_table("ppo").unwrap_err().to_string().starts_with("unknown method `ppo`: allowed are sac, per-sac"));
    assert!(matches!(parse_set("novalue"), Err(ConfigError::BadSet(_))));
}

#[test]
fn the_default_arf_schedule_averages_one_for_every_weight() {
    use uavnav_rl::schedule::arf::progress;
    use uavnav_sim::RewardWeights;
    let mut t = base_table("arf-sac").unwrap();
    t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    let s = RunConfig::from_table(t, "t").unwrap().schedule();
    // configs/methods.toml: λ_g 1.25 → 0.75, λ_o, λ_z, λ_ψ 0.5 → 1.5 (Eq. 38).
    assert_eq!(s.weights(0.0).goal, 1.25);
    assert_eq!(s.weights(1.0).goal, 0.75);
    assert_eq!(s.weights(0.5).obstacle, 1.0);
    assert_eq!(s.weights(1.0).heading, 1.5);
    assert_eq!(progress(150_000, 200_000), 0.75);
    assert_eq!(progress(300_000, 200_000), 1.0);
    // The average over training is 1 for every weight (the trapezoid rule is exact for lines).
    let (w0, w1) = (s.weights(0.0), s.weights(1.0));
    for (a, b) in [(w0.goal, w1.goal), (w0.obstacle, w1.obstacle), (w0.altitude, w1.altitude), (w0.heading, w1.heading)]
    {
        assert_eq!((a + b) / 2.0, 1.0);
    }
    let mut t = base_table("sac").unwrap();
    t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
    t.insert("seed".into(), toml::Value::Integer(0));
    assert!(RunConfig::from_table(t, "t").unwrap().schedule().weights(0.3) == RewardWeights::REFERENCE);
}

/// `arf.scale = s` scales the schedule's deviation from 1: at s = 2 the
/// obstacle weight runs 1 + 2(0.5 − 1) = 0 → 2, the goal weight 1.5 → 0.5;
/// at s = 0.5, 0.75 → 1.25 and 1.125 → 0.875.
#[test]
fn arf_scale_halves_and_doubles_the_deviation_from_one() {
    for (scale, obstacle, goal) in [(2.0, (0.0, 2.0), (1.5, 0.5)), (0.5, (0.75, 1.25), (1.125, 0.875))] {
        let mut t = base_table("arf-sac").unwrap();
        t.insert("scenario".into(), toml::Value::String("simple-avoid".into()));
        t.insert("seed".into(), toml::Value::Integer(0));
        t["arf"].as_table_mut().unwrap().insert("scale".into(), toml::Value::Float(scale));
        let s = RunConfig::from_table(t, "t").unwrap().schedule();
        assert_eq!((s.weights(0.0).obstacle, s.weights(1.0).obstacle), obstacle, "scale {scale}");
        assert_eq!((s.weights(0.0).goal, s.weights(1.0).goal), goal, "scale {scale}");
        assert_eq!((s.weights(0.0).heading + s.weights(1.0).heading) / 2.0, 1.0);
    }
}
