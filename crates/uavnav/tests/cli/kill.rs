//! SIGKILL through the real binary, at moments chosen from what the run
//! does, not from a clock: `uavnav train` (and the `uavnav resume` runs after
//! it) and `uavnav experiment` are killed again and again, alternately in
//! the middle of writing a checkpoint (the test-only pause between staged
//! files holds the write open, so the kill lands there by construction) and
//! just after a checkpoint was committed. After every kill each complete
//! checkpoint on disk passes its checksums and loads; in the end `resume` (or
//! the same experiment command) finishes every run, with exactly the
//! weights, test metrics and test episodes of an uninterrupted run.

use super::common::{small_set_line, small_train_args, BIN};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;
use uavnav_rl::checkpoint::{self, TEST_PAUSE_VAR};
use uavnav_rl::trainer;
/// Milliseconds the killed runs pause between the staged files of a checkpoint.
const PAUSE_MS: &str = "150";

/// A 10 000-step run, checkpointed every 500 steps (`SMALL`).
fn train_args(out: &Path) -> Vec<String> {
    small_train_args("dpca-arf-per-sac", "simple-avoid", 10_000, 11, out, &[])
}

/// Where a kill lands.
#[derive(Clone, Copy, PartialEq, Debug)]
enum When {
    /// While a checkpoint is being staged (its first file written, the rest not).
    MidWrite,
    /// Right after a checkpoint was committed.
    AfterCommit,
}

fn staging(run: &Path) -> bool {
    checkpoint::dirs(run).1.join("agent.safetensors").exists()
}

/// Starts `args` with the checkpoint pause, waits until one of `runs` is at
/// the moment `when`, and SIGKILLs it. Returns false if it finished first.
fn kill_at(args: &[String], runs: &[PathBuf], when: When) -> bool {
    let mut child: Child = Command::new(BIN)
        .args(args)
        .env(TEST_PAUSE_VAR, PAUSE_MS)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut seen_staging = vec![false; runs.len()];
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "{args:?} failed on its own: {status}");
            return false;
        }
        for (i, r) in runs.iter().enumerate() {
            let now = staging(r);
            let hit = match when {
                When::MidWrite => now,
                When::AfterCommit => seen_staging[i] && !now && checkpoint::find(r).is_some(),
            };
            if hit {
                child.kill().unwrap(); // SIGKILL on Unix
                child.wait().unwrap();
                return true;
            }
            seen_staging[i] |= now;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

/// Every complete checkpoint folder of a run passes its checksums, and the
/// newest loads. Returns whether a staging folder was left behind.
fn assert_checkpoints_load(run: &Path) -> bool {
    let (cur, tmp, old) = checkpoint::dirs(run);
    let mid_write = tmp.exists() || old.exists();
    for d in [cur, tmp, old] {
        if d.join("COMPLETE").exists() {
            checkpoint::verify(&d).unwrap_or_else(|e| panic!("after a kill: {e}"));
        }
    }
    if checkpoint::find(run).is_some() {
        trainer::load_agent(run).unwrap_or_else(|e| panic!("after a kill: {e}"));
    }
    mid_write
}

/// What must be identical between a killed-and-resumed run and a clean one.
fn result(run: &Path) -> (Vec<u8>, serde_json::Value, String) {
    let test: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("test.json")).unwrap()).unwrap();
    (
        std::fs::read(run.join("model.safetensors")).unwrap(),
        test["summary"].clone(),
        std::fs::read_to_string(run.join("test_episodes.jsonl")).unwrap(),
    )
}

fn status_ok(args: &[String]) {
    let o = Command::new(BIN).args(args).output().unwrap();
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
}

/// Kills `args` `kills` times, alternating mid-write and after-commit;
/// returns how many left a staging folder behind.
fn kill_repeatedly(first: &[String], again: &[String], runs: &[PathBuf], kills: usize) -> usize {
    let mut left_staging = 0;
    for k in 0..kills {
        let when = if k % 2 == 0 { When::MidWrite } else { When::AfterCommit };
        let args = if k == 0 { first } else { again };
        assert!(kill_at(args, runs, when), "kill {k} ({when:?}): the run finished before it");
        for r in runs.iter().filter(|r| r.exists()) {
            left_staging += assert_checkpoints_load(r) as usize;
        }
    }
    left_staging
}

#[test]
fn sigkilled_train_and_experiment_resume_to_the_uninterrupted_result() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path();

    // 1. `uavnav train`, then `uavnav resume` again and again.
    let reference = d.join("reference");
    status_ok(&train_args(&reference));
    let run = d.join("killed");
    let resume: Vec<String> = vec!["resume".into(), run.display().to_string()];
    let staged = kill_repeatedly(&train_args(&run), &resume, std::slice::from_ref(&run), 8);
    assert!(staged >= 4, "only {staged} of the 4 mid-write kills left a staging folder");
    status_ok(&resume);
    assert_eq!(result(&run), result(&reference), "train: the resumed run differs from the uninterrupted one");

    // 2. `uavnav experiment`, the same command again and again.
    let study = d.join("tiny.toml");
    std::fs::write(
        &study,
        format!(
            "name = \"tiny\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"dpca-arf-per-sac\"]\n\
             proposed = \"dpca-arf-per-sac\"\nseeds = 2\nsteps = 4000\n{}",
            small_set_line()
        ),
    )
    .unwrap();
    let exp = |out: &Path| -> Vec<String> {
        ["experiment", study.to_str().unwrap(), "--jobs", "2", "--out", out.to_str().unwrap()]
            .iter()
            .map(|s| s.to_string())
            .collect()
    };
    let clean = d.join("exp-clean");
    status_ok(&exp(&clean));
    let killed = d.join("exp-killed");
    let runs: Vec<PathBuf> = ["sac", "dpca-arf-per-sac"]
        .iter()
        .flat_map(|m| (0..2).map(move |s| PathBuf::from(m).join(format!("seed{s}"))))
        .collect();
    let killed_runs: Vec<PathBuf> = runs.iter().map(|r| killed.join(r)).collect();
    let staged = kill_repeatedly(&exp(&killed), &exp(&killed), &killed_runs, 4);
    assert!(staged >= 2, "only {staged} staging folders after the 2 mid-write kills");
    status_ok(&exp(&killed));
    for r in &runs {
        assert_eq!(result(&killed.join(r)), result(&clean.join(r)), "experiment run {} differs", r.display());
    }
}
