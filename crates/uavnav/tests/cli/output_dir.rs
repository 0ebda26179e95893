//! Output problems are reported before any training starts: an existing run
//! (replaced only with --force), a path that cannot be a directory, a
//! read-only file system and a full one. The file-system cases run the
//! binary in a private mount namespace over a small tmpfs (`unshare`); where
//! this machine does not permit one, they are skipped, and the skip is
//! printed (`SKIPPED: tmpfs`) and counted in the test command's summary.

use super::common::{one_line_exit_2, skip, BIN};
use std::path::Path;
use std::process::{Command, Output};

fn train(out: &Path, extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = ["train", "--method", "sac", "--scenario", "simple-avoid", "--steps", "800", "--out"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    v.push(out.display().to_string());
    for s in ["train.learning_starts=300", "eval.every=400", "eval.episodes=1", "eval.test_episodes=2"] {
        v.extend(["--set".to_string(), s.to_string()]);
    }
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

/// The `unshare` arguments that give a private mount namespace here.
fn namespace_args() -> Vec<&'static str> {
    // As root a new mount namespace is enough; otherwise map ourselves to root in a user namespace.
    let root = Command::new("id").arg("-u").output().map(|o| o.stdout == b"0\n").unwrap_or(false);
    if root {
        vec!["--mount"]
    } else {
        vec!["--user", "--map-root-user", "--mount"]
    }
}

/// Whether this machine lets us mount a tmpfs in a private namespace.
fn tmpfs_permitted(mnt: &Path) -> bool {
    std::fs::create_dir_all(mnt).unwrap();
    let script = format!("mount -t tmpfs -o size=1m tmpfs '{}'", mnt.display());
    Command::new("unshare")
        .args(namespace_args())
        .args(["sh", "-c", &script])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs the binary with a tmpfs (mounted with `opts`) at `mnt`.
fn in_tmpfs(mnt: &Path, opts: &str, args: &[String]) -> Output {
    std::fs::create_dir_all(mnt).unwrap();
    let script = format!("mount -t tmpfs -o {opts} tmpfs '{}' && exec \"$0\" \"$@\"", mnt.display());
    let mut cmd = Command::new("unshare");
    cmd.args(namespace_args()).args(["sh", "-c", &script, BIN]).args(args);
    cmd.output().unwrap()
}

#[test]
fn an_existing_run_is_kept_unless_forced() {
    let d = tempfile::tempdir().unwrap();
    let run = d.path().join("run");
    let first = Command::new(BIN).args(train(&run, &[])).output().unwrap();
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let model = std::fs::read(run.join("model.safetensors")).unwrap();
    let again = Command::new(BIN).args(train(&run, &["--seed", "9"])).output().unwrap();
    one_line_exit_2(&again, "already holds a run: use `uavnav resume");
    assert_eq!(std::fs::read(run.join("model.safetensors")).unwrap(), model, "the refused run touched the old one");
    let forced = Command::new(BIN).args(train(&run, &["--seed", "9", "--force"])).output().unwrap();
    assert!(forced.status.success());
    assert!(std::fs::read_to_string(run.join("config.toml")).unwrap().contains("seed = 9"));
}

#[test]
fn a_path_that_cannot_be_a_directory_is_refused() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("plain-file"), "x").unwrap();
    let o = Command::new(BIN).args(train(&d.path().join("plain-file").join("run"), &[])).output().unwrap();
    one_line_exit_2(&o, "cannot create run directory");
}

#[test]
fn read_only_and_full_file_systems_fail_before_training() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let mnt = d.join("mnt");
    let run = mnt.join("run");
    if !tmpfs_permitted(&mnt) {
        return skip("tmpfs", "this machine does not permit a tmpfs in a private mount namespace (`unshare --mount`)");
    }
    // Read-only.
    one_line_exit_2(&in_tmpfs(&mnt, "size=64m,ro", &train(&run, &[])), "Read-only file system");
    // Room for the config but not for two checkpoints of a 50 000-transition buffer (~5.5 MiB each).
    one_line_exit_2(&in_tmpfs(&mnt, "size=3m", &train(&run, &[])), "MiB free): free space, or lower train.buffer_size");
    // The same run fits once its buffer is small.
    let small = train(&run, &["--set", "train.buffer_size=2000"]);
    let o = in_tmpfs(&mnt, "size=3m", &small);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // An experiment into a read-only place stops before any run starts.
    let study = d.join("s.toml");
    std::fs::write(
        &study,
        "name = \"s\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"per-sac\"]\nproposed = \"per-sac\"\nseeds = 1\nsteps = 800\nset = [\"train.learning_starts=300\"]\n",
    )
    .unwrap();
    let exp: Vec<String> = ["experiment", study.to_str().unwrap(), "--out", mnt.join("exp").to_str().unwrap()]
        .iter()
        .map(|s| s.to_string())
        .collect();
    one_line_exit_2(&in_tmpfs(&mnt, "size=64m,ro", &exp), "Read-only file system");
}
