//! A tiny grid study end to end through the binary: one arm per grid point
//! in its own run directories with its settings in force, and the report's
//! grid numbers equal to what is computed here from the runs' own files.

use super::common::uavnav;
use std::path::Path;

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

const STUDY: &str = r#"
name = "tiny-grid"
scenario = "simple-avoid"
methods = ["sac", "dpca-sac"]
proposed = "dpca-sac"
reference = "sac"
secondary = ["spl", "late_success"]
seeds = 2
steps = 1500
set = ["train.learning_starts=400", "eval.every=500", "eval.episodes=2", "eval.test_episodes=6", "train.batch_size=64"]

[grid]
design = "one_at_a_time"

[[grid.factor]]
name = "yaw"
key = "env.start_yaw"
levels = ["fixed", "uniform"]
default = "fixed"

[[grid.factor]]
name = "lr"
key = "train.lr"
levels = [3e-4, 1e-3]
default = 3e-4
methods = ["sac"]
"#;

/// Student's t interval of a mean of two values, by hand: t(0.975, 1) = 12.7062.
fn t_interval_of_two(a: f64, b: f64) -> (f64, f64) {
    let (m, sd) = ((a + b) / 2.0, (a - b).abs() / 2f64.sqrt());
    let h = 12.706_204_736 * sd / 2f64.sqrt();
    ((m - h).max(0.0), (m + h).min(1.0))
}

#[test]
fn tiny_grid_study_runs_every_point_and_reports_it() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("tiny-grid.toml");
    std::fs::write(&study, STUDY).unwrap();
    let out = tmp.path().join("exp");
    let (s, o) = (study.to_str().unwrap(), out.to_str().unwrap());
    let run = uavnav(&["experiment", s, "--out", o, "--jobs", "2"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    // 2 methods at their defaults + sac@yaw, dpca-sac@yaw, sac@lr: 5 arms × 2 seeds.
    assert!(
        String::from_utf8_lossy(&run.stdout).contains("10 runs finished"),
        "{}",
        String::from_utf8_lossy(&run.stdout)
    );
    for (arm, needle) in [
        ("sac@yaw=uniform", "start_yaw = \"uniform\""),
        ("dpca-sac@yaw=uniform", "start_yaw = \"uniform\""),
        ("sac@lr=0.001", "lr = 0.001"),
    ] {
        let cfg = std::fs::read_to_string(out.join(arm).join("seed1").join("config.toml")).unwrap();
        assert!(cfg.contains(needle), "{arm}: {cfg}");
    }
    assert!(!std::fs::read_to_string(out.join("sac/seed0/config.toml")).unwrap().contains("start_yaw"));

    let report = json(&out.join("report.json"));
    assert_eq!(report["format_version"], 5);
    let primary = &report["metrics"][0];
    let success = |arm: &str, seed: usize| {
        json(&out.join(arm).join(format!("seed{seed}")).join("test.json"))["summary"]["success_rate"].as_f64().unwrap()
    };
    // The yaw factor: both methods, default level = the methods' own runs.
    let yaw = &primary["grid"][0];
    assert_eq!((yaw["name"].as_str(), yaw["default"].as_str()), (Some("yaw"), Some("fixed")));
    for (ci, method) in ["sac", "dpca-sac"].iter().enumerate() {
        let curve = &yaw["curves"][ci];
        assert_eq!(curve["method"], *method);
        for (li, arm) in [method.to_string(), format!("{method}@yaw=uniform")].iter().enumerate() {
            let p = &curve["points"][li];
            assert_eq!(p["arm"], arm.as_str());
            let (a, b) = (success(arm, 0), success(arm, 1));
            assert!((p["mean"].as_f64().unwrap() - (a + b) / 2.0).abs() < 1e-12, "{arm}");
            let (lo, hi) = t_interval_of_two(a, b);
            assert!((p["ci"]["lo"].as_f64().unwrap() - lo).abs() < 1e-9, "{arm} lo");
            assert!((p["ci"]["hi"].as_f64().unwrap() - hi).abs() < 1e-9, "{arm} hi");
        }
    }
    // The proposed method minus the reference at the uniform level.
    let d = &yaw["contrasts"][1]["result"]["difference"];
    let want = (success("dpca-sac@yaw=uniform", 0) + success("dpca-sac@yaw=uniform", 1)) / 2.0
        - (success("sac@yaw=uniform", 0) + success("sac@yaw=uniform", 1)) / 2.0;
    assert!((d.as_f64().unwrap() - want).abs() < 1e-12);
    // lr applies to sac only: one curve, no contrast.
    let lr = &primary["grid"][1];
    assert_eq!(lr["curves"].as_array().unwrap().len(), 1);
    assert!(lr["contrasts"].as_array().unwrap().is_empty());
    assert_eq!(lr["curves"][0]["points"][1]["arm"], "sac@lr=0.001");
    // The exploratory family, counted by hand: dpca-sac − sac at yaw=uniform,
    // and each of the 3 grid points against its method's defaults = 4; every
    // one carries a q no smaller than its p.
    assert_eq!(primary["exploratory"], 4);
    let own = primary["arm_contrasts"].as_array().unwrap();
    let arms: Vec<&str> = own.iter().map(|c| c["arm"].as_str().unwrap()).collect();
    assert_eq!(arms, ["sac@yaw=uniform", "sac@lr=0.001", "dpca-sac@yaw=uniform"]);
    for c in own.iter().chain([&yaw["contrasts"][1]]) {
        let r = &c["result"];
        assert!(r["q_bh"].as_f64().unwrap() >= r["p"].as_f64().unwrap() - 1e-15, "{c}");
    }

    // Secondary metrics from the runs' own files: SPL from the test
    // episodes' paths, late success from the last evaluations.
    let run = out.join("sac@lr=0.001/seed0");
    let episodes: Vec<serde_json::Value> = std::fs::read_to_string(run.join("test_episodes.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let spl: f64 = episodes
        .iter()
        .map(|e| {
            let (p, l) = (e["path_length"].as_f64().unwrap(), e["straight_line"].as_f64().unwrap());
            if e["outcome"] == "success" {
                l / p.max(l)
            } else {
                0.0
            }
        })
        .sum::<f64>()
        / episodes.len() as f64;
    assert!((json(&run.join("test.json"))["summary"]["spl"].as_f64().unwrap() - spl).abs() < 1e-12);
    let evals: Vec<f64> = std::fs::read_to_string(run.join("evals.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()["success_rate"].as_f64().unwrap())
        .collect();
    assert_eq!(evals.len(), 3, "evaluations at 500, 1000, 1500");
    let late = &report["metrics"][2];
    assert_eq!(late["key"], "late_success");
    let lr_late = &late["grid"][1]["curves"][0]["points"][1];
    let other: f64 = std::fs::read_to_string(out.join("sac@lr=0.001/seed1/evals.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()["success_rate"].as_f64().unwrap())
        .sum::<f64>()
        / 3.0;
    let mean = (evals.iter().sum::<f64>() / 3.0 + other) / 2.0;
    assert!((lr_late["mean"].as_f64().unwrap() - mean).abs() < 1e-12);

    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for needle in [
        "## Grid: one factor at a time",
        "### `yaw` (`env.start_yaw`, default fixed)",
        "| uniform |",
        "order as at the default",
    ] {
        assert!(md.contains(needle), "report lacks {needle}:\n{md}");
    }
    let csv = std::fs::read_to_string(out.join("tables/grid.csv")).unwrap();
    // 3 metrics × (yaw: 2 methods × 2 levels + lr: 1 method × 2 levels) rows + the header.
    assert_eq!(csv.lines().count(), 1 + 3 * 6, "{csv}");
    // 3 metrics × 3 grid points against their defaults + the header.
    let contrasts = std::fs::read_to_string(out.join("tables/contrasts.csv")).unwrap();
    assert_eq!(contrasts.lines().count(), 1 + 3 * 3, "{contrasts}");
    assert!(std::fs::metadata(out.join("figures/grid.svg")).unwrap().len() > 1000);
}

#[test]
fn a_grid_default_that_is_not_the_methods_value_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("bad.toml");
    std::fs::write(
        &study,
        STUDY.replace("levels = [3e-4, 1e-3]\ndefault = 3e-4", "levels = [3e-4, 1e-3]\ndefault = 1e-3"),
    )
    .unwrap();
    let out = tmp.path().join("exp");
    let r = uavnav(&["experiment", study.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("grid factor lr: default = 0.001 is not allowed: sac runs with train.lr = 0.0003"), "{err}");
    assert!(!out.join("sac").exists(), "nothing is trained");
}
