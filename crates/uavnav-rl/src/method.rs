//! The method table of DESIGN §4 and the resolved configuration of a run.
//! Methods and defaults come from `configs/methods.toml` (compiled in); a
//! run's config is that file's `[train]` and `[arf]` plus one method's
//! switches, then the user's `--config` file and `--set key=value` pairs,
//! validated field by field.

use crate::algo::AlgorithmKind;
use crate::nn::Activation;
use crate::policy::BodyKind;
use crate::schedule::RewardSchedule;
use serde::{Deserialize, Serialize};
use uavnav_sim::RewardWeights;

const METHODS: &str = include_str!("../../../configs/methods.toml");

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplayKind {
    Uniform,
    Per,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardKind {
    Fixed,
    Arf,
}

/// Table 1 and the algorithms' own settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    pub steps: u64,
    pub lr: f64,
    pub batch_size: usize,
    pub gamma: f64,
    pub buffer_size: usize,
    pub learning_starts: u64,
    pub train_freq: u64,
    pub gradient_steps: usize,
    pub hidden: Vec<usize>,
    pub activation: Activation,
    pub tau: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_entropy: Option<f64>,
    pub initial_alpha: f64,
    pub action_noise: f64,
    pub policy_delay: u64,
    pub target_noise: f64,
    pub target_noise_clip: f64,
    pub per_kappa: f64,
    pub per_beta0: f64,
    pub per_epsilon: f64,
    pub dpca_hidden: usize,
    pub eval_every: u64,
    pub eval_episodes: usize,
    pub test_episodes: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArfConfig {
    pub lambda0: RewardWeights,
    pub k: RewardWeights,
}

/// Everything a run is made from; written to `RUN_DIR/config.toml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    pub method: String,
    /// A built-in scenario name or a path to a scenario `.toml` / scene `.json`.
    pub scenario: String,
    pub seed: u64,
    pub algorithm: AlgorithmKind,
    pub actor_body: BodyKind,
    pub replay: ReplayKind,
    pub reward: RewardKind,
    pub train: TrainConfig,
    pub arf: ArfConfig,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ConfigError {
    #[error("unknown method `{0}`: allowed are {1}")]
    UnknownMethod(String, String),
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    Invalid { field: String, value: String, allowed: String },
    #[error("--set {0}: expected key=value, e.g. train.lr=1e-3")]
    BadSet(String),
    #[error("--config {path}: {message}")]
    ConfigFile { path: String, message: String },
    #[error("--scenario: {0}")]
    Scenario(String),
}

/// What a user asks for when starting one run. The CLI, the experiment
/// runner and the Python binding all build their runs through this.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunRequest {
    pub method: String,
    pub scenario: String,
    pub seed: u64,
    /// Total env steps; `None` keeps the method's (Table 1: 200 000).
    pub steps: Option<u64>,
    /// A TOML file with `[train]` / `[arf]` settings.
    pub config: Option<std::path::PathBuf>,
    /// `key=value` overrides, applied last.
    pub set: Vec<String>,
}

impl RunRequest {
    /// The validated config: method defaults, then the config file, then
    /// `steps`, then each `set`. The scenario is built once so that a bad
    /// one fails before anything is written.
    pub fn resolve(&self) -> Result<RunConfig, ConfigError> {
        let mut table = RunConfig::base_table(&self.method)?;
        table.insert("scenario".into(), toml::Value::String(self.scenario.clone()));
        table.insert("seed".into(), toml::Value::Integer(self.seed as i64));
        if let Some(path) = &self.config {
            let file_err = |message: String| ConfigError::ConfigFile { path: path.display().to_string(), message };
            let text = std::fs::read_to_string(path).map_err(|e| file_err(format!("cannot read: {e}")))?;
            let over: toml::Table =
                text.parse().map_err(|e: toml::de::Error| file_err(e.to_string().replace('\n', " ")))?;
            merge(&mut table, &over);
        }
        if let Some(steps) = self.steps {
            let mut t = toml::Table::new();
            t.insert("steps".into(), toml::Value::Integer(steps as i64));
            let mut over = toml::Table::new();
            over.insert("train".into(), toml::Value::Table(t));
            merge(&mut table, &over);
        }
        for kv in &self.set {
            merge(&mut table, &parse_set(kv)?);
        }
        let cfg = RunConfig::from_table(table, "configuration")?;
        uavnav_sim::env::make_envs(&cfg.scenario, 1).map_err(|e| ConfigError::Scenario(e.to_string()))?;
        Ok(cfg)
    }
}

fn methods_table() -> toml::Table {
    METHODS.parse::<toml::Table>().expect("configs/methods.toml parses")
}

/// The method names, in the order of DESIGN §4 (a test checks they are
/// exactly the methods of `configs/methods.toml`).
pub const METHOD_NAMES: [&str; 8] =
    ["sac", "per-sac", "arf-sac", "arf-per-sac", "dpca-arf-per-sac", "am-sac", "td3", "ddpg"];

/// The method names of `configs/methods.toml`.
pub fn method_names_in_file() -> Vec<String> {
    methods_table()["methods"].as_table().expect("methods table").keys().cloned().collect()
}

/// Recursively merges `over` into `base` (tables merge, values replace).
pub fn merge(base: &mut toml::Table, over: &toml::Table) {
    for (k, v) in over {
        match (base.get_mut(k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            _ => {
                base.insert(k.clone(), v.clone());
            }
        }
    }
}

/// `a.b.c=value` into a one-entry nested table; the value is read as TOML
/// (numbers, booleans, arrays) or else taken as a string.
pub fn parse_set(kv: &str) -> Result<toml::Table, ConfigError> {
    let (key, value) = kv.split_once('=').ok_or_else(|| ConfigError::BadSet(kv.to_string()))?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|p| p.is_empty()) {
        return Err(ConfigError::BadSet(kv.to_string()));
    }
    let value = value.trim();
    let parsed = format!("v = {value}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(value.to_string()));
    let mut out = toml::Table::new();
    let parts: Vec<&str> = key.split('.').collect();
    let mut cur = &mut out;
    for p in &parts[..parts.len() - 1] {
        cur = cur
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .expect("fresh table");
    }
    cur.insert(parts[parts.len() - 1].to_string(), parsed);
    Ok(out)
}

impl RunConfig {
    /// The base table of a method: defaults plus its switches.
    pub fn base_table(method: &str) -> Result<toml::Table, ConfigError> {
        let t = methods_table();
        let methods = t["methods"].as_table().expect("methods table");
        let Some(m) = methods.get(method).and_then(|v| v.as_table()) else {
            return Err(ConfigError::UnknownMethod(method.to_string(), METHOD_NAMES.join(", ")));
        };
        let mut base = toml::Table::new();
        base.insert("method".into(), toml::Value::String(method.to_string()));
        base.insert("train".into(), t["train"].clone());
        base.insert("arf".into(), t["arf"].clone());
        merge(&mut base, m);
        Ok(base)
    }

    /// Deserialises and validates a complete table.
    pub fn from_table(table: toml::Table, origin: &str) -> Result<Self, ConfigError> {
        let cfg: RunConfig = toml::Value::Table(table).try_into().map_err(|e: toml::de::Error| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string().replace('\n', " "),
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// `runs/SCENARIO/METHOD/seedN`, the directory a run gets by default.
    pub fn default_dir(&self) -> std::path::PathBuf {
        let path = std::path::Path::new(&self.scenario);
        let scen = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| self.scenario.clone());
        std::path::PathBuf::from("runs").join(scen).join(&self.method).join(format!("seed{}", self.seed))
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("configs serialise")
    }

    pub fn schedule(&self) -> RewardSchedule {
        match self.reward {
            RewardKind::Fixed => RewardSchedule::Fixed,
            RewardKind::Arf => RewardSchedule::Arf { lambda0: self.arf.lambda0, k: self.arf.k },
        }
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        let t = &self.train;
        let bad = |field: &str, value: String, allowed: &str| {
            Err(ConfigError::Invalid { field: field.to_string(), value, allowed: allowed.to_string() })
        };
        let pos_f = [
            ("train.lr", t.lr),
            ("train.tau", t.tau),
            ("train.initial_alpha", t.initial_alpha),
            ("train.per_epsilon", t.per_epsilon),
        ];
        for (f, v) in pos_f {
            if !(v.is_finite() && v > 0.0) {
                return bad(f, v.to_string(), "a finite number > 0");
            }
        }
        if !(t.gamma.is_finite() && t.gamma > 0.0 && t.gamma <= 1.0) {
            return bad("train.gamma", t.gamma.to_string(), "a number in (0, 1]");
        }
        if t.tau > 1.0 {
            return bad("train.tau", t.tau.to_string(), "a number in (0, 1]");
        }
        for (f, v) in [
            ("train.action_noise", t.action_noise),
            ("train.target_noise", t.target_noise),
            ("train.target_noise_clip", t.target_noise_clip),
            ("train.per_kappa", t.per_kappa),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(f, v.to_string(), "a finite number >= 0");
            }
        }
        if !(t.per_beta0.is_finite() && (0.0..=1.0).contains(&t.per_beta0)) {
            return bad("train.per_beta0", t.per_beta0.to_string(), "a number in [0, 1]");
        }
        if let Some(h) = t.target_entropy {
            if !h.is_finite() {
                return bad("train.target_entropy", h.to_string(), "a finite number (or leave it out for -dim(A))");
            }
        }
        let pos_u = [
            ("train.steps", t.steps),
            ("train.batch_size", t.batch_size as u64),
            ("train.buffer_size", t.buffer_size as u64),
            ("train.train_freq", t.train_freq),
            ("train.gradient_steps", t.gradient_steps as u64),
            ("train.policy_delay", t.policy_delay),
            ("train.eval_every", t.eval_every),
            ("train.eval_episodes", t.eval_episodes as u64),
            ("train.test_episodes", t.test_episodes as u64),
        ];
        for (f, v) in pos_u {
            if v == 0 {
                return bad(f, "0".into(), "a whole number > 0");
            }
        }
        if t.batch_size > t.buffer_size {
            return bad(
                "train.batch_size",
                t.batch_size.to_string(),
                &format!("at most train.buffer_size ({})", t.buffer_size),
            );
        }
        if t.learning_starts >= t.steps {
            return bad(
                "train.learning_starts",
                t.learning_starts.to_string(),
                &format!("less than train.steps ({})", t.steps),
            );
        }
        if (t.learning_starts as usize) < t.batch_size {
            return bad(
                "train.learning_starts",
                t.learning_starts.to_string(),
                &format!("at least train.batch_size ({}), so the first batch can be drawn", t.batch_size),
            );
        }
        if t.hidden.is_empty() || t.hidden.contains(&0) {
            return bad("train.hidden", format!("{:?}", t.hidden), "a non-empty list of layer widths > 0");
        }
        // Checked whether or not this method uses ARF: a bad value is bad input.
        let arf = RewardSchedule::Arf { lambda0: self.arf.lambda0, k: self.arf.k };
        if let Some(why) = arf.invalid_reason() {
            return bad("arf", format!("{:?}", self.arf), &why);
        }
        Ok(())
    }
}
