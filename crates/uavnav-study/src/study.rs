//! A study: which methods, on which scenario, with how many seeds and
//! steps — `configs/experiments/*.toml` or a user's file. Each (method, seed)
//! is one job and one ordinary run directory `OUT/METHOD/seedS`; the study
//! directory keeps the study it holds in `experiment.toml`, so the same
//! study continues there, more seeds extend it, and anything else is refused.

use crate::error::{io, Result, StudyError};
use crate::grid::{Arm, Grid};
use crate::metric::{self, Metric};
use crate::test_condition::TestCondition;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use uavnav_rl::config::RunRequest;

const STUDIES: &[(&str, &str)] = &[
    ("ablation-2d", include_str!("../../../configs/experiments/ablation-2d.toml")),
    ("main-3d", include_str!("../../../configs/experiments/main-3d.toml")),
    ("ablation-3d", include_str!("../../../configs/experiments/ablation-3d.toml")),
    ("sensitivity-3d", include_str!("../../../configs/experiments/sensitivity-3d.toml")),
    ("variants-3d", include_str!("../../../configs/experiments/variants-3d.toml")),
    ("robustness-3d", include_str!("../../../configs/experiments/robustness-3d.toml")),
    ("generalization-3d", include_str!("../../../configs/experiments/generalization-3d.toml")),
    ("dynamic-3d", include_str!("../../../configs/experiments/dynamic-3d.toml")),
    ("flight-3d", include_str!("../../../configs/experiments/flight-3d.toml")),
    ("perception-3d", include_str!("../../../configs/experiments/perception-3d.toml")),
];

/// Fewest seeds a confirmatory study may declare: at 10, a mean's interval
/// on nh-center's seeds needed widening by 1.34 to hold its level, and five
/// seeds no widening reaches (`interval::width_factor`).
pub const CONFIRMATORY_SEEDS: u64 = 20;

/// The file a study directory keeps its study in.
pub const RECORD: &str = "experiment.toml";

/// The names of the built-in studies.
pub fn builtin_names() -> Vec<&'static str> {
    STUDIES.iter().map(|(n, _)| *n).collect()
}

/// The paper's single-seed numbers for one method, where its text gives them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperRow {
    pub success_rate: Option<f64>,
    pub collision_rate: Option<f64>,
    pub avg_episode_length: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    pub name: String,
    pub scenario: String,
    pub methods: Vec<String>,
    /// The method compared against each of the others.
    pub proposed: String,
    /// The baseline every other method is compared with (`sac` in the 3D
    /// studies); left out, only `proposed` is compared with the rest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<String>,
    /// The metric the study's conclusions rest on, declared before any run
    /// (`metric::METRICS`; default final test success).
    #[serde(default = "default_primary")]
    pub primary: String,
    /// Metrics reported beside it, marked secondary; default the others.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub secondary: Option<Vec<String>>,
    pub seeds: u64,
    pub steps: u64,
    /// Settings passed to every run, as `--set` pairs.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub set: Vec<String>,
    /// Settings varied around the defaults (`grid.rs`); each point is run
    /// on the study's seeds beside the methods' own runs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<Grid>,
    /// Conditions every finished run is also tested under (`conditions.rs`).
    #[serde(default, rename = "test", skip_serializing_if = "Vec::is_empty")]
    pub tests: Vec<TestCondition>,
    /// Classical controllers (`straight`, `apf`, ...) flown on every arm's
    /// test set and conditions, as the floor (`controllers.rs`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub controllers: Vec<String>,
    /// Margins of equivalence per metric, in its units (`equivalence.rs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub equivalence: Option<Equivalence>,
    /// The study's declared comparisons are confirmatory: it then needs at
    /// least `CONFIRMATORY_SEEDS` seeds and a margin on its primary metric
    /// declared before any run (`docs/statistics.md`).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub confirmatory: bool,
    #[serde(default)]
    pub paper: BTreeMap<String, PaperRow>,
}

/// `[equivalence]`: the margin m per metric within which a difference is
/// too small to matter, declared before any run — or, for a study
/// published before margins existed, after, and then said so.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Equivalence {
    pub margins: BTreeMap<String, f64>,
    /// The margins were declared after the runs had been seen.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub declared_after_runs: bool,
}

fn default_primary() -> String {
    metric::DEFAULT_PRIMARY.to_string()
}

/// One run of a study: an arm (a method, at its defaults or at a grid
/// point) and a seed.
#[derive(Clone, Debug, PartialEq)]
pub struct Job {
    pub arm: Arm,
    pub seed: u64,
    pub dir: PathBuf,
}

impl Study {
    /// A built-in study by name, or a study file.
    pub fn resolve(spec: &str) -> Result<Self> {
        let (text, origin) = match STUDIES.iter().find(|(n, _)| *n == spec) {
            Some((_, t)) => (t.to_string(), format!("built-in study {spec}")),
            None if spec.ends_with(".toml") => (
                std::fs::read_to_string(spec).map_err(|e| io(Path::new(spec), format!("study: cannot read: {e}")))?,
                spec.to_string(),
            ),
            None => {
                return Err(StudyError::Invalid(format!(
                    "unknown study `{spec}`: allowed are {}, or a path to a study .toml",
                    builtin_names().join(", ")
                )))
            }
        };
        Self::parse(&text, &origin)
    }

    pub fn parse(text: &str, origin: &str) -> Result<Self> {
        let invalid = |m: String| Err(StudyError::Invalid(format!("{origin}: {m}")));
        let s: Study = match toml::from_str(text) {
            Ok(s) => s,
            Err(e) => return invalid(e.to_string().replace('\n', " ")),
        };
        if s.methods.is_empty() {
            return invalid("methods = [] is not allowed: expected at least one method".into());
        }
        if !s.methods.contains(&s.proposed) {
            return invalid(format!(
                "proposed = {} is not allowed: expected one of the study's methods ({})",
                s.proposed,
                s.methods.join(", ")
            ));
        }
        if s.seeds == 0 {
            return invalid("seeds = 0 is not allowed: expected a whole number > 0".into());
        }
        if let Some(r) = s.reference.as_ref().filter(|r| !s.methods.contains(r)) {
            return invalid(format!(
                "reference = {r} is not allowed: expected one of the study's methods ({})",
                s.methods.join(", ")
            ));
        }
        if let Some(why) = s.grid.as_ref().and_then(|g| g.invalid_reason(&s.methods)) {
            return invalid(why);
        }
        if let Some(why) = TestCondition::invalid_reason(&s.tests) {
            return invalid(why);
        }
        for c in &s.controllers {
            if !uavnav_sim::heuristics::NAMES.contains(&c.as_str()) {
                return invalid(format!(
                    "controllers = {c:?} is not allowed: expected names from {}",
                    uavnav_sim::heuristics::NAMES.join(", ")
                ));
            }
        }
        for (field, key) in
            std::iter::once(("primary", &s.primary)).chain(s.secondary.iter().flatten().map(|k| ("secondary", k)))
        {
            if metric::by_key(key).is_none() {
                return invalid(format!("{field} = {key} is not allowed: expected one of {}", metric::keys()));
            }
        }
        if let Some(why) = s.unconfirmatory_reason(s.seeds) {
            return invalid(why);
        }
        for (key, m) in s.equivalence.iter().flat_map(|e| &e.margins) {
            if metric::by_key(key).is_none() {
                return invalid(format!(
                    "equivalence.margins.{key} is not allowed: expected metric names from {}",
                    metric::keys()
                ));
            }
            if !(m.is_finite() && *m > 0.0) {
                return invalid(format!(
                    "equivalence.margins.{key} = {m} is not allowed: expected a number > 0 in the metric's units"
                ));
            }
        }
        Ok(s)
    }

    /// Why a study that says `confirmatory = true` is not one at `seeds` seeds.
    fn unconfirmatory_reason(&self, seeds: u64) -> Option<String> {
        if !self.confirmatory {
            return None;
        }
        if seeds < CONFIRMATORY_SEEDS {
            return Some(format!(
                "seeds = {seeds} is not allowed in a confirmatory study: expected at least {CONFIRMATORY_SEEDS}"
            ));
        }
        match &self.equivalence {
            Some(e) if e.declared_after_runs => {
                Some("equivalence.declared_after_runs = true is not allowed in a confirmatory study: margins come before any run".into())
            }
            Some(e) if e.margins.contains_key(&self.primary) => None,
            _ => Some(format!(
                "a confirmatory study needs a margin on its primary metric: expected [equivalence] margins = {{ {} = ... }}",
                self.primary
            )),
        }
    }

    /// The equivalence margin declared for a metric, if any.
    pub fn margin(&self, key: &str) -> Option<f64> {
        self.equivalence.as_ref()?.margins.get(key).copied()
    }

    /// The study a study directory holds.
    pub fn read(dir: &Path) -> Result<Self> {
        let record = dir.join(RECORD);
        let text = std::fs::read_to_string(&record)
            .map_err(|e| io(&record, format!("cannot read ({e}); is {} a study directory?", dir.display())))?;
        Self::parse(&text, &record.display().to_string())
    }

    /// This study with a user's changes: more (or fewer) seeds, other steps,
    /// and settings added for every run.
    pub fn with(mut self, seeds: Option<u64>, steps: Option<u64>, set: &[String]) -> Result<Self> {
        if let Some(s) = seeds {
            if s == 0 {
                return Err(StudyError::Invalid("--seeds = 0 is not allowed: expected a whole number > 0".into()));
            }
            if let Some(why) = self.unconfirmatory_reason(s) {
                return Err(StudyError::Invalid(format!("--seeds {s}: {why}")));
            }
            self.seeds = s;
        }
        if let Some(s) = steps {
            self.steps = s;
        }
        self.set.extend(set.iter().cloned());
        Ok(self)
    }

    /// The declared primary metric, then the secondary ones.
    pub fn metrics(&self) -> (Metric, Vec<Metric>) {
        let primary = metric::by_key(&self.primary).expect("validated in parse");
        let secondary = match &self.secondary {
            Some(keys) => keys.iter().filter_map(|k| metric::by_key(k)).collect(),
            None => metric::METRICS.iter().copied().filter(|m| m.key != primary.key).collect(),
        };
        (primary, secondary)
    }

    /// The comparisons the report makes, as (method, compared with): every
    /// method with the reference, then the proposed method with every
    /// other one not already paired with it.
    pub fn comparisons(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        if let Some(r) = &self.reference {
            out.extend(self.methods.iter().filter(|m| *m != r).map(|m| (m.clone(), r.clone())));
        }
        for m in self.methods.iter().filter(|m| **m != self.proposed) {
            if self.reference.as_ref() != Some(m) {
                out.push((self.proposed.clone(), m.clone()));
            }
        }
        out
    }

    /// `runs/experiments/NAME`, where a study goes by default.
    pub fn default_dir(&self) -> PathBuf {
        PathBuf::from("runs/experiments").join(&self.name)
    }

    /// The run directory of an arm's seed: `OUT/LABEL/seedS`.
    pub fn run_dir(&self, out: &Path, label: &str, seed: u64) -> PathBuf {
        out.join(label).join(format!("seed{seed}"))
    }

    /// Every arm: the methods at their defaults (in the study's order, so
    /// arm i is method i), then the grid's points.
    pub fn arms(&self) -> Vec<Arm> {
        let mut arms: Vec<Arm> = self.methods.iter().map(|m| Arm::default_of(m)).collect();
        if let Some(g) = &self.grid {
            arms.extend(g.arms(&self.methods));
        }
        arms
    }

    /// Every job, arm by arm, seed by seed.
    pub fn jobs(&self, out: &Path) -> Vec<Job> {
        self.arms()
            .into_iter()
            .flat_map(|arm| {
                (0..self.seeds).map(move |seed| Job {
                    dir: self.run_dir(out, &arm.label, seed),
                    arm: arm.clone(),
                    seed,
                })
            })
            .collect()
    }

    /// One run of this study, as `uavnav train` would ask for it: the
    /// study's settings, then the arm's.
    pub fn request(&self, arm: &Arm, seed: u64) -> RunRequest {
        RunRequest {
            method: arm.method.clone(),
            scenario: self.scenario.clone(),
            seed,
            steps: Some(self.steps),
            config: None,
            set: self.set.iter().chain(&arm.set).cloned().collect(),
        }
    }
}
