//! What a user asks for when starting a run, and how it becomes a config:
//! the method's defaults, then a config file, then `steps`, then each
//! `--set key=value`, each applied over the last.

use super::error::ConfigError;
use super::legacy;
use super::run_config::RunConfig;

/// What a user asks for when starting one run. The CLI, the experiment
/// runner and the Python binding all build their runs through this.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunRequest {
    pub method: String,
    pub scenario: String,
    pub seed: u64,
    /// Total env steps; `None` keeps the method's (Table 1: 200 000).
    pub steps: Option<u64>,
    /// A TOML file with settings in the layout of a run's `config.toml`.
    pub config: Option<std::path::PathBuf>,
    /// `key=value` overrides, applied last.
    pub set: Vec<String>,
}

impl RunRequest {
    /// The `uavnav train` arguments that make this request's run in `dir`
    /// (the program name left out).
    pub fn train_args(&self, dir: &std::path::Path) -> Vec<String> {
        let mut v: Vec<String> = vec!["train".into(), "--method".into(), self.method.clone()];
        v.extend(["--scenario".into(), self.scenario.clone(), "--seed".into(), self.seed.to_string()]);
        if let Some(n) = self.steps {
            v.extend(["--steps".into(), n.to_string()]);
        }
        if let Some(c) = &self.config {
            v.extend(["--config".into(), c.display().to_string()]);
        }
        for kv in &self.set {
            v.extend(["--set".into(), kv.clone()]);
        }
        v.extend(["--out".into(), dir.display().to_string()]);
        v
    }

    /// The validated config: method defaults, then the config file, then
    /// `steps`, then each `set`. The scenario is built once so that a bad
    /// one fails before anything is written.
    pub fn resolve(&self) -> Result<RunConfig, ConfigError> {
        let mut table = crate::method::base_table(&self.method)?;
        table.insert("scenario".into(), toml::Value::String(self.scenario.clone()));
        table.insert("seed".into(), toml::Value::Integer(self.seed as i64));
        if let Some(path) = &self.config {
            let file_err = |message: String| ConfigError::ConfigFile { path: path.display().to_string(), message };
            let text = std::fs::read_to_string(path).map_err(|e| file_err(format!("cannot read: {e}")))?;
            let over: toml::Table =
                text.parse().map_err(|e: toml::de::Error| file_err(e.to_string().replace('\n', " ")))?;
            merge(&mut table, &upgraded(over));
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
        uavnav_sim::registry::make_envs(&cfg.scenario, &cfg.env, 1)
            .map_err(|e| ConfigError::Scenario(e.to_string()))?;
        Ok(cfg)
    }
}

fn upgraded(mut t: toml::Table) -> toml::Table {
    legacy::upgrade(&mut t);
    t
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
/// (numbers, booleans, arrays) or else taken as a string. Old key names
/// (`train.per_kappa`) are moved to their sections.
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
    Ok(upgraded(out))
}

/// Env options with `env.KEY=VALUE` settings over `base` (evaluating a
/// policy elsewhere, benchmarks); any other key is refused.
pub fn env_options_with(
    base: &uavnav_sim::registry::EnvOptions,
    sets: &[String],
) -> Result<uavnav_sim::registry::EnvOptions, ConfigError> {
    let mut table = toml::Table::try_from(base).expect("env options serialise");
    for kv in sets {
        let one = parse_set(kv)?;
        match one.get("env") {
            Some(toml::Value::Table(env)) if one.len() == 1 => merge(&mut table, env),
            _ => {
                let (key, value) = kv.split_once('=').unwrap_or((kv, ""));
                return Err(ConfigError::Invalid {
                    field: format!("--set {}", key.trim()),
                    value: value.trim().to_string(),
                    allowed:
                        "env.KEY=VALUE settings only (where the policy flies; the training settings are the run's)"
                            .into(),
                });
            }
        }
    }
    toml::Value::Table(table)
        .try_into()
        .map_err(|e: toml::de::Error| ConfigError::Parse { origin: "[env]".into(), message: e.message().to_string() })
}
