//! Sharing a machine or a file system: a run directory is held alone while
//! a process trains in it (a second `train`, `train --force` or `resume`
//! is refused, naming the holder), and a study directory is held shared by
//! its running jobs (its record is not rewritten under them).

use super::common::{one_line_exit_2, uavnav, wait_for_file, watch};
use std::path::Path;

fn owned(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

#[test]
fn a_run_in_training_is_held_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let run = tmp.path().join("run");
    let r = run.to_str().unwrap();
    let train = ["train", "--method", "sac", "--scenario", "simple-avoid", "--steps", "200000", "--out", r];
    let mut first = watch(&owned(&[&train[..], &["--progress-lines"]].concat()), &[]);
    first.wait_for("training from step 0");
    let holder = format!("in use by process {} on ", first.child.id());
    one_line_exit_2(&uavnav(&train), &holder);
    let forced: Vec<&str> = train.iter().copied().chain(["--force"]).collect();
    one_line_exit_2(&uavnav(&forced), &holder);
    one_line_exit_2(&uavnav(&["resume", r]), &holder);
    assert!(run.join("config.toml").exists(), "--force deleted nothing");
    assert_eq!(first.signal_and_wait("INT").0, Some(130));
    // Released when the process ends: the run continues in another one,
    // interrupted once it is training.
    let mut again = watch(&owned(&["resume", r, "--progress-lines"]), &[]);
    again.wait_for("training from step");
    assert_eq!(again.signal_and_wait("INT").0, Some(130), "resume was not interrupted mid-run");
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
    let whole = watch(&owned(&["experiment", s, "--out", o, "--jobs", "1"]), &[]);
    // The job's run directory is held from before its config is written.
    wait_for_file(&Path::new(o).join("sac/seed0/config.toml"));
    // More seeds would rewrite the record under the running job.
    one_line_exit_2(&uavnav(&["experiment", s, "--out", o, "--seeds", "2"]), "in use by another process");
    // The same job from a second process finds its run directory held.
    one_line_exit_2(&uavnav(&["experiment", s, "--out", o, "--job", "0"]), "in use by process");
    assert_eq!(whole.signal_and_wait("INT").0, Some(130));
}
