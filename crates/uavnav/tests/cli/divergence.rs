//! Divergence through the real binary: an absurd learning rate blows the
//! networks up right after learning starts. The run stops at once with a
//! message naming the step and the quantity; the checkpoint from before
//! stays intact and loadable, and resuming it diverges again identically.

use super::common::BIN;
use std::process::Command;

#[test]
fn divergence_stops_the_run_and_keeps_the_last_good_checkpoint() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let run = d.join("run");
    let r = run.to_str().unwrap();
    let args = [
        "train",
        "--method",
        "sac",
        "--scenario",
        "simple-avoid",
        "--steps",
        "3000",
        "--out",
        r,
        "--set",
        "train.lr=1e30",
        "--set",
        "train.learning_starts=500",
        "--set",
        "eval.every=500",
        "--set",
        "eval.episodes=1",
    ];
    let o = Command::new(BIN).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    // Updates start after step 500; the first one moves every weight by ±1e30, the next overflows.
    let step: u64 = err
        .split("training diverged at step ")
        .nth(1)
        .and_then(|s| s.split(':').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no step in `{err}`"));
    assert!((501..=510).contains(&step), "{err}");
    assert!(err.contains(" is NaN") || err.contains(" is inf") || err.contains(" is -inf"), "{err}");
    assert!(err.contains("the last good checkpoint is kept in"), "{err}");
    // The checkpoint of step 500 (saved before any update) is intact and loads.
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("checkpoint/state.json")).unwrap()).unwrap();
    assert_eq!(state["step"], 500);
    uavnav_rl::checkpoint::verify(&run.join("checkpoint")).unwrap();
    let eval = Command::new(BIN).args(["eval", r, "--episodes", "2", "--json"]).output().unwrap();
    assert!(eval.status.success(), "{}", String::from_utf8_lossy(&eval.stderr));
    assert!(!run.join("test.json").exists());
    // Resuming replays the same steps and diverges at the same place.
    let again = Command::new(BIN).args(["resume", r]).output().unwrap();
    assert_eq!(String::from_utf8_lossy(&again.stderr), err);
}
