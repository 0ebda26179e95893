//! Checkpoints: everything a run needs to continue exactly as if it had
//! never stopped. A checkpoint is a folder `RUN/checkpoint/` with
//! - `agent.safetensors`: networks (SB3/PyTorch names), targets, Adam moments;
//! - `replay.safetensors`: the transitions, their write counts, PER priorities;
//! - `state.json`: step, RNG states, the env mid-episode, counters, log sizes
//!   (a [`TrainState`], with its format version);
//! - `COMPLETE`: written last; a manifest of every other file's CRC-32, so a
//!   file damaged on disk later is named at load instead of loading garbage.
//!
//! It is written as `checkpoint.tmp/`, then swapped in by renames, so a kill
//! at any moment leaves a complete checkpoint (the new or the previous one).

mod state;

pub use state::{Pending, TrainState, UpdateSums, FORMAT_VERSION};

use crate::agent::Agent;
use crate::config::RunConfig;
use crate::file_error::{err, FileError};
use crate::replay::{Dims, Replay};
use crate::tensor_file::{write_synced, Loaded, TensorFile};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::path::{Path, PathBuf};
use uavnav_sim::EnvSpec;

const AGENT: &str = "agent.safetensors";
const REPLAY: &str = "replay.safetensors";
const STATE: &str = "state.json";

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
pub fn verify(dir: &Path) -> Result<(), FileError> {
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
    remove(&old)?;
    if cur.exists() {
        std::fs::rename(&cur, &old)?;
    }
    std::fs::rename(&tmp, &cur)?;
    remove(&old)?;
    // Make the renames durable.
    if let Ok(d) = std::fs::File::open(run) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// Removes a checkpoint folder, its manifest first: a kill in the middle
/// leaves a folder that no longer looks complete.
fn remove(dir: &Path) -> std::io::Result<()> {
    if !dir.exists() {
        return Ok(());
    }
    match std::fs::remove_file(dir.join(MANIFEST)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(e),
        _ => {}
    }
    std::fs::remove_dir_all(dir)
}

/// The newest complete checkpoint folder of a run, if any: `checkpoint/`, or
/// after a kill between the two renames of [`commit`], the staged or the old one.
pub fn find(run: &Path) -> Option<PathBuf> {
    let (cur, tmp, old) = dirs(run);
    [cur, tmp, old].into_iter().find(|d| d.join(MANIFEST).exists())
}

/// Writes a checkpoint of a run in `run`: staged in `checkpoint.tmp/`, then
/// swapped in. Refuses to save non-finite weights (names the tensor).
pub fn save(run: &Path, agent: &mut Agent<f32>, replay: &Replay, state: &TrainState) -> Result<(), SaveError> {
    let (_, tmp, _) = dirs(run);
    let io = |p: &Path, e: std::io::Error| err(p, e.to_string());
    remove(&tmp).map_err(|e| io(&tmp, e))?;
    std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
    let mut weights = TensorFile::default();
    let mut bad = None;
    agent.visit_state(&mut |n, v| {
        if bad.is_none() && v.iter().any(|x| !x.is_finite()) {
            bad = Some(n.to_string());
        }
        weights.put::<f32>(n, vec![v.len()], v);
    });
    if let Some(name) = bad {
        return Err(SaveError::NonFinite(name));
    }
    weights.write(&tmp.join(AGENT))?;
    test_pause();
    let mut buffer = TensorFile::default();
    replay.save(&mut buffer);
    buffer.write(&tmp.join(REPLAY))?;
    test_pause();
    let path = tmp.join(STATE);
    write_synced(&path, state.to_json().as_bytes()).map_err(|e| io(&path, e))?;
    commit(run).map_err(|e| io(run, e))?;
    Ok(())
}

/// The environment variable of the test hook below.
pub const TEST_PAUSE_VAR: &str = "UAVNAV_TEST_CHECKPOINT_PAUSE_MS";

/// A test hook: with `UAVNAV_TEST_CHECKPOINT_PAUSE_MS` set, a pause between
/// the staged files of a checkpoint, so that the kill test lands kills in
/// the middle of a write by construction. Unset, nothing happens.
fn test_pause() {
    if let Some(ms) = std::env::var(TEST_PAUSE_VAR).ok().and_then(|v| v.parse::<u64>().ok()) {
        std::thread::sleep(std::time::Duration::from_millis(ms));
    }
}

#[derive(Debug, thiserror::Error)]
pub enum SaveError {
    #[error(transparent)]
    File(#[from] FileError),
    /// The name of a weight tensor that is no longer finite.
    #[error("weight tensor `{0}` is not finite")]
    NonFinite(String),
}

/// The learner of `cfg` with its weights and counters from the newest
/// complete checkpoint of `run` (verified), and that checkpoint's folder.
pub fn load_agent(run: &Path, cfg: &RunConfig, spec: &EnvSpec) -> Result<(Agent<f32>, PathBuf), FileError> {
    let ck = find(run).ok_or_else(|| err(&run.join("checkpoint"), "no complete checkpoint in this run directory"))?;
    verify(&ck)?;
    let agent = fill(cfg, spec, &Loaded::open(&ck.join(AGENT))?, Agent::visit_state)?;
    Ok((agent, ck))
}

/// Where a policy was read from (`load_policy`).
#[derive(Clone, Debug, PartialEq)]
pub enum PolicySource {
    /// The newest complete checkpoint (the learner as training left it).
    Checkpoint(PathBuf),
    /// `model.safetensors` (the final networks; published runs keep only it).
    Model(PathBuf),
}

impl std::fmt::Display for PolicySource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PolicySource::Checkpoint(p) => write!(f, "checkpoint {}", p.display()),
            PolicySource::Model(p) => write!(f, "model {}", p.display()),
        }
    }
}

/// The trained networks of `run`: from its newest complete checkpoint, or,
/// when it has none (published runs), from `model.safetensors`. Only the
/// networks are meant to be used (acting, exporting): a policy from the
/// model file has no optimizer state and cannot continue training.
pub fn load_policy(run: &Path, cfg: &RunConfig, spec: &EnvSpec) -> Result<(Agent<f32>, PolicySource), FileError> {
    if find(run).is_some() {
        let (agent, ck) = load_agent(run, cfg, spec)?;
        return Ok((agent, PolicySource::Checkpoint(ck)));
    }
    let path = run.join(crate::run_dir::MODEL);
    if !path.exists() {
        return Err(err(run, "no complete checkpoint and no model.safetensors in this run directory"));
    }
    let agent = fill(cfg, spec, &Loaded::open(&path)?, Agent::visit_model)?;
    Ok((agent, PolicySource::Model(path)))
}

/// `Agent::visit_state` or `Agent::visit_model`: which tensors a file holds.
type Visit = fn(&mut Agent<f32>, &mut dyn FnMut(&str, &mut Vec<f32>));

/// The learner of `cfg` with every tensor that `visit` names read from `file`.
fn fill(cfg: &RunConfig, spec: &EnvSpec, file: &Loaded, visit: Visit) -> Result<Agent<f32>, FileError> {
    let net = cfg.net_spec(spec).map_err(|e| err(file.path(), format!("its run's config: {e}")))?;
    let mut agent = Agent::new(cfg, &net, &mut Xoshiro256PlusPlus::seed_from_u64(0));
    let mut failure = None;
    visit(&mut agent, &mut |n, v| {
        if failure.is_none() {
            match file.get::<f32>(n, v.len()) {
                Ok(x) => *v = x,
                Err(e) => failure = Some(e),
            }
        }
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(agent),
    }
}

/// Everything a run continues from: its learner (counters set), replay and state.
pub fn load(run: &Path, cfg: &RunConfig, spec: &EnvSpec) -> Result<(Agent<f32>, Replay, TrainState), FileError> {
    let (mut agent, ck) = load_agent(run, cfg, spec)?;
    let state_path = ck.join(STATE);
    let st = TrainState::read(&state_path, agent.is_sac())?;
    agent.set_counters(&st.counters).map_err(|m| err(&state_path, format!("damaged: {m}")))?;
    let replay = Replay::load(
        &Loaded::open(&ck.join(REPLAY))?,
        cfg.train.buffer_size,
        Dims::of(spec),
        cfg.per_section(),
        (st.store_pos, st.store_len),
        st.per_max_priority,
    )?;
    Ok((agent, replay, st))
}
