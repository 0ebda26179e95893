//! What a user asks for when starting a run, and how it becomes a config:
//! the method's defaults, then a config file, then `steps`, then each
//! `--set key=value`, each applied over the last.

use super::error::ConfigError;
use super::legacy;
use super::resolved::ResolvedRun;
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
    /// The validated config with its scenario resolved (once: files read,
    /// no env built), so that a bad one fails before anything is written.
    pub fn resolve(&self) -> Result<ResolvedRun, ConfigError> {
        ResolvedRun::new(self.config()?)
    }

    /// The validated config alone: method defaults, then the config file,
    /// then `steps`, then each `set`.
    pub fn config(&self) -> Result<RunConfig, ConfigError> {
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
            apply_set(&mut table, kv)?;
        }
        RunConfig::from_table(table, "configuration")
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

/// A `--set a.b.c=VALUE` over `table`: the sections `a` and `a.b` merge,
/// and the value at `a.b.c` is replaced whole, even when it is a table
/// (`env.randomize={}` clears the ranges; merging would keep them).
pub fn apply_set(table: &mut toml::Table, kv: &str) -> Result<(), ConfigError> {
    let depth = kv.split_once('=').map_or(1, |(k, _)| k.trim().split('.').count());
    assign(table, &parse_set(kv)?, depth);
    Ok(())
}

/// `over`, a chain of one-entry tables `depth` deep, into `base`: tables
/// above the last level merge, the last level's value replaces.
fn assign(base: &mut toml::Table, over: &toml::Table, depth: usize) {
    for (k, v) in over {
        if depth > 1 {
            if let (Some(toml::Value::Table(b)), toml::Value::Table(o)) = (base.get_mut(k), v) {
                assign(b, o, depth - 1);
                continue;
            }
        }
        base.insert(k.clone(), v.clone());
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
            Some(toml::Value::Table(env)) if one.len() == 1 => {
                let depth = kv.split_once('=').map_or(1, |(k, _)| k.trim().split('.').count());
                assign(&mut table, env, depth - 1)
            }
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

#[cfg(test)]
mod set_tests {
    use super::*;

    #[test]
    fn a_set_replaces_the_value_at_its_key_and_merges_the_sections_above() {
        let base: uavnav_sim::registry::EnvOptions =
            toml::from_str("randomize = { tau_velocity = [0.1, 0.5], gust_sigma = [0.0, 1.0] }\ngust_sigma = 0.3")
                .unwrap();
        // An empty table clears the ranges; another table replaces them.
        let cleared = env_options_with(&base, &["env.randomize={}".into()]).unwrap();
        assert_eq!(toml::to_string(&cleared).unwrap().trim(), "gust_sigma = 0.3\n\n[randomize]");
        let other = env_options_with(&base, &["env.randomize={ dt_jitter = [0.0, 0.1] }".into()]).unwrap();
        let t: toml::Table = toml::from_str(&toml::to_string(&other).unwrap()).unwrap();
        assert_eq!(t["randomize"].as_table().unwrap().keys().collect::<Vec<_>>(), ["dt_jitter"]);
        // Sections above the key still merge: one training key leaves the others.
        let mut table: toml::Table = toml::from_str("[train]\nlr = 0.001\nbatch_size = 64").unwrap();
        apply_set(&mut table, "train.lr=0.0003").unwrap();
        assert_eq!(table["train"]["batch_size"].as_integer(), Some(64));
        assert_eq!(table["train"]["lr"].as_float(), Some(0.0003));
    }
}
