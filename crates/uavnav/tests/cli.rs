//! The `uavnav` binary end to end: outputs users script against, and the
//! one-line errors with exit code 2 on bad input.

use std::path::PathBuf;
use std::process::{Command, Output};

fn uavnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_uavnav")).args(args).output().expect("runs")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("uavnav-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

#[test]
fn eval_reports_the_same_metrics_as_the_library() {
    use uavnav_sim::env::UavEnv;
    use uavnav_sim::rollout::{evaluate, Summary, TEST_SEED_BASE};
    let v = json(&uavnav(&["eval", "--policy", "apf", "--scenario", "simple-avoid", "--episodes", "20", "--json"]));
    let cfg = uavnav_sim::ScenarioConfig::builtin("simple-avoid").unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let mut p = uavnav_sim::heuristics::by_name("apf", &cfg).unwrap();
    let s = Summary::of(&evaluate(&mut env, p.as_mut(), (0..20).map(|i| TEST_SEED_BASE + i), false));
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
    let d = tmp("scene");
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
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let d = tmp("bad");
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
    std::fs::remove_dir_all(&d).unwrap();
}
