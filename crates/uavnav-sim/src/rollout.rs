//! Running whole episodes: the `Policy` interface shared by the classical
//! controllers here and the learned actors of `uavnav-rl`, the fixed seed
//! sets, and the summary metrics every evaluation reports.

use crate::env::{Env, Outcome, Step, Telemetry};
use crate::stop::Stop;
use crate::task::reward::RewardWeights;
use serde::{Deserialize, Serialize};

/// The final test set: episode seeds `TEST_SEED_BASE + i`, shared by all
/// methods so that comparisons are paired.
pub const TEST_SEED_BASE: u64 = 1_000_000;
/// Evaluation episodes during training: `EVAL_SEED_BASE + i`, disjoint from
/// the test set.
pub const EVAL_SEED_BASE: u64 = 2_000_000;

/// Anything that maps an observation to an action in [−1, 1]^k.
pub trait Policy {
    /// Called at the start of every episode (stateful controllers).
    fn reset(&mut self) {}
    fn act(&mut self, obs: &[f32], action: &mut [f32]);
}

/// One finished episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    pub seed: u64,
    pub outcome: Outcome,
    pub length: usize,
    /// Return under the reference weights (all λ = 1), comparable across methods.
    pub reference_return: f64,
    /// `reference_return / (R_goal + c_g·d_0)` (docs/architecture.md, "Metrics").
    pub normalized_return: f64,
    /// Metres flown, and the straight line from the start to the goal ℓ
    /// (envs with a vehicle; absent in runs made before they were recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path_length: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub straight_line: Option<f64>,
    /// Positions from the start through every step (empty unless recorded).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub trajectory: Vec<[f64; 3]>,
    /// What a replay shows at every step (recorded episodes of envs with a
    /// vehicle; absent in runs made before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<StepLog>,
}

/// Per-step records of an episode, column by column. `yaw` and `risks` are
/// the state at the start and after each step (`length + 1` entries, like
/// `trajectory`); `action` and `terms` are each step's (`length` entries).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepLog {
    /// ψ in radians.
    pub yaw: Vec<f64>,
    /// The band risks p_1..p_n of Eq. 7 as the sensor gave them (unclipped),
    /// in f32 like the observation.
    pub risks: Vec<Vec<f32>>,
    /// The policy's action in [−1, 1]^k, before the env clips it.
    pub action: Vec<Vec<f32>>,
    /// The unweighted reward terms of Eq. 20–24:
    /// `[goal, obstacle, altitude, heading, terminal]`.
    pub terms: Vec<[f64; 5]>,
    /// A rigid-body vehicle's roll φ and pitch θ in radians and its motor
    /// commands as fractions of ω_max (`BodyTelemetry`), at the start and
    /// after each step like `yaw`; empty on the kinematic vehicle and in
    /// runs recorded before them.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub roll: Vec<f32>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pitch: Vec<f32>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub motors: Vec<[f32; 4]>,
}

impl StepLog {
    fn state(&mut self, t: &Telemetry) {
        self.yaw.push(t.yaw);
        self.risks.push(t.risks.iter().map(|&r| r as f32).collect());
        if let Some(b) = &t.body {
            self.roll.push(b.roll as f32);
            self.pitch.push(b.pitch as f32);
            self.motors.push(b.motors.map(|m| m as f32));
        }
    }
}

/// A policy that emitted an action the env refuses (NaN, infinite, wrong
/// length): a diverged network, worth stopping for rather than clipping.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("episode with seed {seed}, step {step}: the policy's action was refused: {error}")]
pub struct BadAction {
    pub seed: u64,
    pub step: usize,
    pub error: crate::env::ActionError,
}

/// An episode's record as it is flown: the metres flown, the return, and
/// (if asked) the trajectory and the per-step log. `run_episode` keeps one;
/// so does a world whose policy acts from outside (`uavnav ros2 sim`).
pub struct Recorder {
    seed: u64,
    record: bool,
    trajectory: Vec<[f64; 3]>,
    steps: StepLog,
    last: Option<[f64; 3]>,
    flown: f64,
    straight: Option<f64>,
    ret: f64,
    length: usize,
}

impl Recorder {
    /// The record of the episode `env` has just begun from `seed`.
    pub fn begin(env: &dyn Env, seed: u64, record: bool) -> Recorder {
        let mut r = Recorder {
            seed,
            record,
            trajectory: Vec::new(),
            steps: StepLog::default(),
            last: None,
            flown: 0.0,
            straight: None,
            ret: 0.0,
            length: 0,
        };
        r.state(env);
        r
    }

    fn state(&mut self, env: &dyn Env) {
        let Some(t) = env.telemetry() else { return };
        if let Some(p) = self.last {
            self.flown += distance(p, t.position);
        }
        self.last = Some(t.position);
        self.straight.get_or_insert(distance(t.start, t.goal));
        if self.record {
            self.trajectory.push(t.position);
            self.steps.state(&t);
        }
    }

    /// The steps so far.
    pub fn length(&self) -> usize {
        self.length
    }

    /// `env` has taken `action` and returned `step`: the episode, if it is over.
    pub fn step(&mut self, env: &dyn Env, action: &[f32], step: &Step) -> Option<Episode> {
        self.length += 1;
        self.ret += step.terms.total(&RewardWeights::REFERENCE);
        self.state(env);
        if self.record && !self.steps.yaw.is_empty() {
            let t = &step.terms;
            self.steps.action.push(action.to_vec());
            self.steps.terms.push([t.goal, t.obstacle, t.altitude, t.heading, t.terminal]);
        }
        if !(step.terminated || step.truncated) {
            return None;
        }
        Some(Episode {
            seed: self.seed,
            outcome: step.outcome,
            length: self.length,
            reference_return: self.ret,
            normalized_return: env.spec().normalize(self.ret),
            path_length: self.last.map(|_| self.flown),
            straight_line: self.straight,
            trajectory: std::mem::take(&mut self.trajectory),
            steps: (!self.steps.yaw.is_empty()).then(|| std::mem::take(&mut self.steps)),
        })
    }
}

/// Runs one episode from `seed` to its end; `None` if `stop` was requested
/// first (checked before every step: an episode flown in a remote
/// simulator can last minutes).
pub fn run_episode(
    env: &mut dyn Env,
    policy: &mut dyn Policy,
    seed: u64,
    record: bool,
    stop: &Stop,
) -> Result<Option<Episode>, BadAction> {
    let mut obs = env.reset(Some(seed)).to_vec();
    policy.reset();
    let mut action = vec![0.0f32; env.spec().act_dim];
    let mut rec = Recorder::begin(env, seed, record);
    loop {
        if stop.requested() {
            return Ok(None);
        }
        policy.act(&obs, &mut action);
        let step = env.step(&action).map_err(|error| BadAction { seed, step: rec.length(), error })?;
        if let Some(episode) = rec.step(env, &action, &step) {
            return Ok(Some(episode));
        }
        obs.clear();
        obs.extend_from_slice(env.observation());
    }
}

/// The metrics of a set of episodes (docs/architecture.md, "Metrics").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub episodes: usize,
    pub success_rate: f64,
    pub collision_rate: f64,
    pub out_of_bounds_rate: f64,
    pub timeout_rate: f64,
    pub avg_episode_length: f64,
    pub avg_return: f64,
    pub normalized_return: f64,
    /// The average length (steps) of the successful episodes; absent
    /// without a success.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub success_length: Option<f64>,
    /// Success weighted by path length (Anderson et al. 2018):
    /// mean of S_i · ℓ_i / max(p_i, ℓ_i), ℓ the straight line from start
    /// to goal, p the metres flown; absent for envs without a vehicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spl: Option<f64>,
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt()
}

impl Summary {
    pub fn of(episodes: &[Episode]) -> Summary {
        let n = episodes.len().max(1) as f64;
        let rate = |o: Outcome| episodes.iter().filter(|e| e.outcome == o).count() as f64 / n;
        let mean = |f: &dyn Fn(&Episode) -> f64| episodes.iter().map(f).sum::<f64>() / n;
        let successes = episodes.iter().filter(|e| e.outcome == Outcome::Success).count();
        Summary {
            episodes: episodes.len(),
            success_rate: rate(Outcome::Success),
            collision_rate: rate(Outcome::Collision),
            out_of_bounds_rate: rate(Outcome::OutOfBounds),
            timeout_rate: rate(Outcome::Timeout),
            avg_episode_length: mean(&|e| e.length as f64),
            avg_return: mean(&|e| e.reference_return),
            normalized_return: mean(&|e| e.normalized_return),
            success_length: (successes > 0).then(|| {
                episodes.iter().filter(|e| e.outcome == Outcome::Success).map(|e| e.length as f64).sum::<f64>()
                    / successes as f64
            }),
            spl: episodes
                .iter()
                .map(|e| {
                    let (p, l) = (e.path_length?, e.straight_line?);
                    Some(if e.outcome == Outcome::Success { l / p.max(l).max(f64::MIN_POSITIVE) } else { 0.0 })
                })
                .sum::<Option<f64>>()
                .map(|s| s / n),
        }
    }
}

/// Runs the test set (or any seed range) with one policy; `None` if `stop`
/// was requested before the last episode ended (what was flown is dropped:
/// an evaluation is all of its episodes or nothing).
pub fn evaluate(
    env: &mut dyn Env,
    policy: &mut dyn Policy,
    seeds: impl IntoIterator<Item = u64>,
    record: bool,
    stop: &Stop,
) -> Result<Option<Vec<Episode>>, BadAction> {
    let mut episodes = Vec::new();
    for seed in seeds {
        match run_episode(env, policy, seed, record, stop)? {
            Some(e) => episodes.push(e),
            None => return Ok(None),
        }
    }
    Ok(Some(episodes))
}
