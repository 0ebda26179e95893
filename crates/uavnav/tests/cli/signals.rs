//! Stop signals through the real binary. Ctrl-C (SIGINT), a scheduler's
//! preemption (SIGTERM) and a closed terminal (SIGHUP) are honoured within
//! a second wherever they land — between env steps, between the gradient
//! steps of one env step, inside an evaluation, inside the final test —
//! with a checkpoint that says what was still due, and exit code 130;
//! resume then finishes exactly as an uninterrupted run. Each signal is sent
//! once a line on stderr (`--progress-lines`) says the run is in the loop
//! under test, so it lands there by construction, not by a clock.

use super::common::{json, small_train_args, uavnav, uavnav_owned, watch};
use std::path::Path;
use std::time::Duration;

/// How long a signal may take to end the run: its unit of work, a small
/// checkpoint, the exit.
const WITHIN: Duration = Duration::from_secs(1);

/// A small sac run on simple-avoid whose replay (and so checkpoint) is small.
fn args(out: &Path, steps: u64, sets: &[&str]) -> Vec<String> {
    let mut extra = vec!["--set", "train.buffer_size=5000", "--json", "--progress-lines"];
    for s in sets {
        extra.extend(["--set", s]);
    }
    small_train_args("sac", "simple-avoid", steps, 5, out, &extra)
}

/// The same run uninterrupted, in `dir/reference`: its printed test result.
fn reference(dir: &Path, steps: u64, sets: &[&str]) -> serde_json::Value {
    json(&uavnav_owned(&args(&dir.join("reference"), steps, sets)))
}

/// Trains `args` into `dir/name`, sends `signal` once stderr shows
/// `ready`, checks the exit (code 130 within a second, a complete
/// checkpoint whose state has `pending`), and resumes: the test result and
/// every file of results must be those of the uninterrupted run (`full`,
/// in `dir/reference`).
#[allow(clippy::too_many_arguments)]
fn stopped_and_resumed(
    dir: &Path,
    full: &serde_json::Value,
    name: &str,
    steps: u64,
    sets: &[&str],
    ready: &str,
    signal: &str,
    pending: &str,
) {
    let (reference, run) = (dir.join("reference"), dir.join(name));
    let mut child = watch(&args(&run, steps, sets), &[]);
    child.wait_for(ready);
    let (code, took, seen) = child.signal_and_wait(signal);
    assert_eq!(code, Some(130), "{name}, SIG{signal}: {seen:?}");
    assert!(took <= WITHIN, "{name}, SIG{signal}: the run took {took:?} to stop");
    assert!(seen.iter().any(|l| l.contains("uavnav resume")), "{seen:?}");
    assert!(!run.join("test.json").exists(), "{name}: the signal landed after the run");
    uavnav_rl::checkpoint::verify(&run.join("checkpoint")).unwrap();
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("checkpoint/state.json")).unwrap()).unwrap();
    assert_eq!(state["format_version"], 2);
    let due = state["pending"].to_string();
    assert!(due.contains(pending), "{name}: pending work {due}, expected {pending}");
    let resumed = json(&uavnav(&["resume", run.to_str().unwrap(), "--json"]));
    assert_eq!(&resumed, full, "{name}: the resumed run differs from the uninterrupted one");
    for f in ["model.safetensors", "test.json", "test_episodes.jsonl", "evals.jsonl"] {
        let (a, b) = (std::fs::read(reference.join(f)).unwrap(), std::fs::read(run.join(f)).unwrap());
        if f == "evals.jsonl" {
            // Timing aside (steps per second, wall seconds), every evaluation is the same.
            let untimed = |t: &[u8]| -> Vec<serde_json::Value> {
                String::from_utf8_lossy(t)
                    .lines()
                    .map(|l| {
                        let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
                        v.as_object_mut().unwrap().retain(|k, _| k != "steps_per_sec" && k != "wall_seconds");
                        v
                    })
                    .collect()
            };
            assert_eq!(untimed(&a), untimed(&b), "{name}: {f} differs");
        } else {
            assert!(a == b, "{name}: {f} differs");
        }
    }
}

/// Between env steps: each of the three signals, after the first
/// evaluation (the run goes on for 5 500 steps).
#[test]
fn every_stop_signal_between_steps_checkpoints_and_resume_finishes_like_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let full = reference(tmp.path(), 6000, &[]);
    for signal in ["INT", "TERM", "HUP"] {
        stopped_and_resumed(tmp.path(), &full, signal, 6000, &[], "eval @500", signal, "nothing");
    }
}

/// An image run (issue 36), whose replay keeps its frames in 8 bits, once
/// each: stopped after its first evaluation and resumed, it finishes as
/// the uninterrupted run does, every file of results the same.
#[test]
fn an_image_run_stopped_and_resumed_finishes_like_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let sets = ["env.observation=\"image\"", "eval.every=300"];
    let full = reference(tmp.path(), 1200, &sets);
    stopped_and_resumed(tmp.path(), &full, "image", 1200, &sets, "eval @300", "TERM", "nothing");
}

/// Between the gradient steps of one env step: 200 of them after each step
/// from step 64 on, so nearly all of the run is spent there.
#[test]
fn a_signal_between_gradient_steps_is_honoured_there() {
    let tmp = tempfile::tempdir().unwrap();
    let sets = ["train.learning_starts=64", "train.gradient_steps=200", "eval.every=200"];
    let full = reference(tmp.path(), 200, &sets);
    stopped_and_resumed(tmp.path(), &full, "updates", 200, &sets, "training from step 0", "TERM", "updates");
}

/// Inside an evaluation of 10 000 episodes (seconds of flying).
#[test]
fn a_signal_inside_an_evaluation_is_honoured_there() {
    let tmp = tempfile::tempdir().unwrap();
    let sets = ["eval.episodes=10000"];
    let full = reference(tmp.path(), 1000, &sets);
    stopped_and_resumed(tmp.path(), &full, "evaluation", 1000, &sets, "step 500/1000: evaluating", "HUP", "evaluation");
}

/// Inside the final test, of 2 000 episodes (each recorded step by step).
#[test]
fn a_signal_inside_the_final_test_is_honoured_there() {
    let tmp = tempfile::tempdir().unwrap();
    let sets = ["eval.test_episodes=2000", "eval.every=1000"];
    let full = reference(tmp.path(), 1000, &sets);
    stopped_and_resumed(tmp.path(), &full, "test", 1000, &sets, "final test", "INT", "nothing");
}
