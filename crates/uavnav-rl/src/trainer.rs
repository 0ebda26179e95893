//! The training loop (SB3's off-policy loop with one env): collect a step,
//! store it with the reward weighted by the schedule in force, train every
//! `train_freq` steps once `learning_starts` have been collected, evaluate
//! every `eval_every` steps on fixed episodes, checkpoint, and finish with the
//! test set shared by all methods.
//!
//! The ARF reward is computed when a transition is collected, with the
//! weights at that step's progress ρ (Eq. 39 at time t), and stored as such.
//!
//! A run directory holds `config.toml`, `episodes.jsonl` (every training
//! episode), `evals.jsonl` (every evaluation, with λ, α, losses, speed, and
//! the mean DPCA gate), `checkpoint/`, and at the end `test.json`,
//! `test_episodes.jsonl` (with trajectories) and `model.safetensors`.

use crate::agent::{random_action, Agent};
use crate::checkpoint::{self, err, CheckpointError, Loaded, TensorFile};
use crate::evaluate::Greedy;
use crate::method::{ReplayKind, RunConfig};
use crate::replay::{Batch, Per, Transitions};
use crate::schedule::arf::progress;
use crate::schedule::RewardSchedule;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use uavnav_sim::env::{make_envs, Env};
use uavnav_sim::rollout::{self, Episode, Policy, Summary, EVAL_SEED_BASE, TEST_SEED_BASE};
use uavnav_sim::scene::file::write_atomic;
use uavnav_sim::RewardWeights;

#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error(transparent)]
    Scenario(#[from] uavnav_sim::ScenarioError),
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    #[error("{path}: {message}")]
    Io { path: PathBuf, message: String },
    #[error("training diverged at step {step}: {quantity} is {value}; the last good checkpoint is kept in {dir}")]
    Diverged { step: u64, quantity: String, value: f64, dir: PathBuf },
    #[error("{0}")]
    Config(String),
}

fn io(path: &Path, e: impl std::fmt::Display) -> TrainError {
    TrainError::Io { path: path.to_path_buf(), message: e.to_string() }
}

/// Running sums of the update statistics between two evaluations.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Acc {
    updates: u64,
    critic_loss: f64,
    actor_updates: u64,
    actor_loss: f64,
    alpha: f64,
}

/// Everything besides tensors that a checkpoint must hold.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    step: u64,
    policy_rng: Xoshiro256PlusPlus,
    replay_rng: Xoshiro256PlusPlus,
    env: serde_json::Value,
    obs: Vec<f32>,
    ep_return: f64,
    ep_reference: f64,
    ep_len: usize,
    episodes: u64,
    acc: Acc,
    counters: Vec<u64>,
    per_max_priority: Option<f64>,
    store_pos: usize,
    store_len: usize,
    /// Sizes of the logs when the checkpoint was taken (resume truncates to them).
    log_bytes: [u64; 2],
    wall_seconds: f64,
    steps_at_last_eval: u64,
    wall_at_last_eval: f64,
}

/// Where progress goes (the CLI draws a bar; tests stay quiet).
pub trait Progress {
    fn step(&mut self, _step: u64, _total: u64) {}
    fn eval(&mut self, _step: u64, _s: &Summary) {}
}

pub struct Quiet;
impl Progress for Quiet {}

/// Episodes of an evaluation and the mean DPCA gate over its actions.
pub type Evaluated = (Vec<Episode>, Option<Vec<f64>>);

pub enum RunOutcome {
    Finished(Summary),
    Interrupted { step: u64 },
}

pub struct Trainer {
    pub cfg: RunConfig,
    /// The scenario's own name (`simple-avoid`, `nh-center`, `pendulum`, ...).
    pub scenario_name: String,
    pub dir: PathBuf,
    env: Box<dyn Env>,
    eval_env: Box<dyn Env>,
    pub agent: Agent<f32>,
    store: Transitions<f32>,
    per: Option<Per>,
    schedule: RewardSchedule,
    st: State,
    started: Instant,
}

/// Distinct, reproducible streams from one run seed.
fn stream(seed: u64, salt: u64) -> u64 {
    let mut z = seed ^ salt.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

pub const EPISODES_LOG: &str = "episodes.jsonl";
pub const EVALS_LOG: &str = "evals.jsonl";

impl Trainer {
    /// A fresh run in `dir` (which must exist and be empty of a previous run).
    pub fn new(cfg: RunConfig, dir: &Path) -> Result<Self, TrainError> {
        let (mut env, eval_env) = env_pair(&cfg.scenario)?;
        let scenario_name = env.spec().name.clone();
        let (d, k) = (env.spec().obs_dim, env.spec().act_dim);
        let mut init_rng = Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 1));
        let agent = Agent::new(&cfg, d, k, &mut init_rng);
        let store = Transitions::new(cfg.train.buffer_size, d, k);
        let per = (cfg.replay == ReplayKind::Per)
            .then(|| Per::new(cfg.train.buffer_size, cfg.train.per_kappa, cfg.train.per_epsilon));
        let obs = env.reset(Some(stream(cfg.seed, 2))).to_vec();
        let st = State {
            step: 0,
            policy_rng: Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 3)),
            replay_rng: Xoshiro256PlusPlus::seed_from_u64(stream(cfg.seed, 4)),
            env: env.snapshot(),
            obs,
            ep_return: 0.0,
            ep_reference: 0.0,
            ep_len: 0,
            episodes: 0,
            acc: Acc::default(),
            counters: agent.counters(),
            per_max_priority: None,
            store_pos: 0,
            store_len: 0,
            log_bytes: [0, 0],
            wall_seconds: 0.0,
            steps_at_last_eval: 0,
            wall_at_last_eval: 0.0,
        };
        let schedule = cfg.schedule();
        let t = Trainer {
            cfg,
            scenario_name,
            dir: dir.to_path_buf(),
            env,
            eval_env,
            agent,
            store,
            per,
            schedule,
            st,
            started: Instant::now(),
        };
        for log in [EPISODES_LOG, EVALS_LOG] {
            std::fs::write(dir.join(log), b"").map_err(|e| io(&dir.join(log), e))?;
        }
        // Written whole or not at all: a kill leaves no half config.
        let path = dir.join("config.toml");
        write_atomic(&path, t.cfg.to_toml().as_bytes()).map_err(|e| io(&path, e))?;
        Ok(t)
    }

    pub fn step(&self) -> u64 {
        self.st.step
    }

    /// Weights λ in force at the current step.
    pub fn weights(&self) -> RewardWeights {
        self.schedule.weights(progress(self.st.step, self.cfg.train.steps))
    }

    /// One env step, its storage, and the gradient steps due after it.
    pub fn collect_and_train(&mut self) -> Result<(), TrainError> {
        let t = &self.cfg.train;
        let (learning_starts, train_freq, gradient_steps) = (t.learning_starts, t.train_freq, t.gradient_steps);
        let rho = progress(self.st.step, t.steps);
        let k = self.agent.act_dim();
        let action: Vec<f32> = if self.st.step < learning_starts {
            random_action(k, &mut self.st.policy_rng)
        } else {
            self.agent.explore(&self.st.obs, t.action_noise, &mut self.st.policy_rng)
        };
        let s = match self.env.step(&action) {
            Ok(s) => s,
            Err(e) => {
                return Err(TrainError::Diverged {
                    step: self.st.step,
                    quantity: format!("the action ({e})"),
                    value: f64::NAN,
                    dir: self.dir.join("checkpoint"),
                })
            }
        };
        let r = s.terms.total(&self.schedule.weights(rho));
        let slot = self.store.push(&self.st.obs, &action, r as f32, self.env.observation(), s.terminated);
        if let Some(p) = self.per.as_mut() {
            p.on_push(slot);
        }
        self.st.ep_return += r;
        self.st.ep_reference += s.terms.total(&RewardWeights::REFERENCE);
        self.st.ep_len += 1;
        self.st.step += 1;
        if s.terminated || s.truncated {
            self.log_episode(s.outcome.as_str())?;
            self.st.obs.clear();
            self.st.obs.extend_from_slice(self.env.reset(None));
        } else {
            self.st.obs.clear();
            self.st.obs.extend_from_slice(self.env.observation());
        }
        if self.st.step > learning_starts && self.st.step.is_multiple_of(train_freq) {
            for _ in 0..gradient_steps {
                self.train_once(rho)?;
            }
        }
        Ok(())
    }

    fn train_once(&mut self, rho: f64) -> Result<(), TrainError> {
        let t = &self.cfg.train;
        let batch: Batch<f32> = match &self.per {
            // β annealed 0.4 → 1 over training.
            Some(p) => {
                p.sample(&self.store, t.batch_size, t.per_beta0 + (1.0 - t.per_beta0) * rho, &mut self.st.replay_rng)
            }
            None => self.store.sample_uniform(t.batch_size, &mut self.st.replay_rng),
        };
        let stats = self.agent.update(&batch, self.per.is_some(), &mut self.st.replay_rng);
        let checks = [
            ("the critic loss".to_string(), Some(stats.critic_loss)),
            ("the actor loss".to_string(), stats.actor_loss),
            ("alpha".to_string(), stats.alpha),
            stats.non_finite.map(|(t, v)| (format!("weight tensor {t}"), Some(v))).unwrap_or_default(),
        ];
        for (quantity, v) in checks {
            if let Some(value) = v.filter(|v| !v.is_finite()) {
                return Err(TrainError::Diverged {
                    step: self.st.step,
                    quantity,
                    value,
                    dir: self.dir.join("checkpoint"),
                });
            }
        }
        if let Some(p) = self.per.as_mut() {
            p.update(&self.store, &batch, &stats.td_error);
        }
        let a = &mut self.st.acc;
        a.updates += 1;
        a.critic_loss += stats.critic_loss;
        if let Some(l) = stats.actor_loss {
            a.actor_updates += 1;
            a.actor_loss += l;
        }
        a.alpha += stats.alpha.unwrap_or(0.0);
        Ok(())
    }

    fn append(&mut self, log: &str, line: &serde_json::Value) -> Result<(), TrainError> {
        let path = self.dir.join(log);
        let mut f = std::fs::OpenOptions::new().append(true).open(&path).map_err(|e| io(&path, e))?;
        writeln!(f, "{line}").map_err(|e| io(&path, e))
    }

    fn log_episode(&mut self, outcome: &str) -> Result<(), TrainError> {
        self.st.episodes += 1;
        let line = serde_json::json!({
            "step": self.st.step,
            "episode": self.st.episodes,
            "outcome": outcome,
            "length": self.st.ep_len,
            "return": self.st.ep_return,
            "reference_return": self.st.ep_reference,
            "normalized_return": self.st.ep_reference / self.env.return_scale(),
        });
        self.append(EPISODES_LOG, &line)?;
        self.st.ep_return = 0.0;
        self.st.ep_reference = 0.0;
        self.st.ep_len = 0;
        Ok(())
    }

    /// The deterministic policy on the fixed evaluation episodes.
    pub fn evaluate(&mut self, episodes: usize, seed_base: u64, record: bool) -> Result<Evaluated, TrainError> {
        let mut gate = GateMean { inner: Greedy::new(&mut self.agent), sum: Vec::new(), n: 0 };
        let eps =
            rollout::evaluate(self.eval_env.as_mut(), &mut gate, (0..episodes as u64).map(|i| seed_base + i), record)
                .map_err(|e| TrainError::Diverged {
                step: self.st.step,
                quantity: format!("the greedy action in evaluation ({e})"),
                value: f64::NAN,
                dir: self.dir.join("checkpoint"),
            })?;
        let mean = (gate.n > 0).then(|| gate.sum.iter().map(|s| s / gate.n as f64).collect());
        Ok((eps, mean))
    }

    fn eval_and_log(&mut self, progress_cb: &mut dyn Progress) -> Result<(), TrainError> {
        let (eps, gate) = self.evaluate(self.cfg.train.eval_episodes, EVAL_SEED_BASE, false)?;
        let s = Summary::of(&eps);
        let w = self.weights();
        let a = std::mem::take(&mut self.st.acc);
        let wall = self.st.wall_seconds + self.started.elapsed().as_secs_f64();
        let line = serde_json::json!({
            "step": self.st.step,
            "success_rate": s.success_rate,
            "collision_rate": s.collision_rate,
            "out_of_bounds_rate": s.out_of_bounds_rate,
            "timeout_rate": s.timeout_rate,
            "avg_episode_length": s.avg_episode_length,
            "reference_return": s.avg_return,
            "normalized_return": s.normalized_return,
            "lambda": w,
            "alpha": (a.updates > 0 && a.alpha > 0.0).then(|| a.alpha / a.updates as f64),
            "critic_loss": (a.updates > 0).then(|| a.critic_loss / a.updates as f64),
            "actor_loss": (a.actor_updates > 0).then(|| a.actor_loss / a.actor_updates as f64),
            "steps_per_sec": (self.st.step - self.st.steps_at_last_eval) as f64 / (wall - self.st.wall_at_last_eval).max(1e-9),
            "wall_seconds": wall,
            "gate": gate,
        });
        self.st.steps_at_last_eval = self.st.step;
        self.st.wall_at_last_eval = wall;
        self.append(EVALS_LOG, &line)?;
        progress_cb.eval(self.st.step, &s);
        Ok(())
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
            if self.st.step.is_multiple_of(self.cfg.train.eval_every) || self.st.step == total {
                self.eval_and_log(progress_cb)?;
                self.save_checkpoint()?;
            }
        }
        let summary = self.final_test()?;
        Ok(RunOutcome::Finished(summary))
    }

    /// The 50 test episodes shared by all methods, with trajectories.
    pub fn final_test(&mut self) -> Result<Summary, TrainError> {
        let (eps, _) = self.evaluate(self.cfg.train.test_episodes, TEST_SEED_BASE, true)?;
        let s = Summary::of(&eps);
        let mut lines = String::new();
        for e in &eps {
            lines.push_str(&serde_json::to_string(e).expect("episodes serialise"));
            lines.push('\n');
        }
        let write = |name: &str, bytes: &[u8]| -> Result<(), TrainError> {
            let path = self.dir.join(name);
            write_atomic(&path, bytes).map_err(|e| io(&path, e))
        };
        write("test_episodes.jsonl", lines.as_bytes())?;
        let mut model = TensorFile::default();
        self.agent.visit_state(&mut |n, v| {
            if !n.starts_with("optim.") && !n.contains("target") {
                model.put::<f32>(n, vec![v.len()], v);
            }
        });
        let tmp = self.dir.join(".model.safetensors.tmp");
        model.write(&tmp)?;
        std::fs::rename(&tmp, self.dir.join("model.safetensors")).map_err(|e| io(&self.dir, e))?;
        // test.json last: its presence marks a finished run.
        let json = serde_json::json!({ "step": self.st.step, "summary": s, "seeds": [TEST_SEED_BASE, TEST_SEED_BASE + eps.len() as u64 - 1] });
        write("test.json", serde_json::to_string_pretty(&json).expect("json").as_bytes())?;
        Ok(s)
    }

    /// Writes `checkpoint/` atomically. Refuses to save non-finite weights.
    pub fn save_checkpoint(&mut self) -> Result<(), TrainError> {
        let (_, tmp, _) = checkpoint::dirs(&self.dir);
        if tmp.exists() {
            std::fs::remove_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
        }
        std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
        let mut agent = TensorFile::default();
        let mut bad = None;
        self.agent.visit_state(&mut |n, v| {
            if bad.is_none() && v.iter().any(|x| !x.is_finite()) {
                bad = Some(n.to_string());
            }
            agent.put::<f32>(n, vec![v.len()], v);
        });
        if let Some(name) = bad {
            return Err(TrainError::Diverged {
                step: self.st.step,
                quantity: format!("weight tensor `{name}`"),
                value: f64::NAN,
                dir: self.dir.join("checkpoint"),
            });
        }
        agent.write(&tmp.join("agent.safetensors"))?;
        let s = &self.store;
        let mut replay = TensorFile::default();
        replay.put::<f32>("obs", vec![s.capacity, s.obs_dim], &s.obs);
        replay.put::<f32>("actions", vec![s.capacity, s.act_dim], &s.actions);
        replay.put::<f32>("rewards", vec![s.capacity], &s.rewards);
        replay.put::<f32>("next_obs", vec![s.capacity, s.obs_dim], &s.next_obs);
        replay.put::<f32>("dones", vec![s.capacity], &s.dones);
        replay.put_u64("generation", &s.generation);
        if let Some(p) = &self.per {
            let leaves: Vec<f64> = (0..s.capacity).map(|i| p.tree.get(i)).collect();
            replay.put_f64("priorities", &leaves);
        }
        replay.write(&tmp.join("replay.safetensors"))?;
        self.st.env = self.env.snapshot();
        self.st.counters = self.agent.counters();
        self.st.per_max_priority = self.per.as_ref().map(|p| p.max_priority);
        self.st.store_pos = s.pos;
        self.st.store_len = s.len;
        let len = |n: &str| std::fs::metadata(self.dir.join(n)).map(|m| m.len()).unwrap_or(0);
        self.st.log_bytes = [len(EPISODES_LOG), len(EVALS_LOG)];
        let mut st = self.st.clone();
        st.wall_seconds += self.started.elapsed().as_secs_f64();
        let path = tmp.join("state.json");
        checkpoint::write_synced(&path, serde_json::to_string(&st).expect("state serialises").as_bytes())
            .map_err(|e| io(&path, e))?;
        checkpoint::commit(&self.dir).map_err(|e| io(&self.dir, e))
    }

    /// Re-opens a run from its newest complete checkpoint.
    ///
    /// A run killed before its first checkpoint kept nothing but its config;
    /// it starts again from step 0, which gives the same run (all of it is a
    /// function of the config and the seed).
    pub fn resume(dir: &Path) -> Result<Self, TrainError> {
        if checkpoint::find(dir).is_none() {
            let cfg = read_config(dir)?;
            return Trainer::new(cfg, dir);
        }
        let (cfg, mut agent, ck) = load_agent(dir)?;
        let (mut env, eval_env) = env_pair(&cfg.scenario)?;
        let scenario_name = env.spec().name.clone();
        let (d, k) = (env.spec().obs_dim, env.spec().act_dim);
        let state_path = ck.join("state.json");
        let text = std::fs::read_to_string(&state_path).map_err(|e| err(&state_path, format!("cannot read: {e}")))?;
        let st: State = serde_json::from_str(&text).map_err(|e| err(&state_path, format!("damaged: {e}")))?;
        agent.set_counters(&st.counters);
        let mut store = Transitions::new(cfg.train.buffer_size, d, k);
        let rp = ck.join("replay.safetensors");
        let replay = Loaded::open(&rp)?;
        let cap = store.capacity;
        store.obs = replay.get("obs", cap * d)?;
        store.actions = replay.get("actions", cap * k)?;
        store.rewards = replay.get("rewards", cap)?;
        store.next_obs = replay.get("next_obs", cap * d)?;
        store.dones = replay.get("dones", cap)?;
        store.generation = replay.get_u64("generation", cap)?;
        if st.store_pos >= cap || st.store_len > cap {
            return Err(err(
                &state_path,
                format!("buffer position {} / length {} do not fit capacity {cap}", st.store_pos, st.store_len),
            )
            .into());
        }
        store.pos = st.store_pos;
        store.len = st.store_len;
        let per = match cfg.replay {
            ReplayKind::Per => {
                let mut p = Per::new(cap, cfg.train.per_kappa, cfg.train.per_epsilon);
                for (i, v) in replay.get::<f64>("priorities", cap)?.into_iter().enumerate() {
                    if v != 0.0 {
                        p.tree.set(i, v);
                    }
                }
                p.max_priority = st.per_max_priority.ok_or_else(|| err(&state_path, "PER max priority is missing"))?;
                Some(p)
            }
            ReplayKind::Uniform => None,
        };
        env.restore(&st.env).map_err(|e| err(&state_path, format!("env state: {e}")))?;
        // The logs continue from exactly where the checkpoint left them.
        for (log, bytes) in [EPISODES_LOG, EVALS_LOG].iter().zip(st.log_bytes) {
            let path = dir.join(log);
            let f = std::fs::OpenOptions::new().write(true).open(&path).map_err(|e| io(&path, e))?;
            let have = f.metadata().map_err(|e| io(&path, e))?.len();
            if have < bytes {
                return Err(io(&path, format!("log is shorter ({have} bytes) than at the checkpoint ({bytes} bytes)")));
            }
            f.set_len(bytes).map_err(|e| io(&path, e))?;
        }
        let schedule = cfg.schedule();
        Ok(Trainer {
            cfg,
            scenario_name,
            dir: dir.to_path_buf(),
            env,
            eval_env,
            agent,
            store,
            per,
            schedule,
            st,
            started: Instant::now(),
        })
    }

    /// Whether a finished test result exists.
    pub fn is_finished(dir: &Path) -> bool {
        dir.join("test.json").exists()
    }
}

type BoxedEnv = Box<dyn Env>;

/// The training env and the evaluation env of a scenario.
/// The run's `config.toml`, validated.
pub fn read_config(dir: &Path) -> Result<RunConfig, TrainError> {
    let cfg_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&cfg_path).map_err(|e| io(&cfg_path, format!("cannot read: {e}")))?;
    let table: toml::Table =
        text.parse().map_err(|e: toml::de::Error| io(&cfg_path, e.to_string().replace('\n', " ")))?;
    RunConfig::from_table(table, &cfg_path.display().to_string()).map_err(|e| io(&cfg_path, e))
}

/// About how many bytes a checkpoint of `cfg` takes: the replay buffer at
/// full capacity (observations twice, actions, reward, done, write count,
/// priority) plus the networks with their targets and Adam moments.
pub fn checkpoint_bytes(cfg: &RunConfig) -> Result<u64, TrainError> {
    let spec = make_envs(&cfg.scenario, 1)?.remove(0).spec().clone();
    let (d, k) = (spec.obs_dim as u64, spec.act_dim as u64);
    let row = 4 * (2 * d + k + 2) + 8 + 8;
    let h: u64 = cfg.train.hidden.iter().map(|&x| x as u64).sum::<u64>().max(1);
    let widest = cfg.train.hidden.iter().copied().max().unwrap_or(1) as u64;
    // Generously: every network as wide as its widest layer, 3 actor + 4 critic copies, 3 Adam slots.
    let nets = 7 * 3 * 4 * (d + k + h) * widest;
    Ok(cfg.train.buffer_size as u64 * row + nets)
}

/// Makes `dir` ready for a new run of `cfg`: refuses to replace a run
/// without `force`, and checks that the disk takes two checkpoints (the
/// current one and the next, staged) before any training starts, so an
/// unwritable or full directory fails here and not hours later.
pub fn prepare_run_dir(dir: &Path, force: bool, cfg: &RunConfig) -> Result<(), TrainError> {
    if dir.join("config.toml").exists() || dir.join("checkpoint").exists() {
        if !force {
            return Err(TrainError::Config(format!(
                "{} already holds a run: use `uavnav resume {}` to continue it, or --force to replace it",
                dir.display(),
                dir.display()
            )));
        }
        std::fs::remove_dir_all(dir).map_err(|e| io(dir, format!("cannot clear: {e}")))?;
    }
    std::fs::create_dir_all(dir).map_err(|e| io(dir, format!("cannot create run directory: {e}")))?;
    let need = 2 * checkpoint_bytes(cfg)? + (1 << 20);
    let probe = dir.join(".space-check");
    let written = std::fs::File::create(&probe).and_then(|mut f| {
        use std::io::Write;
        let chunk = vec![0u8; 1 << 20];
        let mut left = need;
        while left > 0 {
            let n = left.min(chunk.len() as u64) as usize;
            f.write_all(&chunk[..n])?;
            left -= n as u64;
        }
        f.sync_all()
    });
    std::fs::remove_file(&probe).ok();
    written.map_err(|e| {
        io(dir, format!("run directory cannot take this run's checkpoints ({} MiB needed): {e}", need >> 20))
    })
}

fn env_pair(spec: &str) -> Result<(BoxedEnv, BoxedEnv), TrainError> {
    let mut envs = make_envs(spec, 2)?;
    let eval = envs.pop().expect("two envs");
    Ok((envs.pop().expect("two envs"), eval))
}

/// A run's config and learner as of its newest complete checkpoint (and that
/// checkpoint's folder).
pub fn load_agent(dir: &Path) -> Result<(RunConfig, Agent<f32>, PathBuf), TrainError> {
    let cfg = read_config(dir)?;
    let ck = checkpoint::find(dir)
        .ok_or_else(|| err(&dir.join("checkpoint"), "no complete checkpoint in this run directory"))?;
    checkpoint::verify(&ck)?;
    let spec = make_envs(&cfg.scenario, 1)?.remove(0).spec().clone();
    let mut agent = Agent::new(&cfg, spec.obs_dim, spec.act_dim, &mut Xoshiro256PlusPlus::seed_from_u64(0));
    let file = Loaded::open(&ck.join("agent.safetensors"))?;
    let mut failure = None;
    agent.visit_state(&mut |n, v| {
        if failure.is_none() {
            match file.get::<f32>(n, v.len()) {
                Ok(x) => *v = x,
                Err(e) => failure = Some(e),
            }
        }
    });
    if let Some(e) = failure {
        return Err(e.into());
    }
    Ok((cfg, agent, ck))
}

/// The greedy policy, averaging the DPCA gate over every action taken.
struct GateMean<'a> {
    inner: Greedy<'a>,
    sum: Vec<f64>,
    n: u64,
}

impl Policy for GateMean<'_> {
    fn act(&mut self, obs: &[f32], action: &mut [f32]) {
        self.inner.act(obs, action);
        if let Some(g) = self.inner.agent.gate() {
            if self.sum.is_empty() {
                self.sum = vec![0.0; g.len()];
            }
            for (s, x) in self.sum.iter_mut().zip(g) {
                *s += x;
            }
            self.n += 1;
        }
    }
}
