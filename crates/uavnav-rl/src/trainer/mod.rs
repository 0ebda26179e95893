//! The training loop (SB3's off-policy loop with one env), as a stack of
//! steps, each with its own state: collect a step and store it with the
//! reward weighted by the schedule in force (`collect`), the gradient steps
//! due after it (`update`), an evaluation every `eval.every` steps on fixed
//! episodes (`evaluation`), a checkpoint after each evaluation, and the
//! final test on the episodes shared by all methods.
//!
//! The ARF reward is computed when a transition is collected, with the
//! weights at that step's progress ρ (Eq. 39 at time t), and stored as such.
//! What the loop writes, and where, is `run_dir`'s; what a checkpoint
//! holds is `checkpoint`'s.

mod board;
mod collect;
mod evaluation;

use crate::agent::Agent;
use crate::checkpoint::{self, LoadError, SaveError, TrainState, UpdateSums, FORMAT_VERSION};
use crate::config::RunConfig;
use crate::envs::make_envs;
use crate::file_error::{err, FileError};
use crate::lock::DirLock;
use crate::replay::Replay;
use crate::run_dir::{RunDir, RunDirError};
use crate::schedule::arf::progress;
use crate::schedule::RewardSchedule;
use crate::tensorboard::EventFile;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use uavnav_sim::rollout::Summary;
use uavnav_sim::{Env, RewardWeights};

#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error(transparent)]
    Scenario(#[from] uavnav_sim::ScenarioError),
    #[error(transparent)]
    File(#[from] FileError),
    #[error("training diverged at step {step}: {quantity} is {value}; the last good checkpoint is kept in {dir}")]
    Diverged { step: u64, quantity: String, value: f64, dir: std::path::PathBuf },
    /// The run directory already holds a run.
    #[error("{0}")]
    Exists(String),
    #[error(transparent)]
    Memory(#[from] crate::resources::MemoryError),
}

/// This run's replay buffer and networks fit in memory, before either is allocated.
fn check_memory(cfg: &RunConfig) -> Result<(), TrainError> {
    let what = format!("this run ({} transitions of replay)", cfg.train.buffer_size);
    Ok(crate::resources::check_memory(&what, crate::resources::peak_bytes(cfg)?, 1)?)
}

impl From<RunDirError> for TrainError {
    fn from(e: RunDirError) -> Self {
        match e {
            RunDirError::File(e) => TrainError::File(e),
            RunDirError::Scenario(e) => TrainError::Scenario(e),
            RunDirError::Exists(m) => TrainError::Exists(m),
        }
    }
}

impl From<LoadError> for TrainError {
    fn from(e: LoadError) -> Self {
        match e {
            LoadError::File(e) => TrainError::File(e),
            LoadError::Scenario(e) => TrainError::Scenario(e),
        }
    }
}

/// Where progress goes (the CLI draws a bar; tests stay quiet).
pub trait Progress {
    fn step(&mut self, _step: u64, _total: u64) {}
    fn eval(&mut self, _step: u64, _s: &Summary) {}
}

pub struct Quiet;
impl Progress for Quiet {}

pub enum RunOutcome {
    Finished(Summary),
    Interrupted { step: u64 },
}

pub struct Trainer {
    cfg: RunConfig,
    dir: RunDir,
    env: Box<dyn Env>,
    eval_env: Box<dyn Env>,
    agent: Agent<f32>,
    replay: Replay,
    schedule: RewardSchedule,
    st: TrainState,
    /// This session's TensorBoard file (`tb/`).
    tb: EventFile,
    /// When this process took over the run (wall time adds up across resumes).
    started: Instant,
    /// The run directory, held alone while this trainer lives.
    _lock: DirLock,
}

/// Distinct, reproducible streams from one run seed (SplitMix64's finaliser
/// over the seed and a salt per stream).
fn stream(seed: u64, salt: u64) -> u64 {
    let mut z = seed ^ salt.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Trainer {
    /// A new run of `cfg` in `dir`: refuses to replace a run there unless
    /// `force`, checks the disk, writes the config, and starts at step 0.
    pub fn create(cfg: RunConfig, dir: &Path, force: bool) -> Result<Self, TrainError> {
        check_memory(&cfg)?;
        let (run, lock) = RunDir::create(dir, force, &cfg)?;
        Self::start(cfg, run, lock)
    }

    /// Step 0 of a run whose directory holds its config.
    fn start(cfg: RunConfig, dir: RunDir, lock: DirLock) -> Result<Self, TrainError> {
        let (mut env, eval_env) = env_pair(&cfg)?;
        let (d, k) = (env.spec().obs_dim, env.spec().act_dim);
        let agent = Agent::new(&cfg, d, k, &mut Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 1)));
        let replay = Replay::new(cfg.train.buffer_size, d, k, cfg.per_section());
        let obs = env.reset(Some(stream(cfg.seed, 2))).to_vec();
        let st = TrainState {
            format_version: FORMAT_VERSION,
            step: 0,
            policy_rng: Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 3)),
            replay_rng: Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 4)),
            env: env.snapshot(),
            obs,
            ep_return: 0.0,
            ep_reference: 0.0,
            ep_len: 0,
            episodes: 0,
            acc: UpdateSums::default(),
            counters: agent.counters(),
            per_max_priority: None,
            store_pos: 0,
            store_len: 0,
            log_bytes: [0, 0],
            wall_seconds: 0.0,
            steps_at_last_eval: 0,
            wall_at_last_eval: 0.0,
        };
        dir.empty_logs()?;
        dir.record_session(0)?;
        let tb_dir = dir.file(TB_DIR);
        if tb_dir.exists() {
            std::fs::remove_dir_all(&tb_dir).map_err(|e| err(&tb_dir, format!("cannot remove: {e}")))?;
        }
        let tb = EventFile::create(&tb_dir, 0)?;
        let schedule = cfg.schedule();
        Ok(Trainer { cfg, dir, env, eval_env, agent, replay, schedule, st, tb, started: Instant::now(), _lock: lock })
    }

    /// Re-opens a run from its newest complete checkpoint.
    ///
    /// A run killed before its first checkpoint kept nothing but its config;
    /// it starts again from step 0, which gives the same run (all of it is a
    /// function of the config and the seed).
    pub fn resume(path: &Path) -> Result<Self, TrainError> {
        let dir = RunDir::new(path);
        let cfg = dir.read_config()?;
        let lock = DirLock::exclusive(path)?;
        check_memory(&cfg)?;
        if checkpoint::find(path).is_none() {
            return Self::start(cfg, dir, lock);
        }
        let (agent, replay, st) = checkpoint::load(path, &cfg)?;
        let (mut env, eval_env) = env_pair(&cfg)?;
        let state_file = || checkpoint::find(path).unwrap_or_default().join("state.json");
        if st.obs.len() != env.spec().obs_dim {
            return Err(err(&state_file(), format!("damaged: observation of {} values", st.obs.len())).into());
        }
        env.restore(&st.env).map_err(|e| err(&state_file(), format!("env state: {e}")))?;
        // The logs continue from exactly where the checkpoint left them.
        dir.truncate_logs(st.log_bytes)?;
        dir.record_session(st.step)?;
        // A new TensorBoard file, whose restart marker retracts what the
        // earlier ones logged past the checkpoint (from its next step on).
        let tb = EventFile::create(&dir.file(TB_DIR), st.step + 1)?;
        let schedule = cfg.schedule();
        Ok(Trainer { cfg, dir, env, eval_env, agent, replay, schedule, st, tb, started: Instant::now(), _lock: lock })
    }

    pub fn config(&self) -> &RunConfig {
        &self.cfg
    }
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }
    /// The scenario's own name (`simple-avoid`, `nh-center`, `pendulum`, ...).
    pub fn scenario_name(&self) -> &str {
        &self.env.spec().name
    }
    pub fn step(&self) -> u64 {
        self.st.step
    }
    pub fn agent_mut(&mut self) -> &mut Agent<f32> {
        &mut self.agent
    }

    /// Weights λ in force at the current step.
    pub fn weights(&self) -> RewardWeights {
        self.schedule.weights(progress(self.st.step, self.cfg.train.steps))
    }

    /// Trains to the end (or until `stop` is set), with evaluations and
    /// checkpoints, then runs the final test.
    pub fn run(&mut self, stop: &AtomicBool, progress_cb: &mut dyn Progress) -> Result<RunOutcome, TrainError> {
        let total = self.cfg.train.steps;
        while self.st.step < total {
            if stop.load(Ordering::Relaxed) {
                self.save_checkpoint()?;
                return Ok(RunOutcome::Interrupted { step: self.st.step });
            }
            self.collect_and_train()?;
            if self.st.step.is_multiple_of(1000) {
                progress_cb.step(self.st.step, total);
            }
            if self.st.step.is_multiple_of(self.cfg.eval.every) || self.st.step == total {
                self.evaluate_and_log(progress_cb)?;
                self.save_checkpoint()?;
            }
        }
        Ok(RunOutcome::Finished(self.final_test()?))
    }

    /// One env step and the gradient steps due after it, both at the
    /// progress ρ of the step's start.
    pub fn collect_and_train(&mut self) -> Result<(), TrainError> {
        let rho = progress(self.st.step, self.cfg.train.steps);
        self.collect(rho)?;
        let t = &self.cfg.train;
        if self.st.step > t.learning_starts && self.st.step.is_multiple_of(t.train_freq) {
            for i in 0..t.gradient_steps {
                let stats = self.update(rho)?;
                if i == 0 && self.st.step.is_multiple_of(board::LOSS_EVERY) {
                    self.tb.scalars(self.st.step, &board::update(&stats))?;
                }
            }
        }
        Ok(())
    }

    /// Writes `checkpoint/` atomically. Refuses to save non-finite weights.
    pub fn save_checkpoint(&mut self) -> Result<(), TrainError> {
        self.st.env = self.env.snapshot();
        self.st.counters = self.agent.counters();
        self.st.per_max_priority = self.replay.max_priority();
        (self.st.store_pos, self.st.store_len) = self.replay.cursor();
        self.st.log_bytes = self.dir.log_sizes();
        let mut st = self.st.clone();
        st.wall_seconds += self.started.elapsed().as_secs_f64();
        checkpoint::save(self.dir.path(), &mut self.agent, &self.replay, &st).map_err(|e| match e {
            SaveError::File(e) => e.into(),
            SaveError::NonFinite(name) => self.diverged(format!("weight tensor `{name}`"), f64::NAN),
        })
    }

    /// The error that stops a run whose numbers are no longer finite.
    fn diverged(&self, quantity: String, value: f64) -> TrainError {
        TrainError::Diverged { step: self.st.step, quantity, value, dir: self.dir.file("checkpoint") }
    }

    /// Wall seconds over every session of the run.
    fn wall(&self) -> f64 {
        self.st.wall_seconds + self.started.elapsed().as_secs_f64()
    }

    /// Whether the run in `dir` finished.
    pub fn is_finished(dir: &Path) -> bool {
        RunDir::new(dir).is_finished()
    }
}

type BoxedEnv = Box<dyn Env>;

/// The run's TensorBoard folder: `tensorboard --logdir` on a run or a study
/// shows each run's `tb/` as one run.
pub const TB_DIR: &str = "tb";

/// The training env and the evaluation env of a run.
fn env_pair(cfg: &RunConfig) -> Result<(BoxedEnv, BoxedEnv), TrainError> {
    let mut envs = make_envs(&cfg.scenario, &cfg.env, 2)?;
    match (envs.pop(), envs.pop()) {
        (Some(eval), Some(train)) => Ok((train, eval)),
        _ => unreachable!("make_envs builds as many envs as asked"),
    }
}

/// A run's config and learner as of its newest complete checkpoint, for
/// evaluation.
pub fn load_agent(dir: &Path) -> Result<(RunConfig, Agent<f32>), TrainError> {
    let cfg = RunDir::new(dir).read_config()?;
    let (agent, _) = checkpoint::load_agent(dir, &cfg)?;
    Ok((cfg, agent))
}

/// A run's config and trained networks, for acting and exporting: from its
/// newest complete checkpoint, or from `model.safetensors` where the run
/// keeps no checkpoint (published runs); the source says which.
pub fn load_policy(dir: &Path) -> Result<(RunConfig, Agent<f32>, checkpoint::PolicySource), TrainError> {
    let cfg = RunDir::new(dir).read_config()?;
    let (agent, source) = checkpoint::load_policy(dir, &cfg)?;
    Ok((cfg, agent, source))
}
