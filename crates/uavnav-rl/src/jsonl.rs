//! JSON-lines logs: one record per line, appended as it happens and read
//! back whole, each line with the type that wrote it.

use crate::file_error::{err, FileError};
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// Appends one line (a record already encoded).
pub fn append_line(path: &Path, line: &str) -> Result<(), FileError> {
    let mut f = std::fs::OpenOptions::new().append(true).open(path).map_err(|e| err(path, e.to_string()))?;
    writeln!(f, "{line}").map_err(|e| err(path, e.to_string()))
}

/// Every record of a log; a line that is not a record is named by number.
pub fn read<R: DeserializeOwned>(path: &Path) -> Result<Vec<R>, FileError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            serde_json::from_str(l).map_err(|e| FileError {
                path: path.to_path_buf(),
                line: Some(i + 1),
                message: format!("damaged ({e})"),
            })
        })
        .collect()
}

/// Records as lines, for a log written whole.
pub fn lines<R: Serialize>(records: &[R]) -> String {
    let mut out = String::new();
    for r in records {
        out.push_str(&serde_json::to_string(r).expect("records serialise"));
        out.push('\n');
    }
    out
}

/// Cuts a log back to `bytes` (a resumed run continues from its checkpoint).
pub fn truncate(path: &Path, bytes: u64) -> Result<(), FileError> {
    let f = std::fs::OpenOptions::new().write(true).open(path).map_err(|e| err(path, e.to_string()))?;
    let have = f.metadata().map_err(|e| err(path, e.to_string()))?.len();
    if have < bytes {
        return Err(err(path, format!("log is shorter ({have} bytes) than at the checkpoint ({bytes} bytes)")));
    }
    f.set_len(bytes).map_err(|e| err(path, e.to_string()))
}

/// The size of a file, 0 when it does not exist.
pub fn size(path: &Path) -> u64 {
    std::fs::metadata(path).map(|m| m.len()).unwrap_or(0)
}
