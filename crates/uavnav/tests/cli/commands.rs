//! The `uavnav` binary end to end: outputs users script against, and the
//! one-line errors with exit code 2 on bad input.

use super::common::{json, one_line_exit_2, small_train_args, uavnav, uavnav_owned};
use std::process::Output;

#[test]
fn eval_reports_the_same_metrics_as_the_library() {
    use uavnav_sim::rollout::{evaluate, Summary, TEST_SEED_BASE};
    use uavnav_sim::uav_env::UavEnv;
    use uavnav_sim::Stop;
    let v = json(&uavnav(&["eval", "--policy", "apf", "--scenario", "simple-avoid", "--episodes", "20", "--json"]));
    let cfg = uavnav_sim::ScenarioConfig::builtin("simple-avoid").unwrap();
    let mut env = UavEnv::new(&cfg).unwrap();
    let mut p = uavnav_sim::heuristics::by_name("apf", &cfg).unwrap();
    let flown = evaluate(&mut env, p.as_mut(), (0..20).map(|i| TEST_SEED_BASE + i), false, &Stop::new());
    let s = Summary::of(&flown.unwrap().unwrap());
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
        one_line_exit_2(&uavnav_owned(&args), needle);
    }
}

/// A small dpca-arf-per-sac run of `steps` steps into `out`.
fn small_train(out: &std::path::Path, steps: u64, extra: &[&str]) -> Output {
    uavnav_owned(&small_train_args("dpca-arf-per-sac", "simple-avoid", steps, 2, out, extra))
}

#[test]
fn train_then_eval_a_run_directory() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let run = d.join("run");
    let o = small_train(&run, 1500, &["--json"]);
    let test: serde_json::Value = json(&o);
    // The metrics printed are the ones in test.json, and eval RUN_DIR reproduces them.
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("test.json")).unwrap()).unwrap();
    assert_eq!(saved["summary"], test);
    let e = json(&uavnav(&["eval", run.to_str().unwrap(), "--episodes", "6", "--json"]));
    assert_eq!(e["success_rate"], test["success_rate"]);
    assert_eq!(e["avg_episode_length"], test["avg_episode_length"]);
    // Episode for episode the final test's, written beside the run's files.
    let retested = std::fs::read_to_string(run.join("eval_episodes.jsonl")).unwrap();
    assert_eq!(retested, std::fs::read_to_string(run.join("test_episodes.jsonl")).unwrap());
    // The resolved config records the switches and the override.
    let cfg = std::fs::read_to_string(run.join("config.toml")).unwrap();
    assert!(cfg.contains("actor_body = \"dpca\"") && cfg.contains("batch_size = 64"), "{cfg}");
    // A second train into the same directory is refused before anything runs.
    let again = small_train(&run, 1500, &[]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("already holds a run"));
    // Resuming a finished run is no error: it says so, exits 0, and with
    // --json prints the run's test result (as Python returns it).
    let r = uavnav(&["resume", run.to_str().unwrap()]);
    assert!(r.status.success() && String::from_utf8_lossy(&r.stdout).contains("is finished"));
    assert_eq!(json(&uavnav(&["resume", run.to_str().unwrap(), "--json"])), test);
}

/// `eval RUN_DIR --scenario/--set` flies the policy elsewhere: on its own
/// scenario it reproduces the trainer's final test, episode for episode;
/// in a steady wind hovering is no longer possible and the trajectories
/// show the drift; the run's own files are untouched.
#[test]
fn eval_elsewhere_writes_under_transfer_and_never_over_the_run() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let run = tmp_dir.path().join("run");
    json(&small_train(&run, 1000, &["--json"]));
    let r = run.to_str().unwrap();
    let own: Vec<Vec<u8>> = ["test.json", "test_episodes.jsonl", "model.safetensors"]
        .iter()
        .map(|f| std::fs::read(run.join(f)).unwrap())
        .collect();
    let same = json(&uavnav(&["eval", r, "--scenario", "simple-avoid", "--episodes", "6", "--json"]));
    let dir = run.join("transfer/simple-avoid");
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("test.json")).unwrap()).unwrap();
    assert_eq!(same, saved["summary"]);
    assert_eq!(std::fs::read(dir.join("test_episodes.jsonl")).unwrap(), own[1]);
    let windy = uavnav(&["eval", r, "--set", "env.wind_mean=[3.0,0.0,0.0]", "--episodes", "6", "--name", "windy"]);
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

/// A flight cut short resumes at its next episode (`flight_journal.rs`):
/// a journal holding the first two episodes of a straight flight (the
/// first marked by a changed return, so that one flown again would show)
/// and half of the third, as a kill leaves it, ends as the straight flight
/// did but for the mark; a journal of other settings is refused, kept.
#[test]
fn an_interrupted_flight_resumes_at_its_next_episode() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let run = tmp_dir.path().join("run");
    json(&small_train(&run, 1000, &["--json"]));
    let r = run.to_str().unwrap();
    let windy = ["eval", r, "--set", "env.wind_mean=[3.0,0.0,0.0]", "--episodes", "6", "--name", "windy"];
    assert!(uavnav(&windy).status.success());
    let dir = run.join("transfer/windy");
    let straight = std::fs::read_to_string(dir.join("test_episodes.jsonl")).unwrap();
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("transfer.json")).unwrap()).unwrap();
    // The journal's first line names the flight: what transfer.json records of it.
    let mut first = serde_json::json!({"format_version": 1});
    for k in ["method", "seed", "scenario", "env"] {
        first[k] = result[k].clone();
    }
    let lines: Vec<&str> = straight.lines().collect();
    let mut marked: serde_json::Value = serde_json::from_str(lines[0]).unwrap();
    marked["reference_return"] = serde_json::json!(marked["reference_return"].as_f64().unwrap() + 1000.0);
    let journal = format!("{first}\n{marked}\n{}\n{}", lines[1], &lines[2][..lines[2].len() / 2]);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("episodes.partial.jsonl"), &journal).unwrap();
    let o = uavnav(&windy);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let resumed = std::fs::read_to_string(dir.join("test_episodes.jsonl")).unwrap();
    let got: Vec<serde_json::Value> = resumed.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(got.len(), 6);
    assert_eq!(got[0], marked, "the journaled episode was flown again");
    assert_eq!(resumed.lines().skip(1).collect::<Vec<_>>(), lines[1..].to_vec());
    assert!(!dir.join("episodes.partial.jsonl").exists());
    // Another wind in the journal's first line: refused, one line, kept.
    first["env"]["wind_mean"] = serde_json::json!([1.0, 0.0, 0.0]);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::create_dir_all(&dir).unwrap();
    let other = format!("{first}\n{}\n", lines[0]);
    std::fs::write(dir.join("episodes.partial.jsonl"), &other).unwrap();
    one_line_exit_2(&uavnav(&windy), "holds episodes flown with other settings");
    assert_eq!(std::fs::read_to_string(dir.join("episodes.partial.jsonl")).unwrap(), other);
    assert!(!dir.join("transfer.json").exists());
}

/// A published policy flown through the quadrotor by `uavnav eval --set
/// env.vehicle=...`: the numbers `docs/vehicles.md` prints for
/// main-3d-40's sac seed 0 (success 0.70 on the kinematic model with no
/// wind and 0.00 in a 3 m/s wind; 0.60 and 0.68 through the quadrotor), on a copy of the
/// run, with the vehicle recorded in the transfer's result.
#[test]
fn a_published_policy_flies_through_the_quadrotor_as_the_docs_say() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let run = tmp_dir.path().join("sac0");
    let published = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results/main-3d-40/sac/seed0");
    std::fs::create_dir(&run).unwrap();
    for f in ["config.toml", "model.safetensors", "test.json", "provenance.json"] {
        std::fs::copy(std::path::Path::new(published).join(f), run.join(f)).unwrap();
    }
    let r = run.to_str().unwrap();
    let success = |sets: &[&str]| -> f64 {
        let mut args = vec!["eval", r, "--json"];
        for s in sets {
            args.extend(["--set", s]);
        }
        json(&uavnav(&args))["success_rate"].as_f64().unwrap()
    };
    let quad = "env.vehicle=\"quadrotor\"";
    let wind = "env.wind_mean=[3.0,0.0,0.0]";
    assert_eq!(success(&["env.wind_mean=[0.0,0.0,0.0]"]), 0.70);
    assert_eq!(success(&[wind]), 0.00);
    assert_eq!(success(&[quad]), 0.60);
    assert_eq!(success(&[quad, wind]), 0.68);
    let dir = std::fs::read_dir(run.join("transfer")).unwrap().flatten().find(|e| {
        let t = std::fs::read_to_string(e.path().join("transfer.json")).unwrap_or_default();
        t.contains("quadrotor") && !t.contains("wind_mean")
    });
    assert!(dir.is_some(), "no transfer result records the vehicle");
}

/// Runs that see cells (`--set env.observation="grid"` or `"image"`): each
/// trains on nh-center, records the option, reproduces its final test with
/// `eval`, and exports an ONNX model whose metadata names the cells (the
/// image's behind its encoder, whose layout and sharing the config
/// records); the
/// front-end export, which computes band risks, is refused with one line.
#[test]
fn grid_and_image_runs_train_evaluate_and_export() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let cases = [
        ("grid", vec![], "d_r4_c4", "cell (row 0, column 0) of a 5 x 5 grid"),
        (
            "image",
            vec!["--set", "encoder.layout=\"cnn_gap\""],
            "d_r11_c15",
            "pixel (row 0, column 0) of a 12 x 16 grid",
        ),
        ("image", vec!["--set", "encoder.shared=true"], "d_r11_c15", "pixel (row 0, column 0) of a 12 x 16 grid"),
    ];
    for (i, (observation, extra, last, meaning)) in cases.into_iter().enumerate() {
        let run = tmp_dir.path().join(format!("{observation}{i}"));
        let option = format!("env.observation=\"{observation}\"");
        let mut set = vec!["--set", option.as_str(), "--json"];
        set.extend(extra.iter().copied());
        let test = json(&uavnav_owned(&small_train_args("sac", "nh-center", 600, 2, &run, &set)));
        let cfg = std::fs::read_to_string(run.join("config.toml")).unwrap();
        assert!(cfg.contains(&format!("observation = \"{observation}\"")), "{cfg}");
        assert_eq!(cfg.contains("layout = \"cnn_gap\""), i == 1, "{cfg}");
        assert_eq!(cfg.contains("shared = true"), i == 2, "{cfg}");
        let e = json(&uavnav(&["eval", run.to_str().unwrap(), "--episodes", "6", "--json"]));
        assert_eq!(
            (e["success_rate"].clone(), e["avg_episode_length"].clone()),
            (test["success_rate"].clone(), test["avg_episode_length"].clone())
        );
        let onnx = tmp_dir.path().join(format!("{observation}{i}.onnx"));
        let x = uavnav(&["export", run.to_str().unwrap(), "--out", onnx.to_str().unwrap()]);
        assert!(x.status.success(), "{}", String::from_utf8_lossy(&x.stderr));
        let bytes = std::fs::read(&onnx).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        assert!(text.contains(last) && text.contains(meaning), "the metadata names the cells");
        assert_eq!(text.contains("GlobalAveragePool"), observation == "image", "the encoder is in the graph");
        let front = uavnav(&[
            "export",
            run.to_str().unwrap(),
            "--out",
            tmp_dir.path().join("f.onnx").to_str().unwrap(),
            "--front-end",
        ]);
        assert_eq!(front.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&front.stderr).contains("--front-end computes band risks"));
    }
}
