//! The layout of a run directory, and creating, reading and finishing one:
//!
//! ```text
//! RUN_DIR/config.toml          the resolved RunConfig (written first, atomically)
//!         provenance.json      build, compiler, CPU path of each session
//!         episodes.jsonl       one EpisodeRecord per training episode
//!         evals.jsonl          one EvalRecord per evaluation
//!         checkpoint/          the newest complete checkpoint (checkpoint.rs)
//!         test_episodes.jsonl  the final test's episodes, with trajectories
//!         model.safetensors    the trained networks (no targets, no optimizer)
//!         test.json            the TestResult, written last: a finished run
//!         tb/                  TensorBoard event files, one per session
//!         .lock                held by the process training here (lock.rs)
//!         eval_episodes.jsonl  `uavnav eval RUN_DIR`'s episodes (re-tests)
//!         transfer/NAME/       the policy flown elsewhere (transfer.rs)
//! ```

use crate::config::{ConfigError, RunConfig};
use crate::file_error::{err, FileError};
use crate::jsonl;
use crate::lock::{DirLock, LOCK_FILE};
use crate::provenance::Provenance;
use crate::records::{canonical, EpisodeRecord, EvalRecord, TestResult};
use crate::tensor_file::TensorFile;
use std::path::{Path, PathBuf};
use uavnav_sim::rollout::Episode;
use uavnav_sim::scene::file::write_atomic;

pub const CONFIG: &str = "config.toml";
pub const PROVENANCE: &str = "provenance.json";
pub const EPISODES_LOG: &str = "episodes.jsonl";
pub const EVALS_LOG: &str = "evals.jsonl";
pub const TEST_EPISODES: &str = "test_episodes.jsonl";
pub const MODEL: &str = "model.safetensors";
pub const TEST: &str = "test.json";
pub const EVAL_EPISODES: &str = "eval_episodes.jsonl";

#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    #[error(transparent)]
    File(#[from] FileError),
    #[error("{0}")]
    Exists(String),
}

/// A run directory (which need not hold a run yet).
#[derive(Clone, Debug, PartialEq)]
pub struct RunDir {
    path: PathBuf,
}

impl RunDir {
    pub fn new(path: &Path) -> Self {
        RunDir { path: path.to_path_buf() }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn file(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }

    /// Whether the run finished (its `test.json` exists).
    pub fn is_finished(&self) -> bool {
        self.file(TEST).exists()
    }

    /// Makes the directory ready for a new run of `cfg` and holds it (the
    /// lock, `lock.rs`, is the caller's for as long as it trains there):
    /// refuses a directory another process holds, and a run without
    /// `force`; checks that the disk takes `disk` bytes (two checkpoints
    /// and the test's episodes, `resources::Footprint::disk`) before any
    /// training starts, so an unwritable or full directory fails here and
    /// not hours later; then writes the config (whole or not at all) and
    /// empty logs.
    pub fn create(path: &Path, force: bool, cfg: &RunConfig, disk: u64) -> Result<(Self, DirLock), RunDirError> {
        let dir = RunDir::new(path);
        std::fs::create_dir_all(path).map_err(|e| err(path, format!("cannot create run directory: {e}")))?;
        let lock = DirLock::exclusive(path)?;
        if dir.file(CONFIG).exists() || dir.file("checkpoint").exists() {
            if !force {
                return Err(RunDirError::Exists(format!(
                    "{} already holds a run: use `uavnav resume {}` to continue it, or --force to replace it",
                    path.display(),
                    path.display()
                )));
            }
            // Everything but the lock we hold.
            let entries = std::fs::read_dir(path).map_err(|e| err(path, format!("cannot clear: {e}")))?;
            for entry in entries {
                let p = entry.map_err(|e| err(path, format!("cannot clear: {e}")))?.path();
                if p.file_name().is_some_and(|n| n == LOCK_FILE) {
                    continue;
                }
                let removed = if p.is_dir() { std::fs::remove_dir_all(&p) } else { std::fs::remove_file(&p) };
                removed.map_err(|e| err(&p, format!("cannot clear: {e}")))?;
            }
        }
        crate::resources::check_disk(path, disk)?;
        dir.write_config(cfg)?;
        dir.empty_logs()?;
        Ok((dir, lock))
    }

    /// Starts both logs empty (a run from step 0).
    pub fn empty_logs(&self) -> Result<(), FileError> {
        for log in [EPISODES_LOG, EVALS_LOG] {
            let p = self.file(log);
            std::fs::write(&p, b"").map_err(|e| err(&p, format!("cannot write: {e}")))?;
        }
        Ok(())
    }

    /// (Re)writes `config.toml`, atomically: a kill leaves no half config.
    pub fn write_config(&self, cfg: &RunConfig) -> Result<(), FileError> {
        let p = self.file(CONFIG);
        write_atomic(&p, cfg.to_toml().as_bytes()).map_err(|e| err(&p, format!("cannot write: {e}")))
    }

    /// The run's `config.toml`, validated (older layouts included).
    pub fn read_config(&self) -> Result<RunConfig, FileError> {
        let p = self.file(CONFIG);
        let text = std::fs::read_to_string(&p).map_err(|e| err(&p, format!("cannot read: {e}")))?;
        let table: toml::Table =
            text.parse().map_err(|e: toml::de::Error| err(&p, e.to_string().replace('\n', " ")))?;
        RunConfig::from_table(table, &p.display().to_string()).map_err(|e| match e {
            // The origin is already the file's path.
            ConfigError::Parse { message, .. } => err(&p, message),
            e => err(&p, e.to_string()),
        })
    }

    /// Notes that a process trains this run from `step` on.
    pub fn record_session(&self, step: u64) -> Result<(), FileError> {
        Provenance::record(&self.file(PROVENANCE), step)
    }

    pub fn append_episode(&self, r: &EpisodeRecord) -> Result<(), FileError> {
        jsonl::append_line(&self.file(EPISODES_LOG), &canonical(r))
    }

    pub fn append_eval(&self, r: &EvalRecord) -> Result<(), FileError> {
        jsonl::append_line(&self.file(EVALS_LOG), &canonical(r))
    }

    /// Sizes of the two logs (a checkpoint keeps them).
    pub fn log_sizes(&self) -> [u64; 2] {
        [jsonl::size(&self.file(EPISODES_LOG)), jsonl::size(&self.file(EVALS_LOG))]
    }

    /// Cuts both logs back to the sizes a checkpoint kept.
    pub fn truncate_logs(&self, sizes: [u64; 2]) -> Result<(), FileError> {
        for (log, bytes) in [EPISODES_LOG, EVALS_LOG].iter().zip(sizes) {
            jsonl::truncate(&self.file(log), bytes)?;
        }
        Ok(())
    }

    pub fn read_evals(&self) -> Result<Vec<EvalRecord>, FileError> {
        jsonl::read(&self.file(EVALS_LOG))
    }

    pub fn read_episodes(&self) -> Result<Vec<EpisodeRecord>, FileError> {
        jsonl::read(&self.file(EPISODES_LOG))
    }

    pub fn read_test_episodes(&self) -> Result<Vec<Episode>, FileError> {
        jsonl::read(&self.file(TEST_EPISODES))
    }

    /// The final test, or `None` for an unfinished run.
    pub fn read_test(&self) -> Result<Option<TestResult>, FileError> {
        let p = self.file(TEST);
        if !p.exists() {
            return Ok(None);
        }
        TestResult::read(&p).map(Some)
    }

    /// A re-test's episodes (`uavnav eval RUN_DIR`), beside the run's own
    /// files and never over them, atomically.
    pub fn write_eval_episodes(&self, episodes: &[Episode]) -> Result<(), FileError> {
        let p = self.file(EVAL_EPISODES);
        write_atomic(&p, jsonl::lines(episodes).as_bytes()).map_err(|e| err(&p, format!("cannot write: {e}")))
    }

    /// Writes the final outputs, `test.json` last so that its presence
    /// marks a finished run.
    pub fn finish(&self, episodes: &[Episode], model: &TensorFile, result: &TestResult) -> Result<(), FileError> {
        let write = |name: &str, bytes: &[u8]| {
            let p = self.file(name);
            write_atomic(&p, bytes).map_err(|e| err(&p, format!("cannot write: {e}")))
        };
        write(TEST_EPISODES, jsonl::lines(episodes).as_bytes())?;
        let tmp = self.file(".model.safetensors.tmp");
        model.write(&tmp)?;
        std::fs::rename(&tmp, self.file(MODEL)).map_err(|e| err(&self.file(MODEL), format!("cannot write: {e}")))?;
        write(TEST, result.to_json().as_bytes())
    }
}
