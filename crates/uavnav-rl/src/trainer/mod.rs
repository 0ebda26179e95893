//! The training loop (SB3's off-policy loop with one env), as a stack of
//! steps, each with its own state: collect a step and store it with the
//! reward weighted by the schedule in force (`collect`), the gradient steps
//! due after it (`update`), an evaluation every `eval.every` steps on fixed
//! episodes (`evaluation`), a checkpoint after each evaluation, and the
//! final test on the episodes shared by all methods.
//!
//! A stop request is honoured between any two units of work — env steps,
//! gradient steps, evaluation episodes — with a checkpoint that records
//! what of the current step was still due (`checkpoint::Pending`), so the
//! resumed run does exactly that and goes on as if never stopped.
//!
//! The trainer is handed its envs' factory (`uavnav_sim::EnvFactory`): it
//! knows the `Env` interface and nothing of our simulator or AirSim.
//!
//! The ARF reward is computed when a transition is collected, with the
//! weights at that step's progress ρ (Eq. 39 at time t), and stored as such.
//! What the loop writes, and where, is `run_dir`'s; what a checkpoint
//! holds is `checkpoint`'s.
//!
//! This file is the loop itself, read top to bottom as CleanRL's are (its
//! steps live beside it: `collect`, `evaluation`, `board`); at about 400
//! lines, splitting the loop further would hide its order.

mod board;
mod collect;
mod evaluation;

use crate::agent::Agent;
use crate::checkpoint::{self, Pending, SaveError, TrainState, UpdateSums, FORMAT_VERSION};
use crate::config::{ResolvedRun, RunConfig};
use crate::file_error::{err, FileError};
use crate::lock::DirLock;
use crate::replay::{Dims, Replay};
use crate::resources::Footprint;
use crate::run_dir::{RunDir, RunDirError};
use crate::schedule::arf::progress;
use crate::schedule::RewardSchedule;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::path::Path;
use std::time::Instant;
use uavnav_sim::rollout::Summary;
use uavnav_sim::{Env, EnvFactory, RewardWeights, Scenario, Stop};
use uavnav_tensorboard::EventFile;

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
    #[error(transparent)]
    Config(#[from] crate::config::ConfigError),
}

/// This run's buffers fit in memory, before any is allocated.
fn check_memory(cfg: &RunConfig, footprint: &Footprint) -> Result<(), TrainError> {
    let what = format!(
        "this run ({} transitions of replay, {} recorded test episodes)",
        cfg.train.buffer_size, cfg.eval.test_episodes
    );
    Ok(crate::resources::check_memory(&what, footprint.peak(), 1)?)
}

impl From<uavnav_tensorboard::EventError> for TrainError {
    fn from(e: uavnav_tensorboard::EventError) -> Self {
        TrainError::File(e.into())
    }
}

impl From<RunDirError> for TrainError {
    fn from(e: RunDirError) -> Self {
        match e {
            RunDirError::File(e) => TrainError::File(e),
            RunDirError::Exists(m) => TrainError::Exists(m),
        }
    }
}

/// Where progress goes (the CLI draws a bar; tests stay quiet).
pub trait Progress {
    /// Once, as `run` starts: the run, its scenario's name and the step it
    /// starts from (0, or a resumed run's checkpoint).
    fn begin(&mut self, _run: &RunConfig, _scenario: &str, _step: u64) {}
    fn step(&mut self, _step: u64, _total: u64) {}
    /// An evaluation of `episodes` episodes starts at `step` (the final
    /// test when `test`).
    fn evaluating(&mut self, _step: u64, _episodes: usize, _test: bool) {}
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
    scenario: Scenario,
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
    /// A new run in `dir`: its envs built (a scenario that cannot be flown
    /// fails before anything is written), a run there refused unless
    /// `force`, memory and disk checked, the config written, step 0.
    pub fn create(run: ResolvedRun, dir: &Path, force: bool, envs: &dyn EnvFactory) -> Result<Self, TrainError> {
        let (cfg, scenario) = run.into_parts();
        let footprint = Footprint::of(&cfg, scenario.spec());
        check_memory(&cfg, &footprint)?;
        let pair = env_pair(&scenario, envs)?;
        let (run, lock) = RunDir::create(dir, force, &cfg, footprint.disk())?;
        Self::start(cfg, scenario, pair, run, lock)
    }

    /// Step 0 of a run whose directory holds its config.
    fn start(
        cfg: RunConfig,
        scenario: Scenario,
        envs: EnvPair,
        dir: RunDir,
        lock: DirLock,
    ) -> Result<Self, TrainError> {
        let (mut env, eval_env) = envs;
        let net = cfg.net_spec(scenario.spec())?;
        let agent = Agent::new(&cfg, &net, &mut Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 1)));
        let replay = Replay::new(cfg.train.buffer_size, Dims::of(scenario.spec()), cfg.per_section());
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
            pending: Pending::Nothing,
        };
        dir.empty_logs()?;
        dir.record_session(0)?;
        let tb_dir = dir.file(TB_DIR);
        if tb_dir.exists() {
            std::fs::remove_dir_all(&tb_dir).map_err(|e| err(&tb_dir, format!("cannot remove: {e}")))?;
        }
        let tb = EventFile::create(&tb_dir, 0)?;
        let schedule = cfg.schedule();
        let started = Instant::now();
        Ok(Trainer { cfg, scenario, dir, env, eval_env, agent, replay, schedule, st, tb, started, _lock: lock })
    }

    /// Re-opens a run from its newest complete checkpoint.
    ///
    /// A run killed before its first checkpoint kept nothing but its config;
    /// it starts again from step 0, which gives the same run (all of it is a
    /// function of the config and the seed).
    pub fn resume(path: &Path, envs: &dyn EnvFactory) -> Result<Self, TrainError> {
        let dir = RunDir::new(path);
        let (cfg, scenario) = ResolvedRun::new(dir.read_config()?)
            .map_err(|e| err(&dir.file(crate::run_dir::CONFIG), e.to_string()))?
            .into_parts();
        let lock = DirLock::exclusive(path)?;
        check_memory(&cfg, &Footprint::of(&cfg, scenario.spec()))?;
        let pair = env_pair(&scenario, envs)?;
        if checkpoint::find(path).is_none() {
            return Self::start(cfg, scenario, pair, dir, lock);
        }
        let (agent, replay, st) = checkpoint::load(path, &cfg, scenario.spec())?;
        let (mut env, eval_env) = pair;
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
        let started = Instant::now();
        Ok(Trainer { cfg, scenario, dir, env, eval_env, agent, replay, schedule, st, tb, started, _lock: lock })
    }

    pub fn config(&self) -> &RunConfig {
        &self.cfg
    }
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }
    /// The scenario's own name (`simple-avoid`, `nh-center`, `pendulum`, ...).
    pub fn scenario_name(&self) -> &str {
        &self.scenario.spec().name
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

    /// Trains to the end, with evaluations and checkpoints, then runs the
    /// final test; or, when `stop` is requested, checkpoints at the next
    /// unit of work and returns `Interrupted`.
    pub fn run(&mut self, stop: &Stop, progress_cb: &mut dyn Progress) -> Result<RunOutcome, TrainError> {
        let total = self.cfg.train.steps;
        progress_cb.begin(&self.cfg, &self.scenario.spec().name, self.st.step);
        loop {
            match self.st.pending {
                Pending::Nothing if self.st.step >= total => break,
                Pending::Nothing => {
                    if stop.requested() {
                        return self.interrupted();
                    }
                    self.collect(progress(self.st.step, total))?;
                    self.st.pending =
                        if self.updates_due() { Pending::Updates { done: 0 } } else { self.after_updates() };
                    if self.st.step.is_multiple_of(1000) {
                        progress_cb.step(self.st.step, total);
                    }
                }
                Pending::Updates { done } => {
                    for i in done..self.cfg.train.gradient_steps {
                        if stop.requested() {
                            self.st.pending = Pending::Updates { done: i };
                            return self.interrupted();
                        }
                        self.gradient_step(i)?;
                    }
                    self.st.pending = self.after_updates();
                }
                Pending::Evaluation => {
                    if !self.evaluate_and_log(stop, progress_cb)? {
                        return self.interrupted();
                    }
                    self.st.pending = Pending::Nothing;
                    self.save_checkpoint()?;
                }
            }
        }
        progress_cb.evaluating(self.st.step, self.cfg.eval.test_episodes, true);
        match self.final_test(stop)? {
            Some(summary) => Ok(RunOutcome::Finished(summary)),
            None => self.interrupted(),
        }
    }

    /// A checkpoint of where the loop is, then `Interrupted`.
    fn interrupted(&mut self) -> Result<RunOutcome, TrainError> {
        self.save_checkpoint()?;
        Ok(RunOutcome::Interrupted { step: self.st.step })
    }

    /// Whether the step just collected is followed by gradient steps.
    fn updates_due(&self) -> bool {
        let t = &self.cfg.train;
        self.st.step > t.learning_starts && self.st.step.is_multiple_of(t.train_freq)
    }

    /// What follows a step's gradient steps: its evaluation, if one is due.
    fn after_updates(&self) -> Pending {
        let (step, total) = (self.st.step, self.cfg.train.steps);
        if step.is_multiple_of(self.cfg.eval.every) || step == total {
            Pending::Evaluation
        } else {
            Pending::Nothing
        }
    }

    /// Gradient step `i` of the step just collected, at the progress ρ of
    /// that step's start (as its transition was collected).
    fn gradient_step(&mut self, i: usize) -> Result<(), TrainError> {
        let rho = progress(self.st.step - 1, self.cfg.train.steps);
        let stats = self.update(rho)?;
        if i == 0 && self.st.step.is_multiple_of(board::LOSS_EVERY) {
            self.tb.scalars(self.st.step, &board::update(&stats))?;
        }
        Ok(())
    }

    /// One env step and all the gradient steps due after it, both at the
    /// progress ρ of the step's start, with no stop check (benchmarks).
    pub fn collect_and_train(&mut self) -> Result<(), TrainError> {
        self.collect(progress(self.st.step, self.cfg.train.steps))?;
        if self.updates_due() {
            for i in 0..self.cfg.train.gradient_steps {
                self.gradient_step(i)?;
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

/// A run's training env and its evaluation env.
type EnvPair = (Box<dyn Env>, Box<dyn Env>);

/// The run's TensorBoard folder: `tensorboard --logdir` on a run or a study
/// shows each run's `tb/` as one run.
pub const TB_DIR: &str = "tb";

/// The training env and the evaluation env of a run.
fn env_pair(scenario: &Scenario, envs: &dyn EnvFactory) -> Result<EnvPair, TrainError> {
    let mut made = envs.make(scenario, 2)?;
    match (made.pop(), made.pop()) {
        (Some(eval), Some(train)) => Ok((train, eval)),
        _ => unreachable!("an env factory builds as many envs as asked"),
    }
}

/// A run's config with its scenario resolved, as its `config.toml` has it.
pub fn read_run(dir: &Path) -> Result<ResolvedRun, TrainError> {
    let run = RunDir::new(dir);
    let cfg = run.read_config()?;
    Ok(ResolvedRun::new(cfg).map_err(|e| err(&run.file(crate::run_dir::CONFIG), e.to_string()))?)
}

/// A run's config and learner as of its newest complete checkpoint, for
/// evaluation.
pub fn load_agent(dir: &Path) -> Result<(ResolvedRun, Agent<f32>), TrainError> {
    let run = read_run(dir)?;
    let (agent, _) = checkpoint::load_agent(dir, run.config(), run.scenario().spec())?;
    Ok((run, agent))
}

/// A run's config and trained networks, for acting and exporting: from its
/// newest complete checkpoint, or from `model.safetensors` where the run
/// keeps no checkpoint (published runs); the source says which.
pub fn load_policy(dir: &Path) -> Result<(ResolvedRun, Agent<f32>, checkpoint::PolicySource), TrainError> {
    let run = read_run(dir)?;
    let (agent, source) = checkpoint::load_policy(dir, run.config(), run.scenario().spec())?;
    Ok((run, agent, source))
}
