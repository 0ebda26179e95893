//! What a run needs from the machine, checked before anything is allocated
//! or written and without consuming what is checked: memory for every
//! buffer its settings size — replay, networks, the update's batch, the
//! final test's recorded episodes (against what the process may still use: the
//! machine's available memory, or its cgroup's where that is lower), and
//! disk for two checkpoints (the free space is read, not written).

use crate::config::RunConfig;
use crate::file_error::{err, FileError};
use std::path::Path;
use uavnav_sim::EnvSpec;

/// About how many bytes a run holds, part by part, from its config and its
/// env's spec alone (nothing is allocated to find out). Generous: each is
/// an upper estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Footprint {
    /// The replay buffer at full capacity: observations twice (an image's
    /// frames in 8 bits, at most two a transition), actions, reward, done,
    /// write count, priority.
    pub replay: u64,
    /// Every network with its targets and Adam moments.
    pub networks: u64,
    /// One update's batch and the tapes of its passes (with an image, the
    /// encoders' im2col matrices too).
    pub batch: u64,
    /// The final test's episodes, each step recorded, in memory and as the
    /// text of `test_episodes.jsonl`.
    pub test: u64,
}

/// Bytes of one recorded step of a test episode: position, yaw, the
/// observation's risks and the action (vectors with their headers), the
/// reward terms; about as much again as JSON text.
fn recorded_step_bytes(d: u64, k: u64) -> u64 {
    2 * (24 + 8 + (24 + 4 * d) + (24 + 4 * k) + 40)
}

impl Footprint {
    pub fn of(cfg: &RunConfig, spec: &EnvSpec) -> Self {
        let (d, k) = (spec.obs_dim as u64, spec.act_dim as u64);
        let dims = crate::replay::Dims::of(spec);
        let store =
            crate::replay::Transitions::<f32>::max_bytes(cfg.train.buffer_size, dims.obs, dims.act, dims.pixels);
        // An encoder's tape per pass (at most 8 of them in an update: the
        // actor's and critics' on s and s', their targets').
        let encoder = spec.image.map_or(0, |[r, c]| {
            let input = uavnav_nn::MapShape::new(r, c, 1);
            uavnav_nn::cnn::tape_values(input, &cfg.encoder.stages()).unwrap_or(0) as u64 * 8 * 4
        });
        let h: u64 = cfg.train.hidden.iter().map(|&x| x as u64).sum::<u64>().max(1);
        let widest = cfg.train.hidden.iter().copied().max().unwrap_or(1) as u64;
        let layers = cfg.train.hidden.len() as u64 + 1;
        let steps = spec.max_steps as u64 + 1;
        Footprint {
            // The store and a priority per slot.
            replay: store.saturating_add(8 * cfg.train.buffer_size as u64),
            // Every network as wide as its widest layer, 3 actor + 4 critic copies, 3 Adam slots.
            networks: 7 * 3 * 4 * (d + k + h) * widest,
            // Per row: inputs and every layer's outputs and gradients, for
            // the actor and the twin critics and their targets (16 passes).
            batch: (cfg.train.batch_size as u64) * (16 * 4 * (d + k + layers * widest) + encoder),
            test: (cfg.eval.test_episodes as u64).saturating_mul(steps).saturating_mul(recorded_step_bytes(d, k)),
        }
    }

    /// What a checkpoint holds (in memory, and on disk).
    pub fn state(&self) -> u64 {
        self.replay.saturating_add(self.networks)
    }

    /// The most memory a run takes at once: its state, plus two more
    /// copies while a checkpoint is written (the tensors' bytes, then the
    /// serialised file) or read back (the file, then the tensors), the
    /// update's batch, and the final test's episodes.
    pub fn peak(&self) -> u64 {
        self.state().saturating_mul(3).saturating_add(self.batch).saturating_add(self.test)
    }

    /// Disk for two checkpoints (the current one and the next, staged) and
    /// the test's episodes file.
    pub fn disk(&self) -> u64 {
        self.state().saturating_mul(2).saturating_add(self.test / 2).saturating_add(1 << 20)
    }
}

/// Not enough memory for what is about to be allocated.
#[derive(Debug, thiserror::Error)]
#[error("not enough memory: {what} needs {} MiB, and {} MiB is available to this process ({from}); lower train.buffer_size or eval.test_episodes{more}", .need.div_ceil(1 << 20), .available >> 20)]
pub struct MemoryError {
    pub what: String,
    pub need: u64,
    pub available: u64,
    /// Where the available figure comes from.
    pub from: &'static str,
    pub more: &'static str,
}

/// The memory this process may still take, and where the figure comes
/// from: the machine's available memory, or the cgroup's free memory when
/// a cgroup limits the process below it (a container, a Slurm job).
pub fn available_memory() -> (u64, &'static str) {
    let mut sys = sysinfo::System::new();
    sys.refresh_memory();
    let machine = sys.available_memory();
    match sys.cgroup_limits() {
        Some(c) if c.free_memory < machine => (c.free_memory, "its cgroup's limit"),
        _ => (machine, "the machine's available memory"),
    }
}

/// Refuses `need` bytes (for `what`, `jobs` of them at once) that will not fit.
pub fn check_memory(what: &str, need: u64, jobs: usize) -> Result<(), MemoryError> {
    let (available, source) = available_memory();
    let total = need.saturating_mul(jobs as u64);
    if total > available {
        let what = if jobs > 1 { format!("{jobs} × {what} at once") } else { what.to_string() };
        let more = if jobs > 1 { ", or --jobs" } else { "" };
        return Err(MemoryError { what, need: total, available, from: source, more });
    }
    Ok(())
}

/// Whether `dir` can take `need` bytes: the file system's free space for
/// this user is read (statvfs, through `fs4`), never consumed, and only a
/// 4 KiB probe is written (and removed) so that a read-only mount fails
/// now. User quotas are not read: a quota below the free space shows only
/// when a checkpoint is written (which is atomic: the previous one stays).
pub fn check_disk(dir: &Path, need: u64) -> Result<(), FileError> {
    let probe = dir.join(".space-check");
    let written = std::fs::write(&probe, [0u8; 4096]);
    std::fs::remove_file(&probe).ok();
    written.map_err(|e| err(dir, format!("run directory is not writable: {e}")))?;
    let free = fs4::available_space(dir).map_err(|e| err(dir, format!("cannot read the free space: {e}")))?;
    if free < need {
        return Err(err(
            dir,
            format!(
                "run directory cannot take this run's checkpoints ({} MiB needed, {} MiB free): free space, or lower train.buffer_size",
                need.div_ceil(1 << 20),
                free >> 20
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What fits once does not fit twice: the jobs of a study are summed.
    #[test]
    fn memory_is_summed_over_jobs() {
        let (available, _) = available_memory();
        let need = available / 10 * 6;
        assert!(check_memory("a run", need, 1).is_ok());
        let e = check_memory("a run", need, 2).unwrap_err().to_string();
        assert!(e.starts_with("not enough memory: 2 × a run at once needs") && e.ends_with("or --jobs"), "{e}");
    }
}
