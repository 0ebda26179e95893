//! A tiny study end to end through the binary: every run directory and the
//! report exist, a second invocation skips finished runs, and an unfinished
//! run is resumed to the same result.

use super::common::{uavnav, wait_for_file, BIN};
use std::path::PathBuf;
use std::process::Command;

#[test]
fn tiny_experiment_runs_reports_skips_and_resumes() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let study = d.join("tiny.toml");
    std::fs::write(
        &study,
        "name = \"tiny\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"dpca-arf-per-sac\"]\nproposed = \"dpca-arf-per-sac\"\nseeds = 2\nsteps = 2500\n\
         set = [\"train.learning_starts=400\", \"eval.every=1000\", \"eval.episodes=2\", \"eval.test_episodes=6\", \"train.batch_size=64\"]\n\
         [paper.sac]\nsuccess_rate = 1.0\n",
    )
    .unwrap();
    let out = d.join("exp");
    let (s, o) = (study.to_str().unwrap(), out.to_str().unwrap());
    let first = uavnav(&["experiment", s, "--out", o, "--jobs", "2"]);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    assert!(String::from_utf8_lossy(&first.stdout).contains("4 runs finished"));
    for m in ["sac", "dpca-arf-per-sac"] {
        for seed in 0..2 {
            let r = out.join(m).join(format!("seed{seed}"));
            for f in ["config.toml", "evals.jsonl", "test.json", "test_episodes.jsonl", "checkpoint/COMPLETE"] {
                assert!(r.join(f).exists(), "{m} seed {seed}: {f} missing");
            }
        }
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for needle in [
        "## Success rate (primary; higher is better)",
        "## Collision rate (secondary; lower is better)",
        "## Comparisons",
        "| `dpca-arf-per-sac` − `sac` |",
        "paper (1 seed)",
    ] {
        assert!(report.contains(needle), "report lacks {needle}:\n{report}");
    }
    // report.json holds what the runs' test results say, seed by seed.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let success = &json["metrics"][0];
    assert_eq!(success["key"], "success_rate");
    assert_eq!(success["primary"], true);
    let sac = &success["methods"][0];
    let mut sum = 0.0;
    for seed in 0..2 {
        let test: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join("sac").join(format!("seed{seed}")).join("test.json")).unwrap(),
        )
        .unwrap();
        let want = test["summary"]["success_rate"].as_f64().unwrap();
        assert_eq!(sac["per_seed"][seed].as_f64().unwrap(), want);
        sum += want;
    }
    assert!((sac["mean"].as_f64().unwrap() - sum / 2.0).abs() < 1e-12);
    let comparison = &success["comparisons"][0];
    assert_eq!(
        (comparison["method"].as_str(), comparison["against"].as_str()),
        (Some("dpca-arf-per-sac"), Some("sac"))
    );
    let csv = std::fs::read_to_string(out.join("tables").join("summary.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 7 * 2, "{csv}");
    for f in ["training_curves", "test_metrics", "trajectories_sac", "trajectories_dpca-arf-per-sac"] {
        let path = out.join("figures").join(format!("{f}.svg"));
        assert!(
            std::fs::metadata(&path).map(|m| m.len() > 1000).unwrap_or(false),
            "{} missing or empty",
            path.display()
        );
        assert!(!out.join("figures").join(format!("{f}.png")).exists(), "figures in one format: SVG");
        assert!(report.contains(&format!("figures/{f}.svg")), "report does not show {f}");
    }
    // Again: nothing to do.
    let second = uavnav(&["experiment", s, "--out", o]);
    assert!(String::from_utf8_lossy(&second.stdout).contains("0 runs finished, 4 already done"));
    // An unfinished run (its test result gone) is resumed from its checkpoint to the same result.
    let run = out.join("sac").join("seed1");
    let before = std::fs::read_to_string(run.join("test.json")).unwrap();
    std::fs::remove_file(run.join("test.json")).unwrap();
    let third = uavnav(&["experiment", s, "--out", o]);
    assert!(
        String::from_utf8_lossy(&third.stdout).contains("1 runs finished, 3 already done"),
        "{}",
        String::from_utf8_lossy(&third.stdout)
    );
    assert_eq!(std::fs::read_to_string(run.join("test.json")).unwrap(), before);
    // More seeds extend the study: only the new runs are trained.
    let more = uavnav(&["experiment", s, "--out", o, "--seeds", "3"]);
    assert!(
        String::from_utf8_lossy(&more.stdout).contains("2 runs finished, 4 already done"),
        "{}",
        String::from_utf8_lossy(&more.stdout)
    );
    // A different study into the same directory is refused.
    let other = uavnav(&["experiment", s, "--out", o, "--steps", "3000"]);
    assert_eq!(other.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&other.stderr).contains("holds a different experiment"));
}

/// Jobs as data: `--list-jobs --json` lists every job with its train
/// arguments, and `--job I` run by separate processes in a shuffled order,
/// some killed and run again, gives byte for byte the runs of one
/// `uavnav experiment`; the listed arguments alone make the same run too.
#[test]
fn jobs_run_one_by_one_equal_the_whole_study() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let study = d.join("tiny.toml");
    std::fs::write(
        &study,
        "name = \"tiny\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"per-sac\"]\nproposed = \"per-sac\"\nseeds = 2\nsteps = 3000\n\
         set = [\"train.learning_starts=400\", \"eval.every=500\", \"eval.episodes=2\", \"eval.test_episodes=4\", \"train.batch_size=64\"]\n",
    )
    .unwrap();
    let s = study.to_str().unwrap();
    let (whole, split) = (d.join("whole"), d.join("split"));
    let w = uavnav(&["experiment", s, "--out", whole.to_str().unwrap(), "--jobs", "2"]);
    assert!(w.status.success(), "{}", String::from_utf8_lossy(&w.stderr));
    let o = split.to_str().unwrap();
    let listed = uavnav(&["experiment", s, "--out", o, "--list-jobs", "--json"]);
    let jobs: Vec<serde_json::Value> = serde_json::from_slice(&listed.stdout).unwrap();
    assert_eq!(jobs.len(), 4);
    assert!(!split.exists(), "listing writes nothing");
    assert_eq!((jobs[2]["arm"].as_str(), jobs[2]["seed"].as_u64()), (Some("per-sac"), Some(0)));
    // Shuffled, the first two killed once mid-run: while they stage their
    // first checkpoint (the test pause holds the write open, so the kill
    // lands there by construction). A killed job leaves an unfinished run
    // with no complete checkpoint; run again, it starts over.
    for (k, i) in [3usize, 1, 0, 2].iter().enumerate() {
        let arg = i.to_string();
        if k < 2 {
            let run = PathBuf::from(jobs[*i]["dir"].as_str().unwrap());
            let mut child = Command::new(BIN)
                .args(["experiment", s, "--out", o, "--job", &arg])
                .env(uavnav_rl::checkpoint::TEST_PAUSE_VAR, "300")
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::null())
                .spawn()
                .unwrap();
            wait_for_file(&run.join("checkpoint.tmp/agent.safetensors"));
            child.kill().unwrap();
            child.wait().unwrap();
            assert!(run.join("config.toml").exists() && !run.join("test.json").exists(), "job {i} after the kill");
            assert!(uavnav_rl::checkpoint::find(&run).is_none(), "job {i}: a checkpoint completed before the kill");
        }
        let r = uavnav(&["experiment", s, "--out", o, "--job", &arg]);
        assert!(r.status.success(), "job {i}: {}", String::from_utf8_lossy(&r.stderr));
    }
    let again = uavnav(&["experiment", s, "--out", o, "--job", "1"]);
    assert_eq!(String::from_utf8_lossy(&again.stdout).trim(), "tiny job 1: skipped");
    let bad = uavnav(&["experiment", s, "--out", o, "--job", "4"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--job 4 is not allowed: study tiny has 4 jobs, 0 to 3"));
    // The listed train arguments of job 2, run by `uavnav train` into a third place.
    let mut args: Vec<String> =
        jobs[2]["train_args"].as_array().unwrap().iter().map(|a| a.as_str().unwrap().to_string()).collect();
    let alone = d.join("alone");
    *args.last_mut().unwrap() = alone.to_str().unwrap().to_string();
    let t = Command::new(BIN).args(&args).output().unwrap();
    assert!(t.status.success(), "{}", String::from_utf8_lossy(&t.stderr));
    for m in ["sac", "per-sac"] {
        for seed in 0..2 {
            for f in ["model.safetensors", "test.json", "test_episodes.jsonl"] {
                let a = std::fs::read(whole.join(m).join(format!("seed{seed}")).join(f)).unwrap();
                let b = std::fs::read(split.join(m).join(format!("seed{seed}")).join(f)).unwrap();
                assert!(a == b, "{m} seed {seed}: {f} differs");
                if (m, seed) == ("per-sac", 0) {
                    assert!(a == std::fs::read(alone.join(f)).unwrap(), "train_args: {f} differs");
                }
            }
        }
    }
    let rep = uavnav(&["report", o]);
    assert!(rep.status.success(), "{}", String::from_utf8_lossy(&rep.stderr));
}
