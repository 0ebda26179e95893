//! SIGKILL at random moments, through the real binary: `uavnav train` (and
//! the `uavnav resume` runs after it) and `uavnav experiment` are killed
//! again and again. After every kill each complete checkpoint on disk passes
//! its checksums and loads; in the end `resume` (or the same experiment
//! command) finishes every run, with exactly the weights, test metrics and
//! test episodes of an uninterrupted run of the same seed.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;
use uavnav_rl::{checkpoint, trainer};

const BIN: &str = env!("CARGO_BIN_EXE_uavnav");
/// Checkpoints every 500 steps, so kills land before, between and during them.
const SETS: [&str; 5] =
    ["train.learning_starts=400", "eval.every=500", "eval.episodes=2", "eval.test_episodes=5", "train.batch_size=64"];

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("uavnav-kill-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn train_args(out: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        ["train", "--method", "dpca-arf-per-sac", "--scenario", "simple-avoid", "--steps", "10000", "--seed", "11"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    v.extend(["--out".to_string(), out.display().to_string()]);
    for s in SETS {
        v.extend(["--set".to_string(), s.to_string()]);
    }
    v
}

/// A fixed-seed generator for the kill delays (SplitMix64).
struct Delays(u64);
impl Delays {
    fn ms(&mut self, lo: u64, hi: u64) -> Duration {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        Duration::from_millis(lo + (z ^ (z >> 31)) % (hi - lo))
    }
}

/// Starts `args`, and SIGKILLs it after `delay` unless it has ended by then.
/// Returns whether it was killed.
fn run_and_kill(args: &[String], delay: Duration) -> bool {
    let mut child = Command::new(BIN).args(args).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    let until = std::time::Instant::now() + delay;
    while std::time::Instant::now() < until {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "{args:?} failed on its own: {status}");
            return false;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    true
}

/// Every complete checkpoint folder of a run passes its checksums, and the
/// newest loads as a trainer. Returns whether the kill caught a checkpoint
/// being written (a staging folder left behind).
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

#[test]
fn sigkilled_train_and_experiment_resume_to_the_uninterrupted_result() {
    let d = tmp("all");
    let mut delays = Delays(2026);
    let mut kills = 0;
    let mut mid_write = 0;

    // 1. `uavnav train`, then `uavnav resume` again and again.
    let reference = d.join("reference");
    status_ok(&train_args(&reference));
    let run = d.join("killed");
    let resume: Vec<String> = vec!["resume".into(), run.display().to_string()];
    let mut started = false;
    let mut train_kills = 0;
    while train_kills < 16 && !trainer::Trainer::is_finished(&run) {
        let args = if started { &resume } else { &train_args(&run) };
        started = true;
        if run_and_kill(args, delays.ms(20, 250)) {
            train_kills += 1;
            mid_write += assert_checkpoints_load(&run) as usize;
        }
    }
    status_ok(&resume);
    assert_eq!(result(&run), result(&reference), "train: the resumed run differs from the uninterrupted one");
    kills += train_kills;

    // 2. `uavnav experiment`, the same command again and again.
    let study = d.join("tiny.toml");
    let sets: Vec<String> = SETS.iter().map(|s| format!("\"{s}\"")).collect();
    std::fs::write(
        &study,
        format!(
            "name = \"tiny\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"dpca-arf-per-sac\"]\n\
             proposed = \"dpca-arf-per-sac\"\nseeds = 2\nsteps = 4000\nset = [{}]\n",
            sets.join(", ")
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
    let mut exp_kills = 0;
    while exp_kills < 8 && !runs.iter().all(|r| trainer::Trainer::is_finished(&killed.join(r))) {
        if run_and_kill(&exp(&killed), delays.ms(30, 400)) {
            exp_kills += 1;
            for r in &runs {
                if killed.join(r).exists() {
                    mid_write += assert_checkpoints_load(&killed.join(r)) as usize;
                }
            }
        }
    }
    status_ok(&exp(&killed));
    for r in &runs {
        assert_eq!(result(&killed.join(r)), result(&clean.join(r)), "experiment run {} differs", r.display());
    }
    kills += exp_kills;

    eprintln!(
        "{train_kills} kills of train/resume, {exp_kills} of experiment; {mid_write} caught a checkpoint mid-write"
    );
    assert!(kills >= 20, "only {kills} kills landed before the runs finished");
    std::fs::remove_dir_all(&d).unwrap();
}
