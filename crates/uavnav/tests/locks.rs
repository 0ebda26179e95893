//! Sharing a machine or a file system: a run directory is held alone while
//! a process trains in it (a second `train`, `train --force` or `resume`
//! is refused, naming the holder), and a study directory is held shared by
//! its running jobs (its record is not rewritten under them).

use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_uavnav"))
}

fn out(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn spawn(args: &[&str]) -> Child {
    bin().args(args).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap()
}

fn wait_for(path: &Path) {
    let deadline = Instant::now() + Duration::from_secs(120);
    while !path.exists() {
        assert!(Instant::now() < deadline, "{} never appeared", path.display());
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn refused(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
}

/// Ctrl-C, and the exit code it ended with.
fn stop(child: Child) -> Option<i32> {
    Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    child.wait_with_output().unwrap().status.code()
}

#[test]
fn a_run_in_training_is_held_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let r = run.to_str().unwrap();
    let train = ["train", "--method", "sac", "--scenario", "simple-avoid", "--steps", "200000", "--out", r];
    let first = spawn(&train);
    wait_for(&run.join("evals.jsonl"));
    let holder = format!("in use by process {} on ", first.id());
    refused(&out(&train), &holder);
    let forced: Vec<&str> = train.iter().copied().chain(["--force"]).collect();
    refused(&out(&forced), &holder);
    refused(&out(&["resume", r]), &holder);
    assert!(run.join("config.toml").exists(), "--force deleted nothing");
    assert_eq!(stop(first), Some(130));
    // Released when the process ends: the run continues in another one.
    let again = spawn(&["resume", r]);
    std::thread::sleep(Duration::from_millis(1500));
    assert_eq!(stop(again), Some(130), "resume was not interrupted mid-run");
}

#[test]
fn a_running_study_is_not_rewritten_and_its_runs_are_not_taken() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("s.toml");
    std::fs::write(
        &study,
        "name = \"s\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\"]\nproposed = \"sac\"\nseeds = 1\nsteps = 200000\n",
    )
    .unwrap();
    let (s, o) = (study.to_str().unwrap(), tmp.path().join("exp"));
    let o = o.to_str().unwrap();
    let whole = spawn(&["experiment", s, "--out", o, "--jobs", "1"]);
    wait_for(&Path::new(o).join("sac/seed0/evals.jsonl"));
    // More seeds would rewrite the record under the running job.
    refused(&out(&["experiment", s, "--out", o, "--seeds", "2"]), "in use by another process");
    // The same job from a second process finds its run directory held.
    refused(&out(&["experiment", s, "--out", o, "--job", "0"]), "in use by process");
    assert_eq!(stop(whole), Some(130));
}
