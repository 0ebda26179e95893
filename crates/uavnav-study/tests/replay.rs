//! A published run keeps the trajectories of a few test episodes only;
//! `uavnav view` flies the others again with the run's policy. That is
//! honest only if flying again gives the episode the test flew: here the
//! stored episodes of published runs (each study's kind of run: 2D, 3D,
//! moving obstacles, held-out test maps) are flown again
//! and compared field by field, per-step records included where stored.

use std::path::PathBuf;
use uavnav_rl::config::{merge, parse_set, ResolvedRun, RunConfig};
use uavnav_rl::run_dir::RunDir;
use uavnav_rl::trainer::{Quiet, RunOutcome, Trainer};
use uavnav_sim::{Simulator, Stop};
use uavnav_study::replay::fly_test_episodes;

fn published(run: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/results")).join(run)
}

/// The first `n` stored episodes of `run`, flown again, equal what is stored:
/// exactly, but for the trajectory, which a publication keeps to the
/// millimetre (`scripts/publish-study`), and the per-step records, which it
/// does not keep.
fn flies_again_as_stored(run: &str, n: usize) {
    let dir = published(run);
    let stored = RunDir::new(&dir).read_test_episodes().unwrap();
    let indices: Vec<usize> = (0..n).collect();
    assert!(stored.len() >= n && stored[..n].iter().all(|e| !e.trajectory.is_empty()), "{run}: stored trajectories");
    let flown = fly_test_episodes(&dir, &indices).unwrap();
    assert_eq!(flown.len(), n);
    for (i, (mut again, kept)) in flown.into_iter().zip(&stored).enumerate() {
        assert!(again.steps.is_some(), "{run} episode {i}: flown again with per-step records");
        assert_eq!(again.trajectory.len(), kept.trajectory.len(), "{run} episode {i}: trajectory length");
        for (t, (a, b)) in again.trajectory.iter().zip(&kept.trajectory).enumerate() {
            for k in 0..3 {
                assert!((a[k] - b[k]).abs() <= 0.5e-3 + 1e-9, "{run} episode {i} point {t}: {a:?} flown, {b:?} stored");
            }
        }
        again.trajectory.clone_from(&kept.trajectory);
        if kept.steps.is_none() {
            again.steps = None;
        }
        assert_eq!(&again, kept, "{run}: test episode {i} flown again differs from the stored one");
    }
}

/// A short run trained here: its test stores every episode with per-step
/// records, and flying them again gives the same, field by field.
#[test]
fn a_fresh_run_flies_its_test_episodes_again_with_the_same_per_step_records() {
    for scenario in ["simple-avoid", "nh-center"] {
        let mut t = uavnav_rl::method::base_table("dpca-arf-per-sac").unwrap();
        t.insert("scenario".into(), toml::Value::String(scenario.into()));
        for kv in ["train.steps=1200", "train.learning_starts=400", "train.buffer_size=1200", "train.batch_size=32"] {
            merge(&mut t, &parse_set(kv).unwrap());
        }
        t.insert("seed".into(), toml::Value::Integer(5));
        for kv in ["eval.every=1200", "eval.episodes=1", "eval.test_episodes=3"] {
            merge(&mut t, &parse_set(kv).unwrap());
        }
        let run = ResolvedRun::new(RunConfig::from_table(t, "test").unwrap()).unwrap();
        let tmp = tempfile::tempdir().unwrap();
        let mut trainer = Trainer::create(run, tmp.path(), false, &Simulator).unwrap();
        assert!(matches!(trainer.run(&Stop::new(), &mut Quiet).unwrap(), RunOutcome::Finished(_)));
        drop(trainer);
        let stored = RunDir::new(tmp.path()).read_test_episodes().unwrap();
        assert!(stored.iter().all(|e| e.steps.is_some() && !e.trajectory.is_empty()), "{scenario}: recorded");
        assert_eq!(fly_test_episodes(tmp.path(), &[0, 1, 2]).unwrap(), stored, "{scenario}");
        assert_eq!(fly_test_episodes(tmp.path(), &[2]).unwrap()[0], stored[2], "{scenario}: one episode alone");
    }
}

#[test]
fn a_2d_run_flies_its_test_episodes_again_exactly() {
    flies_again_as_stored("ablation-2d/dpca-arf-per-sac/seed0", 3);
}

#[test]
fn a_3d_run_flies_its_test_episodes_again_exactly() {
    flies_again_as_stored("main-3d-40/sac/seed0", 2);
}

#[test]
fn a_run_among_moving_obstacles_flies_its_test_episodes_again_exactly() {
    flies_again_as_stored("dynamic-3d/dpca-arf-per-sac/seed0", 2);
}

#[test]
fn a_run_tested_on_held_out_maps_flies_its_test_episodes_again_exactly() {
    flies_again_as_stored("generalization-3d/sac/seed0", 2);
}

#[test]
fn a_test_episode_of_an_unfinished_run_is_refused_with_its_reason() {
    let tmp = tempfile::tempdir().unwrap();
    let e = fly_test_episodes(tmp.path(), &[0]).unwrap_err().to_string();
    assert!(e.contains("config.toml"), "{e}");
    let run = tmp.path().join("run");
    std::fs::create_dir(&run).unwrap();
    std::fs::copy(published("ablation-2d/sac/seed0/config.toml"), run.join("config.toml")).unwrap();
    let e = fly_test_episodes(&run, &[0]).unwrap_err().to_string();
    assert!(e.contains("no test.json"), "{e}");
}
