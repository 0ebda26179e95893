//! Checkpoints: everything a run needs to continue exactly as if it had
//! never stopped. A checkpoint is a folder `RUN/checkpoint/` with
//! - `agent.safetensors`: networks (SB3/PyTorch names), targets, Adam moments;
//! - `replay.safetensors`: the transitions, their write counts, PER priorities;
//! - `state.json`: step, RNG states, the env mid-episode, counters, log sizes;
//! - `COMPLETE`: written last; a manifest of every other file's CRC-32, so a
//!   file damaged on disk later is named at load instead of loading garbage.
//!
//! It is written as `checkpoint.tmp/`, then swapped in by renames, so a kill
//! at any moment leaves a complete checkpoint (the new or the previous one).

use crate::nn::Scalar;
use safetensors::{Dtype, SafeTensors};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
#[error("checkpoint {path}: {message}")]
pub struct CheckpointError {
    pub path: PathBuf,
    pub message: String,
}

pub fn err(path: &Path, message: impl Into<String>) -> CheckpointError {
    CheckpointError { path: path.to_path_buf(), message: message.into() }
}

/// Named tensors of one dtype family, ready to be written.
#[derive(Default)]
pub struct TensorFile {
    entries: BTreeMap<String, (Dtype, Vec<usize>, Vec<u8>)>,
}

impl TensorFile {
    pub fn put<T: Scalar>(&mut self, name: &str, shape: Vec<usize>, v: &[T]) {
        self.entries.insert(name.to_string(), (T::DTYPE, shape, T::to_le_bytes_vec(v)));
    }
    pub fn put_u64(&mut self, name: &str, v: &[u64]) {
        self.entries
            .insert(name.to_string(), (Dtype::U64, vec![v.len()], v.iter().flat_map(|x| x.to_le_bytes()).collect()));
    }
    pub fn put_f64(&mut self, name: &str, v: &[f64]) {
        self.put::<f64>(name, vec![v.len()], v);
    }

    pub fn write(&self, path: &Path) -> Result<(), CheckpointError> {
        let views: Vec<(String, safetensors::tensor::TensorView)> = self
            .entries
            .iter()
            .map(|(n, (d, s, b))| {
                Ok((
                    n.clone(),
                    safetensors::tensor::TensorView::new(*d, s.clone(), b).map_err(|e| err(path, e.to_string()))?,
                ))
            })
            .collect::<Result<_, CheckpointError>>()?;
        let bytes = safetensors::serialize(views, None).map_err(|e| err(path, e.to_string()))?;
        write_synced(path, &bytes).map_err(|e| err(path, format!("cannot write: {e}")))
    }
}

/// A safetensors file read back, with checks that name the file.
pub struct Loaded {
    path: PathBuf,
    bytes: Vec<u8>,
}

impl Loaded {
    pub fn open(path: &Path) -> Result<Self, CheckpointError> {
        let bytes = std::fs::read(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        SafeTensors::deserialize(&bytes).map_err(|e| err(path, format!("not a valid safetensors file ({e})")))?;
        Ok(Loaded { path: path.to_path_buf(), bytes })
    }

    fn view(&self, name: &str, dtype: Dtype, len: usize) -> Result<Vec<u8>, CheckpointError> {
        let st = SafeTensors::deserialize(&self.bytes).map_err(|e| err(&self.path, e.to_string()))?;
        let t = st.tensor(name).map_err(|_| err(&self.path, format!("tensor `{name}` is missing")))?;
        if t.dtype() != dtype {
            return Err(err(&self.path, format!("tensor `{name}` is {:?}, expected {dtype:?}", t.dtype())));
        }
        let n: usize = t.shape().iter().product();
        if n != len {
            return Err(err(&self.path, format!("tensor `{name}` has {n} values, expected {len}")));
        }
        Ok(t.data().to_vec())
    }

    pub fn get<T: Scalar>(&self, name: &str, len: usize) -> Result<Vec<T>, CheckpointError> {
        let v = T::from_le_bytes_slice(&self.view(name, T::DTYPE, len)?);
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(err(&self.path, format!("tensor `{name}` holds a non-finite value at index {i}")));
        }
        Ok(v)
    }

    pub fn get_u64(&self, name: &str, len: usize) -> Result<Vec<u64>, CheckpointError> {
        Ok(self
            .view(name, Dtype::U64, len)?
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }
}

pub fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// The folder names of a run's checkpoint and its staging copies.
pub fn dirs(run: &Path) -> (PathBuf, PathBuf, PathBuf) {
    (run.join("checkpoint"), run.join("checkpoint.tmp"), run.join("checkpoint.old"))
}

const MANIFEST: &str = "COMPLETE";

/// One `crc32 NAME` line per file of a staged checkpoint folder.
fn manifest(dir: &Path) -> std::io::Result<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)?
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<Result<_, _>>()?;
    names.sort();
    let mut out = String::new();
    for n in names.iter().filter(|n| *n != MANIFEST) {
        out.push_str(&format!("{:08x} {n}\n", crc32fast::hash(&std::fs::read(dir.join(n))?)));
    }
    Ok(out)
}

/// Checks every file of a complete checkpoint folder against its manifest.
pub fn verify(dir: &Path) -> Result<(), CheckpointError> {
    let path = dir.join(MANIFEST);
    let text = std::fs::read_to_string(&path).map_err(|e| err(&path, format!("cannot read: {e}")))?;
    for line in text.lines() {
        let Some((crc, name)) = line.split_once(' ') else {
            return Err(err(&path, format!("damaged manifest line `{line}`")));
        };
        let file = dir.join(name);
        let bytes = std::fs::read(&file).map_err(|e| err(&file, format!("cannot read: {e}")))?;
        if format!("{:08x}", crc32fast::hash(&bytes)) != crc {
            return Err(err(&file, "damaged: its contents do not match the checksum written with it"));
        }
    }
    Ok(())
}

/// Swaps a fully written `checkpoint.tmp/` in as `checkpoint/`.
pub fn commit(run: &Path) -> std::io::Result<()> {
    let (cur, tmp, old) = dirs(run);
    write_synced(&tmp.join(MANIFEST), manifest(&tmp)?.as_bytes())?;
    if old.exists() {
        std::fs::remove_dir_all(&old)?;
    }
    if cur.exists() {
        std::fs::rename(&cur, &old)?;
    }
    std::fs::rename(&tmp, &cur)?;
    if old.exists() {
        std::fs::remove_dir_all(&old)?;
    }
    // Make the renames durable.
    if let Ok(d) = std::fs::File::open(run) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// The newest complete checkpoint folder of a run, if any: `checkpoint/`, or
/// after a kill between the two renames of [`commit`], the staged or the old one.
pub fn find(run: &Path) -> Option<PathBuf> {
    let (cur, tmp, old) = dirs(run);
    [cur, tmp, old].into_iter().find(|d| d.join(MANIFEST).exists())
}
