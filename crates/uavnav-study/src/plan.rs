//! A study with every arm resolved once: each arm's config (at seed 0) with
//! its scenario read and checked, and each grid factor's declared default
//! checked against the configs. The runner, the controllers and every job
//! take their runs from the plan, so no arm is resolved twice, and resolving
//! builds no env and opens no connection (a scenario flown in AirSim is
//! connected to only by the envs of a job).

use crate::error::{io, Result, StudyError};
use crate::grid::Arm;
use crate::study::{Job, Study, RECORD};
use std::path::Path;
use uavnav_rl::config::ResolvedRun;
use uavnav_rl::resources::Footprint;

/// The most seeds a study may declare (each is a run per arm).
pub const MAX_SEEDS: u64 = 1_000;

pub struct Plan {
    study: Study,
    /// Every arm with its run at seed 0, in `Study::arms` order.
    arms: Vec<(Arm, ResolvedRun)>,
}

impl Study {
    /// Resolves every arm's run, once, and checks that each factor's
    /// declared default is the value its methods' configs hold (a key the
    /// config leaves out, such as `dpca.hidden`, takes the declared default
    /// on trust: its value is derived in code).
    pub fn plan(self) -> Result<Plan> {
        let invalid = |m: String| StudyError::Invalid(format!("study {}, {m}", self.name));
        if self.seeds > MAX_SEEDS {
            return Err(invalid(format!(
                "seeds = {} is not allowed: expected a whole number in [1, {MAX_SEEDS}]",
                self.seeds
            )));
        }
        let mut arms = Vec::new();
        for arm in self.arms() {
            let run = self.request(&arm, 0).resolve().map_err(|e| invalid(format!("arm {}: {e}", arm.label)))?;
            if let Some(grid) = self.grid.as_ref().filter(|_| arm.is_default()) {
                let table: toml::Table = run.config().to_toml().parse().expect("a resolved config parses");
                for f in grid.factors.iter().filter(|f| f.applies_to(&arm.method)) {
                    let mut value = Some(&toml::Value::Table(table.clone()));
                    for part in f.key.split('.') {
                        value = value.and_then(|v| v.get(part));
                    }
                    let Some(v) = value.filter(|v| !v.is_table()) else { continue };
                    let same = match (v.as_float(), f.default.as_float().or(f.default.as_integer().map(|i| i as f64))) {
                        (Some(a), Some(b)) => a == b,
                        _ => *v == f.default,
                    };
                    if !same {
                        return Err(invalid(format!(
                            "grid factor {}: default = {} is not allowed: {} runs with {} = {v}",
                            f.name, f.default, arm.method, f.key
                        )));
                    }
                }
            }
            arms.push((arm, run));
        }
        Ok(Plan { study: self, arms })
    }
}

impl Plan {
    pub fn study(&self) -> &Study {
        &self.study
    }

    /// Every arm with its run at seed 0.
    pub fn arms(&self) -> &[(Arm, ResolvedRun)] {
        &self.arms
    }

    /// The run of one job: its config at the job's seed, on the arm's
    /// scenario as resolved for the plan.
    pub fn run(&self, job: &Job) -> Result<ResolvedRun> {
        let invalid = |e: uavnav_rl::config::ConfigError| StudyError::Invalid(format!("arm {}: {e}", job.arm.label));
        let Some((_, resolved)) = self.arms.iter().find(|(a, _)| *a == job.arm) else {
            return Err(StudyError::Invalid(format!(
                "arm {} is not one of study {}'s",
                job.arm.label, self.study.name
            )));
        };
        let cfg = self.study.request(&job.arm, job.seed).config().map_err(invalid)?;
        ResolvedRun::with_scenario(cfg, resolved.scenario().clone()).map_err(invalid)
    }

    /// The most memory one run of the study takes at once.
    pub fn largest_run(&self) -> u64 {
        self.arms.iter().map(|(_, r)| Footprint::of(r.config(), r.scenario().spec()).peak()).max().unwrap_or(0)
    }

    /// Makes `out` the study's directory: a directory holding another study
    /// (other than in having fewer seeds) is refused.
    pub fn prepare(&self, out: &Path) -> Result<()> {
        let study = &self.study;
        std::fs::create_dir_all(out).map_err(|e| io(out, format!("cannot create the study directory: {e}")))?;
        let record = out.join(RECORD);
        let text = toml::to_string(study).expect("studies serialise");
        let mut _rewriting = None;
        if record.exists() {
            let old = Study::read(out)?;
            // What the runs do must match; the analysis (reference, metrics,
            // margins and test conditions) is the new file's and does not touch a run.
            let same_but_seeds = Study {
                seeds: study.seeds,
                reference: study.reference.clone(),
                primary: study.primary.clone(),
                secondary: study.secondary.clone(),
                tests: study.tests.clone(),
                controllers: study.controllers.clone(),
                equivalence: study.equivalence.clone(),
                ..old.clone()
            } == *study;
            if !same_but_seeds || study.seeds < old.seeds {
                return Err(StudyError::Invalid(format!(
                    "{} holds a different experiment (other methods, steps or settings, or fewer seeds): choose another --out",
                    out.display()
                )));
            }
            if std::fs::read_to_string(&record).is_ok_and(|t| t == text) {
                return Ok(());
            }
            // Rewriting the record (more seeds, another analysis) waits for no
            // one: it is refused while other jobs of the study hold it.
            _rewriting = Some(uavnav_rl::lock::DirLock::exclusive(out)?);
        }
        uavnav_sim::scene::file::write_atomic(&record, text.as_bytes())
            .map_err(|e| io(&record, format!("cannot write: {e}")))
    }
}
