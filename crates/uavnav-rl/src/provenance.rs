//! `provenance.json`: what made a run's numbers — the build (commit,
//! compiler, dependency versions) and the CPU code path the kernels took —
//! once per session of the run (its start and every resume), since a run
//! resumed elsewhere may continue on another build or machine.

use crate::file_error::{err, FileError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

pub const FORMAT_VERSION: u32 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub format_version: u32,
    pub sessions: Vec<Session>,
}

/// One process that trained the run from `from_step` on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Session {
    pub from_step: u64,
    pub uavnav_version: String,
    /// The git commit built (`-modified` when the tree had uncommitted changes).
    pub commit: String,
    pub rustc: String,
    /// The vector unit the element-wise kernels and gemm dispatched to:
    /// `avx512`, `avx2+fma` or `baseline` (their results differ in the last bits).
    pub cpu_path: String,
    pub dependencies: BTreeMap<String, String>,
}

impl Session {
    /// This process, starting at `from_step`.
    pub fn current(from_step: u64) -> Self {
        let dependencies = env!("UAVNAV_DEPENDENCIES")
            .split(',')
            .filter_map(|kv| kv.split_once('='))
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        Session {
            from_step,
            uavnav_version: env!("CARGO_PKG_VERSION").to_string(),
            commit: env!("UAVNAV_COMMIT").to_string(),
            rustc: env!("UAVNAV_RUSTC").to_string(),
            cpu_path: uavnav_nn::simd::path_name().to_string(),
            dependencies,
        }
    }
}

impl Provenance {
    /// Adds this session to the run's file (creating it if the run has none,
    /// as runs made before provenance was recorded).
    pub fn record(path: &Path, from_step: u64) -> Result<(), FileError> {
        let mut p = if path.exists() {
            Self::read(path)?
        } else {
            Provenance { format_version: FORMAT_VERSION, sessions: Vec::new() }
        };
        p.sessions.retain(|s| s.from_step < from_step);
        p.sessions.push(Session::current(from_step));
        let text = serde_json::to_string_pretty(&p).expect("provenance serialises");
        uavnav_sim::scene::file::write_atomic(path, text.as_bytes())
            .map_err(|e| err(path, format!("cannot write: {e}")))
    }

    pub fn read(path: &Path) -> Result<Self, FileError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        let p: Provenance = serde_json::from_str(&text).map_err(|e| err(path, format!("damaged: {e}")))?;
        if p.format_version > FORMAT_VERSION {
            return Err(err(
                path,
                format!(
                    "format version {} is newer than this build reads (up to {FORMAT_VERSION}): update uavnav",
                    p.format_version
                ),
            ));
        }
        Ok(p)
    }
}
