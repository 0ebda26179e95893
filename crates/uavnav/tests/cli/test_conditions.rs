//! A study's `[[test]]` conditions end to end through the binary: every
//! finished run is flown under each, the results sit in the run's
//! `transfer/NAME/`, the report's table matches what is computed here
//! from those files, and a condition added to a finished study is flown
//! without retraining.

use super::common::uavnav;
use std::path::Path;

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

const STUDY: &str = r#"
name = "tiny-tests"
scenario = "simple-avoid"
methods = ["sac", "per-sac"]
proposed = "per-sac"
seeds = 2
steps = 1500
set = ["train.learning_starts=400", "eval.every=500", "eval.episodes=2", "eval.test_episodes=6", "train.batch_size=64"]

[[test]]
name = "windy"
set = ["env.wind_mean=[2.0, 0.0, 0.0]"]
"#;

#[test]
fn runs_are_flown_under_every_condition_and_reported_paired() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("tiny-tests.toml");
    std::fs::write(&study, STUDY).unwrap();
    let out = tmp.path().join("exp");
    let (s, o) = (study.to_str().unwrap(), out.to_str().unwrap());
    let run = uavnav(&["experiment", s, "--out", o, "--jobs", "2"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Tested elsewhere (Success rate, primary)"), "{report}");
    for m in ["sac", "per-sac"] {
        let (mut nominal, mut windy) = (Vec::new(), Vec::new());
        for seed in 0..2 {
            let run = out.join(m).join(format!("seed{seed}"));
            let t = json(&run.join("transfer/windy/transfer.json"));
            assert_eq!(t["env"]["wind_mean"], serde_json::json!([2.0, 0.0, 0.0]));
            assert_eq!(t["seeds"], json(&run.join("test.json"))["seeds"], "the run's own test episodes");
            windy.push(t["summary"]["success_rate"].as_f64().unwrap());
            nominal.push(json(&run.join("test.json"))["summary"]["success_rate"].as_f64().unwrap());
        }
        let mean = |v: &[f64]| (v[0] + v[1]) / 2.0;
        let change = (windy[0] - nominal[0] + windy[1] - nominal[1]) / 2.0;
        // report.json and tables/conditions.csv carry the same numbers.
        let js = json(&out.join("report.json"));
        assert_eq!(js["format_version"], 5);
        let c = js["conditions"].as_array().unwrap().iter().find(|c| c["name"] == "windy").unwrap();
        let a = c["arms"].as_array().unwrap().iter().find(|a| a["arm"] == m).unwrap();
        assert!((a["under"]["mean"].as_f64().unwrap() - mean(&windy)).abs() < 1e-12);
        assert!((a["change"]["mean"].as_f64().unwrap() - change).abs() < 1e-12);
        let csv = std::fs::read_to_string(out.join("tables/conditions.csv")).unwrap();
        let line = csv.lines().find(|l| l.starts_with(&format!("windy,success_rate,{m},2,"))).unwrap();
        let under: f64 = line.split(',').nth(7).unwrap().parse().unwrap();
        assert!((under - mean(&windy)).abs() < 1e-12, "{line}");
        let row = report.lines().find(|l| l.starts_with(&format!("| `{m}` | ")) && l.ends_with("| 2 |")).unwrap();
        let cells: Vec<&str> = row.split(" | ").collect();
        assert!(cells[1].starts_with(&format!("{:.3} [", mean(&nominal))), "{row}");
        assert!(cells[2].starts_with(&format!("{:.3} [", mean(&windy))), "{row}");
        assert!(
            cells[3].starts_with(&format!("{:.3} [", change))
                || cells[3].starts_with(&format!("{:.3} [", change + 0.0)),
            "{row}"
        );
    }
    // A condition added later is flown on the finished runs, not retrained.
    let model = std::fs::read(out.join("sac/seed0/model.safetensors")).unwrap();
    // With it, the classical controllers (declared later too: analysis, not runs).
    let with_controllers = STUDY.replacen("\n[[test]]", "controllers = [\"straight\", \"apf\"]\n\n[[test]]", 1);
    let more = format!("{with_controllers}\n[[test]]\nname = \"hard\"\nset = [\"env.difficulty=\\\"hard\\\"\"]\n");
    std::fs::write(&study, &more).unwrap();
    let again = uavnav(&["experiment", s, "--out", o, "--jobs", "2"]);
    assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
    assert_eq!(std::fs::read(out.join("sac/seed0/model.safetensors")).unwrap(), model);
    assert!(out.join("per-sac/seed1/transfer/hard/transfer.json").exists());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("### `hard`"));
    // The floor: each controller flown on the runs' test episodes, its own
    // test equal to `uavnav eval --policy`, and under both conditions.
    assert!(report.contains("## Classical controllers (the floor)"), "{report}");
    assert!(report.contains("![conditions](figures/conditions.svg)") && out.join("figures/conditions.svg").exists());
    for c in ["straight", "apf"] {
        let own = json(&out.join("controllers").join(c).join("transfer.json"));
        let eval = uavnav(&["eval", "--policy", c, "--scenario", "simple-avoid", "--episodes", "6", "--json"]);
        let direct: serde_json::Value = serde_json::from_slice(&eval.stdout).unwrap();
        assert_eq!(own["summary"], direct, "{c}");
        assert_eq!(own["seeds"], json(&out.join("sac/seed0/test.json"))["seeds"]);
        let windy = json(&out.join("controllers").join(c).join("transfer/windy/transfer.json"));
        assert_eq!(windy["env"]["wind_mean"], serde_json::json!([2.0, 0.0, 0.0]));
        assert!(out.join("controllers").join(c).join("transfer/hard/transfer.json").exists());
        // Its row: the success rate with a 95 % Wilson interval over 6 episodes.
        let p = direct["success_rate"].as_f64().unwrap();
        let z = 1.959_963_984_540_054f64;
        let (n, d) = (6.0, 1.0 + z * z / 6.0);
        let lo = ((p + z * z / (2.0 * n)) / d - z / d * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt()).max(0.0);
        let row = report.lines().find(|l| l.starts_with(&format!("| `{c}` | "))).unwrap();
        assert!(row.contains(&format!("| {p:.3} [{lo:.3}, ")), "{row}");
        let js = json(&out.join("report.json"));
        let entry = js["controllers"].as_array().unwrap().iter().find(|e| e["name"] == c).unwrap();
        assert_eq!(entry["results"][0]["condition"], "own test");
        assert_eq!(entry["results"][0]["success_rate"].as_f64().unwrap(), p);
        assert!((entry["results"][0]["ci"]["lo"].as_f64().unwrap() - lo).abs() < 1e-12);
        let csv = std::fs::read_to_string(out.join("tables/controllers.csv")).unwrap();
        assert!(csv.lines().any(|l| l.starts_with(&format!("{c},own test,{p},"))), "{csv}");
    }
    // A bad condition is refused before anything runs.
    std::fs::write(&study, format!("{STUDY}\n[[test]]\nname = \"lr\"\nset = [\"train.lr=1e-3\"]\n")).unwrap();
    let bad = uavnav(&["experiment", s, "--out", tmp.path().join("other").to_str().unwrap()]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("[[test]] \"lr\""),
        "{}",
        String::from_utf8_lossy(&bad.stderr)
    );
    assert!(!tmp.path().join("other").exists());
    for (extra, says) in [
        ("seeds = [2, 1]", "seeds = [2, 1] is not allowed"),
        ("episodes = 0", "episodes = 0 is not allowed"),
        ("against = \"nowhere\"", "against = \"nowhere\" is not allowed"),
        ("episodes = 3\nagainst = \"windy\"", "expected a condition on the same seeds and episodes"),
    ] {
        std::fs::write(
            &study,
            format!("{STUDY}\n[[test]]\nname = \"sub\"\nset = [\"env.wind_mean=[1.0, 0.0, 0.0]\"]\n{extra}\n"),
        )
        .unwrap();
        let bad = uavnav(&["experiment", s, "--out", tmp.path().join("other").to_str().unwrap()]);
        assert_eq!(bad.status.code(), Some(2), "{extra}");
        let err = String::from_utf8_lossy(&bad.stderr);
        assert!(err.contains(says) && err.lines().count() == 1, "{extra}: {err}");
        assert!(!tmp.path().join("other").exists());
    }
}

/// A condition on a subset (seed 1, the first 3 episodes) is measured
/// against one on the same subset, never against the whole test; the
/// metric a return, so that the two baselines differ.
#[test]
fn a_condition_on_a_subset_is_paired_with_one_on_the_same_subset() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("tiny-subset.toml");
    let subset = "seeds = [1, 1]\nepisodes = 3";
    let text = STUDY.replace("name = \"tiny-tests\"", "name = \"tiny-subset\"\nprimary = \"normalized_return\"")
        + &format!(
            "\n[[test]]\nname = \"calm-3\"\nset = [\"env.wind_mean=[0.0, 0.0, 0.0]\"]\n{subset}\n\n[[test]]\nname = \"windy-3\"\nset = [\"env.wind_mean=[2.0, 0.0, 0.0]\"]\n{subset}\nagainst = \"calm-3\"\n"
        );
    std::fs::write(&study, text).unwrap();
    let out = tmp.path().join("exp");
    let run = uavnav(&["experiment", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let js = json(&out.join("report.json"));
    for m in ["sac", "per-sac"] {
        assert!(!out.join(m).join("seed0/transfer/windy-3").exists(), "seed 0 is not in the condition's seeds");
        let run = out.join(m).join("seed1");
        let (calm, windy) =
            (json(&run.join("transfer/calm-3/transfer.json")), json(&run.join("transfer/windy-3/transfer.json")));
        let first = json(&run.join("test.json"))["seeds"][0].as_u64().unwrap();
        assert_eq!(windy["seeds"], serde_json::json!([first, first + 2]), "the first 3 test episodes");
        assert_eq!(calm["seeds"], windy["seeds"]);
        let read = |t: &serde_json::Value| t["summary"]["normalized_return"].as_f64().unwrap();
        let (c, w, own) = (read(&calm), read(&windy), read(&json(&run.join("test.json"))));
        assert_ne!(c, own, "the subset's baseline differs from the whole test's");
        let cond = js["conditions"].as_array().unwrap().iter().find(|c| c["name"] == "windy-3").unwrap();
        assert_eq!(cond["against"], "calm-3");
        let a = cond["arms"].as_array().unwrap().iter().find(|a| a["arm"] == m).unwrap();
        assert_eq!(a["seeds"], 1);
        assert!((a["nominal"]["mean"].as_f64().unwrap() - c).abs() < 1e-12);
        assert!((a["change"]["mean"].as_f64().unwrap() - (w - c)).abs() < 1e-12);
    }
    assert!(report.contains("| arm | under `calm-3` [95% CI] | under `windy-3` [95% CI] |"), "{report}");
}
