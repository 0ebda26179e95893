//! The episodes of a transfer flown so far, so that a flight stopped or
//! killed part-way resumes at the next episode instead of the first (a
//! flight through Betaflight's firmware runs at real time: minutes an
//! episode). `RUN/transfer/NAME/episodes.partial.jsonl` holds a first line
//! naming what is flown — the run, the scenario and the env options in
//! force — and then one `Episode` per line, appended as each ends. The
//! transfer's results are written whole at the end (`transfer.rs`) and the
//! journal removed.
//!
//! An episode is a function of its seed and the policy, so the episodes
//! of a resumed flight are those of one flown straight through (in our
//! simulator bit for bit; Betaflight's clock is the wall clock). A journal
//! of other settings is refused rather than mixed in; a last line cut
//! short by a kill is dropped and that episode flown again.

use crate::file_error::{err, FileError};
use crate::jsonl;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use uavnav_sim::registry::EnvOptions;
use uavnav_sim::rollout::Episode;

pub const JOURNAL: &str = "episodes.partial.jsonl";
/// The version of the journal's first line.
pub const FORMAT_VERSION: u32 = 1;

/// The journal's first line: what the episodes after it were flown with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Flown {
    pub format_version: u32,
    pub method: String,
    /// The run's seed.
    pub seed: u64,
    pub scenario: String,
    pub env: EnvOptions,
}

/// An open journal: the episodes it held when opened, appended to as more end.
pub struct Journal {
    path: PathBuf,
    episodes: Vec<Episode>,
}

impl Journal {
    /// Opens the journal in `dir` for `flown`, with the episodes a
    /// previous flight of the same settings left; a new one (and `dir`)
    /// when there is none.
    pub fn open(dir: &Path, flown: &Flown) -> Result<Journal, FileError> {
        let path = dir.join(JOURNAL);
        std::fs::create_dir_all(dir).map_err(|e| err(dir, format!("cannot create: {e}")))?;
        let episodes = match std::fs::read_to_string(&path) {
            Ok(text) => Self::resume(&path, &text, flown)?,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Self::start(&path, flown)?,
            Err(e) => return Err(err(&path, format!("cannot read: {e}"))),
        };
        Ok(Journal { path, episodes })
    }

    /// A new journal of `flown`: its first line, no episodes.
    fn start(path: &Path, flown: &Flown) -> Result<Vec<Episode>, FileError> {
        let first = serde_json::to_string(flown).expect("plain data serialises") + "\n";
        std::fs::write(path, first).map_err(|e| err(path, format!("cannot write: {e}")))?;
        Ok(Vec::new())
    }

    /// The episodes of `text`, a journal of `flown`; a last line cut short
    /// (no newline) is cut from the file too.
    fn resume(path: &Path, text: &str, flown: &Flown) -> Result<Vec<Episode>, FileError> {
        let whole = text.rfind('\n').map_or(0, |i| i + 1);
        if whole < text.len() {
            jsonl::truncate(path, whole as u64)?;
        }
        let mut lines = text[..whole].lines().enumerate();
        let damaged = |i: usize, e: serde_json::Error| FileError {
            path: path.to_path_buf(),
            line: Some(i + 1),
            message: format!("damaged ({e})"),
        };
        let Some((i, first)) = lines.next() else { return Self::start(path, flown) };
        let was: Flown = serde_json::from_str(first).map_err(|e| damaged(i, e))?;
        if was != *flown {
            return Err(err(
                path,
                format!(
                    "holds episodes flown with other settings ({} seed {} on {}), not this flight's \
                     ({} seed {} on {}, or other env options): remove it to fly from the first episode",
                    was.method, was.seed, was.scenario, flown.method, flown.seed, flown.scenario
                ),
            ));
        }
        lines.map(|(i, l)| serde_json::from_str(l).map_err(|e| damaged(i, e))).collect()
    }

    /// The episodes flown so far, in order.
    pub fn episodes(&self) -> &[Episode] {
        &self.episodes
    }

    /// Records an episode that has ended.
    pub fn append(&mut self, e: Episode) -> Result<(), FileError> {
        jsonl::append_line(&self.path, &serde_json::to_string(&e).expect("records serialise"))?;
        self.episodes.push(e);
        Ok(())
    }

    /// Removes the journal, once the results it held are written.
    pub fn finish(self) -> Result<(), FileError> {
        std::fs::remove_file(&self.path).map_err(|e| err(&self.path, format!("cannot remove: {e}")))
    }
}
