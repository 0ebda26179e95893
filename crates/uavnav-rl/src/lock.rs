//! Advisory locks on directories (the standard library's `File::lock`,
//! `flock(2)` on Linux), so that two processes never train in one run
//! directory and nothing deletes a directory another process is using: a
//! run directory is held exclusively while a process trains in it, a study
//! directory shared by each of its running jobs and exclusively by
//! whatever would rewrite its record. The holder of an exclusive lock
//! writes `host pid` into the lock file so a refusal can name it. Locks end
//! with the process, however it ends. On network file systems `flock` may
//! be local to one machine (NFS before Linux 2.6.12, some FUSE mounts):
//! there two machines can both take the lock (docs/cluster.md).

use crate::file_error::{err, FileError};
use std::fs::{File, OpenOptions, TryLockError};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The lock file's name inside a locked directory.
pub const LOCK_FILE: &str = ".lock";

/// A held lock; released when dropped.
#[derive(Debug)]
pub struct DirLock {
    _file: File,
    path: PathBuf,
}

fn open(dir: &Path) -> Result<(File, PathBuf), FileError> {
    let path = dir.join(LOCK_FILE);
    let file = OpenOptions::new()
        .create(true)
        .truncate(false)
        .read(true)
        .write(true)
        .open(&path)
        .map_err(|e| err(&path, format!("cannot open the lock file: {e}")))?;
    Ok((file, path))
}

fn holder(path: &Path) -> String {
    match std::fs::read_to_string(path).ok().filter(|s| !s.trim().is_empty()) {
        Some(h) => format!("process {}", h.trim()),
        None => "another process".into(),
    }
}

fn refused(dir: &Path, path: &Path, e: TryLockError) -> FileError {
    match e {
        TryLockError::WouldBlock => err(
            dir,
            format!("in use by {} (it holds {}); wait for it to finish or stop it", holder(path), path.display()),
        ),
        TryLockError::Error(e) => err(path, format!("cannot lock: {e}")),
    }
}

impl DirLock {
    /// Holds `dir` (which must exist) alone, or says who holds it.
    pub fn exclusive(dir: &Path) -> Result<Self, FileError> {
        let (mut file, path) = open(dir)?;
        file.try_lock().map_err(|e| refused(dir, &path, e))?;
        let me = format!("{} on {}", std::process::id(), sysinfo::System::host_name().unwrap_or_else(|| "?".into()));
        // Who holds it, for a refusal's message; the lock does not depend on it.
        let _ = file.set_len(0).and_then(|_| file.write_all(me.as_bytes()));
        Ok(DirLock { _file: file, path })
    }

    /// Holds `dir` beside other shared holders, or says who holds it alone.
    pub fn shared(dir: &Path) -> Result<Self, FileError> {
        let (file, path) = open(dir)?;
        file.try_lock_shared().map_err(|e| refused(dir, &path, e))?;
        Ok(DirLock { _file: file, path })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}
