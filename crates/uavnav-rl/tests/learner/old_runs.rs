//! Runs made before the config had sections and the checkpoint state had a
//! version (committed fixtures, written by the release before this layout:
//! 3 000 steps, interrupted after step 2 000) still resume and evaluate; a
//! resumed old run keeps its recorded episodes and ends the same way every
//! time. (It no longer ends bit for bit as a fresh run today: the products
//! now run on our own kernel, which rounds differently from the build that
//! wrote the first 2 000 steps.)

use super::common::SIM;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;
use uavnav_rl::trainer::{load_agent, Quiet, RunOutcome, Trainer};
use uavnav_sim::Stop;

fn fixture(name: &str) -> tempfile::TempDir {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name);
    let dst = tempfile::tempdir().unwrap();
    copy_dir(&src, dst.path());
    dst
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

fn finish(t: &mut Trainer) {
    let RunOutcome::Finished(_) = t.run(&Stop::new(), &mut Quiet).unwrap() else { panic!("stopped") };
}

fn old_run_resumes_like_a_fresh_one(name: &str, method: &str) {
    let old = fixture(name);
    let cfg = RunDir::new(old.path()).read_config().unwrap();
    assert_eq!(cfg.method, method);
    // The flat [train] keys moved to their sections.
    assert_eq!((cfg.eval.every, cfg.eval.episodes, cfg.eval.test_episodes), (1000, 2, 3));
    assert_eq!((cfg.per.kappa, cfg.td3.policy_delay, cfg.dpca.hidden), (0.6, 2, Some(5)));
    // Evaluation loads the old checkpoint.
    let (_, agent) = load_agent(old.path()).unwrap();
    assert_eq!(agent.act_dim(), if method == "td3" { 3 } else { 2 });

    let before = std::fs::read_to_string(old.path().join("episodes.jsonl")).unwrap();
    let again = fixture(name);
    let mut resumed = Trainer::resume(old.path(), &SIM).unwrap();
    assert!(resumed.step() > 2000 && resumed.step() < 3000, "{}", resumed.step());
    finish(&mut resumed);
    let after = std::fs::read_to_string(old.path().join("episodes.jsonl")).unwrap();
    assert!(after.starts_with(&before) && after.len() > before.len(), "{name}: the old episodes were not kept");
    finish(&mut Trainer::resume(again.path(), &SIM).unwrap());
    for f in ["model.safetensors", "test.json", "test_episodes.jsonl", "episodes.jsonl"] {
        let (a, b) = (std::fs::read(old.path().join(f)).unwrap(), std::fs::read(again.path().join(f)).unwrap());
        assert!(a == b, "{name}: {f} differs between two resumptions of the same old run");
    }
}

#[test]
fn an_old_dpca_arf_per_sac_run_resumes_exactly() {
    old_run_resumes_like_a_fresh_one("v0-run-dpca-arf-per-sac", "dpca-arf-per-sac");
}

#[test]
fn an_old_td3_run_resumes_exactly() {
    old_run_resumes_like_a_fresh_one("v0-run-td3", "td3");
}

#[test]
fn an_unknown_state_version_is_named() {
    let run = fixture("v0-run-td3");
    let state = run.path().join("checkpoint/state.json");
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&state).unwrap()).unwrap();
    v["format_version"] = 99.into();
    std::fs::write(&state, v.to_string()).unwrap();
    std::fs::write(run.path().join("checkpoint/COMPLETE"), "").unwrap(); // no checksums
    let e = Trainer::resume(run.path(), &SIM).err().expect("refused").to_string();
    assert!(e.contains("checkpoint/state.json: format version 99 is newer than this build reads"), "{e}");
    // Counters of the wrong length in a version-0 state.
    v["format_version"] = serde_json::Value::Null;
    v.as_object_mut().unwrap().remove("format_version");
    v["counters"] = serde_json::json!([1, 2]);
    std::fs::write(&state, v.to_string()).unwrap();
    let e = Trainer::resume(run.path(), &SIM).err().expect("refused").to_string();
    assert!(e.contains("state.json: damaged: `counters` has 2 values, expected 3"), "{e}");
}
