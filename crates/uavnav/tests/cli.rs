//! The `uavnav` binary end to end: outputs users script against, and the
//! one-line errors with exit code 2 on bad input.

use std::process::{Command, Output};

fn uavnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_uavnav")).args(args).output().expect("runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

#[test]
fn eval_reports_the_same_metrics_as_the_library() {
    use uavnav_sim::rollout::{evaluate, Summary, TEST_SEED_BASE};
    use uavnav_sim::uav_env::UavEnv;
    let v = json(&uavnav(&["eval", "--policy", "apf", "--scenario", "simple-avoid", "--episodes", "20", "--json"]));
    let cfg = uavnav_sim::ScenarioConfig::builtin("simple-avoid").unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let mut p = uavnav_sim::heuristics::by_name("apf", &cfg).unwrap();
    let s = Summary::of(&evaluate(&mut env, p.as_mut(), (0..20).map(|i| TEST_SEED_BASE + i), false).unwrap());
    assert_eq!(v["success_rate"].as_f64().unwrap(), s.success_rate);
    assert_eq!(v["collision_rate"].as_f64().unwrap(), s.collision_rate);
    assert_eq!(v["avg_episode_length"].as_f64().unwrap(), s.avg_episode_length);
    // Rates over 20 episodes are multiples of 1/20 and add up with the others to 1.
    let total: f64 = ["success_rate", "collision_rate", "out_of_bounds_rate", "timeout_rate"]
        .iter()
        .map(|k| v[k].as_f64().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-12);
}

#[test]
fn bench_env_prints_steps_per_sec() {
    let v = json(&uavnav(&["bench", "env", "--scenario", "nh-center", "--steps", "20000", "--json"]));
    assert!(v["steps_per_sec"].as_f64().unwrap() > 0.0);
    assert_eq!(v["steps"].as_u64().unwrap(), 20000);
}

#[test]
fn scene_show_writes_svg_and_png_and_save_round_trips() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    for ext in ["svg", "png"] {
        let out = d.join(format!("map.{ext}"));
        let o = uavnav(&["scene", "show", "nh-center", "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let bytes = std::fs::read(&out).unwrap();
        match ext {
            "svg" => assert!(String::from_utf8_lossy(&bytes).contains("<svg")),
            _ => assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n"),
        }
    }
    // Save a map, then evaluate on the file: same numbers as on the preset.
    let file = d.join("sa.json");
    assert!(uavnav(&["scene", "save", "simple-avoid", "--out", file.to_str().unwrap()]).status.success());
    let a =
        json(&uavnav(&["eval", "--policy", "straight", "--scenario", "simple-avoid", "--episodes", "10", "--json"]));
    let b = json(&uavnav(&[
        "eval",
        "--policy",
        "straight",
        "--scenario",
        file.to_str().unwrap(),
        "--episodes",
        "10",
        "--json",
    ]));
    assert_eq!(a["success_rate"], b["success_rate"]);
    assert_eq!(a["avg_episode_length"], b["avg_episode_length"]);
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let bad_json = d.join("broken.json");
    std::fs::write(&bad_json, "{\"version\": 1, \"scene\": {").unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["eval".into(), "--policy".into(), "zigzag".into(), "--scenario".into(), "simple-avoid".into()],
            "straight, straight-high, apf",
        ),
        (
            vec!["eval".into(), "--policy".into(), "apf".into(), "--scenario".into(), "moon".into()],
            "unknown scenario `moon`",
        ),
        (
            vec![
                "eval".into(),
                "--policy".into(),
                "apf".into(),
                "--scenario".into(),
                "simple-avoid".into(),
                "--episodes".into(),
                "0".into(),
            ],
            "--episodes = 0",
        ),
        (
            vec![
                "eval".into(),
                "--policy".into(),
                "apf".into(),
                "--scenario".into(),
                bad_json.to_str().unwrap().into(),
            ],
            "broken.json",
        ),
        (
            vec![
                "scene".into(),
                "show".into(),
                "simple-avoid".into(),
                "--out".into(),
                d.join("m.gif").to_str().unwrap().into(),
            ],
            "allowed are .svg and .png",
        ),
        (vec!["bench".into(), "env".into(), "--scenario".into(), "nowhere".into()], "unknown scenario"),
    ];
    for (args, needle) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = uavnav(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{err}` lacks `{needle}`");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: not one line: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A small dpca-arf-per-sac run's arguments: `steps` steps into `out`.
fn small_args(out: &std::path::Path, steps: &str) -> Vec<String> {
    let mut args: Vec<String> = [
        "train",
        "--method",
        "dpca-arf-per-sac",
        "--scenario",
        "simple-avoid",
        "--steps",
        steps,
        "--seed",
        "2",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.push(out.to_str().unwrap().to_string());
    for kv in [
        "train.learning_starts=300",
        "train.batch_size=32",
        "train.buffer_size=2000",
        "eval.every=500",
        "eval.episodes=2",
        "eval.test_episodes=4",
    ] {
        args.push("--set".into());
        args.push(kv.into());
    }
    args
}

fn small_train(out: &std::path::Path, steps: &str, extra: &[&str]) -> Output {
    let mut args = small_args(out, steps);
    args.extend(extra.iter().map(|s| s.to_string()));
    uavnav(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn train_then_eval_a_run_directory() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let run = d.join("run");
    let o = small_train(&run, "1500", &["--json"]);
    let test: serde_json::Value = json(&o);
    // The metrics printed are the ones in test.json, and eval RUN_DIR reproduces them.
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("test.json")).unwrap()).unwrap();
    assert_eq!(saved["summary"], test);
    let e = json(&uavnav(&["eval", run.to_str().unwrap(), "--episodes", "4", "--json"]));
    assert_eq!(e["success_rate"], test["success_rate"]);
    assert_eq!(e["avg_episode_length"], test["avg_episode_length"]);
    assert_eq!(std::fs::read_to_string(run.join("eval_episodes.jsonl")).unwrap().lines().count(), 4);
    // The resolved config records the switches and the override.
    let cfg = std::fs::read_to_string(run.join("config.toml")).unwrap();
    assert!(cfg.contains("actor_body = \"dpca\"") && cfg.contains("batch_size = 32"), "{cfg}");
    // A second train into the same directory is refused before anything runs.
    let again = small_train(&run, "1500", &[]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("already holds a run"));
    // Resuming a finished run does nothing and says so.
    let r = uavnav(&["resume", run.to_str().unwrap()]);
    assert!(r.status.success() && String::from_utf8_lossy(&r.stdout).contains("finished"));
}

/// `eval RUN_DIR --scenario/--set` flies the policy elsewhere: on its own
/// scenario it reproduces the trainer's final test, episode for episode;
/// in a steady wind hovering is no longer possible and the trajectories
/// show the drift; the run's own files are untouched.
#[test]
fn eval_elsewhere_writes_under_transfer_and_never_over_the_run() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let run = tmp_dir.path().join("run");
    json(&small_train(&run, "1000", &["--json"]));
    let r = run.to_str().unwrap();
    let own: Vec<Vec<u8>> = ["test.json", "test_episodes.jsonl", "model.safetensors"]
        .iter()
        .map(|f| std::fs::read(run.join(f)).unwrap())
        .collect();
    let same = json(&uavnav(&["eval", r, "--scenario", "simple-avoid", "--episodes", "4", "--json"]));
    let dir = run.join("transfer/simple-avoid");
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("test.json")).unwrap()).unwrap();
    assert_eq!(same, saved["summary"]);
    assert_eq!(std::fs::read(dir.join("test_episodes.jsonl")).unwrap(), own[1]);
    let windy = uavnav(&["eval", r, "--set", "env.wind_mean=[3.0,0.0,0.0]", "--episodes", "4", "--name", "windy"]);
    assert!(windy.status.success(), "{}", String::from_utf8_lossy(&windy.stderr));
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("transfer/windy/transfer.json")).unwrap()).unwrap();
    assert_eq!(result["env"]["wind_mean"], serde_json::json!([3.0, 0.0, 0.0]));
    assert_eq!((result["format_version"].as_u64(), result["trained_on"].as_str()), (Some(1), Some("simple-avoid")));
    assert_ne!(std::fs::read(run.join("transfer/windy/test_episodes.jsonl")).unwrap(), own[1]);
    for (f, bytes) in ["test.json", "test_episodes.jsonl", "model.safetensors"].iter().zip(&own) {
        assert_eq!(&std::fs::read(run.join(f)).unwrap(), bytes, "{f} changed");
    }
    // Another observation is refused before anything is written.
    let other = uavnav(&["eval", r, "--scenario", "nh-center"]);
    assert_eq!(other.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&other.stderr).contains("are not the policy's"));
    assert!(!run.join("transfer/nh-center").exists());
}

/// Ctrl-C (SIGINT), a scheduler's preemption (SIGTERM) and a closed
/// terminal (SIGHUP) all checkpoint and exit cleanly, and resume finishes
/// like an uninterrupted run.
#[test]
fn ctrl_c_sigterm_and_sighup_checkpoint_and_resume_finishes_like_an_uninterrupted_run() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let a = d.join("a");
    let full = json(&small_train(&a, "6000", &["--json"]));
    let wa = std::fs::read(a.join("model.safetensors")).unwrap();
    for signal in ["INT", "TERM", "HUP"] {
        let b = d.join(signal);
        // Same run, interrupted once its first evaluation is logged.
        let mut args = small_args(&b, "6000");
        args.push("--json".into());
        let child = Command::new(env!("CARGO_BIN_EXE_uavnav"))
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
        while std::fs::read_to_string(b.join("evals.jsonl")).map(|s| s.is_empty()).unwrap_or(true) {
            assert!(std::time::Instant::now() < deadline, "no evaluation logged");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        Command::new("kill").args([&format!("-{signal}"), &child.id().to_string()]).status().unwrap();
        let out = child.wait_with_output().unwrap();
        // 5 500 steps remain after the first evaluation: the signal lands mid-run.
        assert_eq!(out.status.code(), Some(130), "SIG{signal}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(String::from_utf8_lossy(&out.stderr).contains("uavnav resume"));
        assert!(b.join("checkpoint/COMPLETE").exists());
        assert!(!b.join("test.json").exists());
        let r = json(&uavnav(&["resume", b.to_str().unwrap(), "--json"]));
        assert_eq!(r, full, "SIG{signal}: resumed run differs from the uninterrupted one");
        let wb = std::fs::read(b.join("model.safetensors")).unwrap();
        assert!(wa == wb, "SIG{signal}: final weights differ");
    }
}
