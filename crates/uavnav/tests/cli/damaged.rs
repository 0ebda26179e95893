//! Damaged files through the real binary: a truncated or corrupted
//! checkpoint, log, config or test result gives one line naming the file and
//! exit code 2; nothing falls back to defaults or loads garbage.

use super::common::uavnav;
use std::path::{Path, PathBuf};

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

fn truncate_half(p: &Path) {
    let b = std::fs::read(p).unwrap();
    std::fs::write(p, &b[..b.len() / 2]).unwrap();
}

fn flip_middle_byte(p: &Path) {
    let mut b = std::fs::read(p).unwrap();
    let i = b.len() / 2;
    b[i] ^= 0x40;
    std::fs::write(p, b).unwrap();
}

fn small_run(d: &Path) -> PathBuf {
    let run = d.join("run");
    let o = uavnav(&[
        "train",
        "--method",
        "dpca-arf-per-sac",
        "--scenario",
        "simple-avoid",
        "--steps",
        "1200",
        "--seed",
        "4",
        "--out",
        run.to_str().unwrap(),
        "--set",
        "train.learning_starts=300",
        "--set",
        "eval.every=600",
        "--set",
        "eval.episodes=2",
        "--set",
        "eval.test_episodes=3",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    run
}

type Damage = fn(&Path);

#[test]
fn damaged_run_files_are_named_and_refused() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let good = small_run(&d);
    // (what, damage, command: eval or resume, file named, message)
    let cases: Vec<(&str, Damage, &str, &str, &str)> = vec![
        (
            "truncated weights",
            |r| truncate_half(&r.join("checkpoint/agent.safetensors")),
            "eval",
            "checkpoint/agent.safetensors",
            "do not match the checksum",
        ),
        (
            "one flipped byte in the replay buffer",
            |r| flip_middle_byte(&r.join("checkpoint/replay.safetensors")),
            "resume",
            "checkpoint/replay.safetensors",
            "do not match the checksum",
        ),
        (
            "garbage state",
            |r| std::fs::write(r.join("checkpoint/state.json"), "{\"step\": 12").unwrap(),
            "resume",
            "checkpoint/state.json",
            "damaged",
        ),
        (
            "a missing checkpoint file",
            |r| std::fs::remove_file(r.join("checkpoint/state.json")).unwrap(),
            "resume",
            "checkpoint/state.json",
            "cannot read",
        ),
        (
            "a damaged manifest",
            |r| std::fs::write(r.join("checkpoint/COMPLETE"), "zz").unwrap(),
            "eval",
            "checkpoint/COMPLETE",
            "damaged manifest line `zz`",
        ),
        (
            // Without checksums (an older checkpoint) the file format itself is checked.
            "truncated weights, no checksums",
            |r| {
                std::fs::write(r.join("checkpoint/COMPLETE"), "").unwrap();
                truncate_half(&r.join("checkpoint/agent.safetensors"));
            },
            "eval",
            "checkpoint/agent.safetensors",
            "not a valid safetensors file",
        ),
        (
            "a log cut below the checkpoint",
            |r| truncate_half(&r.join("episodes.jsonl")),
            "resume",
            "episodes.jsonl",
            "log is shorter",
        ),
        (
            "a damaged config",
            |r| std::fs::write(r.join("config.toml"), "method = \"sac\"\n[train\n").unwrap(),
            "eval",
            "config.toml",
            "",
        ),
        (
            "a config with a bad value",
            |r| {
                let t = std::fs::read_to_string(r.join("config.toml")).unwrap();
                std::fs::write(r.join("config.toml"), t.replace("gamma = 0.99", "gamma = -3.0")).unwrap();
            },
            "resume",
            "config.toml",
            "train.gamma = -3 is not allowed",
        ),
    ];
    for (i, (what, damage, cmd, file, needle)) in cases.into_iter().enumerate() {
        let r = d.join(format!("case{i}"));
        copy_dir(&good, &r);
        std::fs::remove_file(r.join("test.json")).unwrap(); // unfinished, so resume has work to do
        damage(&r);
        let o = uavnav(&[cmd, r.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(err.contains(file), "{what}: `{err}` does not name {file}");
        assert!(err.contains(needle), "{what}: `{err}` lacks `{needle}`");
        assert_eq!(err.trim_end().lines().count(), 1, "{what}: not one line: {err}");
        assert!(!err.contains("panicked"), "{what}: {err}");
        assert!(!r.join("test.json").exists(), "{what}: the damaged run was run anyway");
    }
}

#[test]
fn damaged_logs_stop_the_report_and_name_the_file() {
    let tmp_dir = tempfile::tempdir().unwrap();
    let d = tmp_dir.path().to_path_buf();
    let study = d.join("s.toml");
    std::fs::write(
        &study,
        "name = \"s\"\nscenario = \"simple-avoid\"\nmethods = [\"sac\", \"per-sac\"]\nproposed = \"per-sac\"\nseeds = 1\n\
         steps = 800\nset = [\"train.learning_starts=300\", \"eval.every=400\", \"eval.episodes=2\", \
         \"eval.test_episodes=3\"]\n",
    )
    .unwrap();
    let out = d.join("exp");
    let o = uavnav(&["experiment", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let cases: Vec<(&str, &str, &str)> = vec![
        ("sac/seed0/evals.jsonl", "{\"step\": 400, \"success", "sac/seed0/evals.jsonl line 1: damaged"),
        ("per-sac/seed0/test.json", "{\"summary\": ", "per-sac/seed0/test.json: damaged"),
        ("sac/seed0/test_episodes.jsonl", "not json\n", "sac/seed0/test_episodes.jsonl line 1: damaged"),
    ];
    for (file, text, needle) in cases {
        let copy = d.join(format!("copy-{}", file.replace('/', "-")));
        copy_dir(&out, &copy);
        std::fs::write(copy.join(file), text).unwrap();
        let o = uavnav(&["report", copy.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(err.contains(needle), "{file}: `{err}` lacks `{needle}`");
        assert_eq!(err.trim_end().lines().count(), 1, "{file}: not one line: {err}");
    }
}
