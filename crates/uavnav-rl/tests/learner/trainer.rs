//! The training loop end to end on small budgets: an interrupted and resumed
//! run ends bit-identical to an uninterrupted one, and bad settings are
//! rejected with the field, the value and what is allowed.

use super::common::{resolved, small, SIM};
use std::path::Path;
use uavnav_rl::config::{merge, parse_set, ConfigError, RunConfig};
use uavnav_rl::method::{base_table, names};
use uavnav_rl::trainer::{Progress, Quiet, RunOutcome, Trainer};
use uavnav_sim::Stop;

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

/// Where a stop request is made: at the first progress report at or
/// after a step (between env steps; the gradient steps of that step are
/// still due), as an evaluation starts, or as the final test starts.
#[derive(Clone, Copy, Debug)]
enum At {
    Step(u64),
    Evaluation(u64),
    Test,
}

struct StopAt(At, Stop);
impl Progress for StopAt {
    fn step(&mut self, step: u64, _: u64) {
        if matches!(self.0, At::Step(s) if step >= s) {
            self.1.request();
        }
    }
    fn evaluating(&mut self, step: u64, _episodes: usize, test: bool) {
        match self.0 {
            At::Evaluation(s) if !test && step == s => self.1.request(),
            At::Test if test => self.1.request(),
            _ => {}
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

/// A run stopped `at`, then resumed, ends bit-identical to one never stopped.
fn resume_is_exact_at(method: &str, scenario: &str, at: At, stopped_at: u64, pending: &str) {
    let cfg = small(method, scenario);
    let a = dir();
    let mut ta = Trainer::create(resolved(cfg.clone()), a.path(), false, &SIM).unwrap();
    let RunOutcome::Finished(sa) = ta.run(&Stop::new(), &mut Quiet).unwrap() else { panic!("stopped") };

    let b = dir();
    let stop = Stop::new();
    let mut tb = Trainer::create(resolved(cfg), b.path(), false, &SIM).unwrap();
    match tb.run(&stop, &mut StopAt(at, stop.clone())).unwrap() {
        RunOutcome::Interrupted { step } => assert_eq!(step, stopped_at, "{method} {at:?}"),
        RunOutcome::Finished(_) => panic!("not interrupted"),
    }
    drop(tb);
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(b.path().join("checkpoint/state.json")).unwrap()).unwrap();
    assert_eq!(state["pending"].to_string(), pending, "{method} {at:?}");
    let mut tb = Trainer::resume(b.path(), &SIM).unwrap();
    assert_eq!(tb.step(), stopped_at);
    let RunOutcome::Finished(sb) = tb.run(&Stop::new(), &mut Quiet).unwrap() else { panic!("stopped") };
    assert_eq!(sa, sb, "{method} {at:?}: test metrics differ");
    assert!(weights(&mut ta) == weights(&mut tb), "{method} {at:?}: weights differ after resume");
    assert_eq!(logs(a.path()), logs(b.path()), "{method} {at:?}: logs differ after resume");
}

/// Interrupted mid-episode, between evaluations, after learning started:
/// at step 1000's progress report, its gradient step still due.
fn resume_is_exact(method: &str, scenario: &str) {
    resume_is_exact_at(method, scenario, At::Step(1000), 1000, r#"{"updates":{"done":0}}"#);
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

/// A stop inside an evaluation leaves it due; inside the final test,
/// nothing but the test (every step is done): both resume exactly.
#[test]
fn stopped_inside_an_evaluation_or_the_test_resumes_exactly() {
    resume_is_exact_at("dpca-arf-per-sac", "simple-avoid", At::Evaluation(2000), 2000, r#""evaluation""#);
    resume_is_exact_at("sac", "simple-avoid", At::Test, 2500, r#""nothing""#);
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
    let mut t = Trainer::create(resolved(cfg), d, false, &SIM).unwrap();
    t.run(&Stop::new(), &mut Quiet).unwrap();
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
    let mut t = Trainer::create(resolved(cfg), d, false, &SIM).unwrap();
    t.run(&Stop::new(), &mut Quiet).unwrap();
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
