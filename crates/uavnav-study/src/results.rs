//! What a study's run directories hold, read once: every arm's finished
//! runs (`metric::RunResult`: the test summary and the last evaluations),
//! in the study's arm order (arm i < methods.len() is method i at its
//! defaults), and which runs have not finished.

use crate::error::Result;
use crate::metric::{Metric, RunResult, LATE_EVALUATIONS};
use crate::study::Study;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;

fn read_run(run: &Path) -> Result<Option<RunResult>> {
    let dir = RunDir::new(run);
    let Some(test) = dir.read_test()?.map(|t| t.summary) else { return Ok(None) };
    let evals = dir.read_evals()?;
    let late = &evals[evals.len().saturating_sub(LATE_EVALUATIONS)..];
    let late_success = (!late.is_empty()).then(|| late.iter().map(|e| e.success_rate).sum::<f64>() / late.len() as f64);
    Ok(Some(RunResult { test, late_success }))
}

/// Every arm's runs, `[arm][seed]`.
pub struct Results {
    pub runs: Vec<Vec<Option<RunResult>>>,
    /// `LABEL/seedS` of the runs without a test result.
    pub missing: Vec<String>,
}

impl Results {
    pub fn read(dir: &Path, study: &Study) -> Result<Self> {
        let (mut runs, mut missing) = (Vec::new(), Vec::new());
        for arm in study.arms() {
            let mut row = Vec::new();
            for s in 0..study.seeds {
                let r = read_run(&study.run_dir(dir, &arm.label, s))?;
                if r.is_none() {
                    missing.push(format!("{}/seed{s}", arm.label));
                }
                row.push(r);
            }
            runs.push(row);
        }
        Ok(Results { runs, missing })
    }

    /// A metric's value for every finished seed of arm `ai` that has one.
    pub fn values(&self, ai: usize, metric: &Metric) -> Vec<f64> {
        self.runs[ai].iter().flatten().filter_map(metric.read).collect()
    }

    /// A metric seed by seed, `None` where the run has not finished or has no value.
    pub fn per_seed(&self, ai: usize, metric: &Metric) -> Vec<Option<f64>> {
        self.runs[ai].iter().map(|r| r.as_ref().and_then(metric.read)).collect()
    }

    /// The number of test episodes every finished run was tested on, if
    /// they all agree (the count each rate is a share of).
    pub fn test_episodes(&self) -> Option<usize> {
        let mut n = self.runs.iter().flatten().flatten().map(|r| r.test.episodes);
        let first = n.next()?;
        n.all(|e| e == first).then_some(first)
    }

    /// Whether seed `s` of arm `ai` has finished.
    pub fn finished(&self, ai: usize, s: usize) -> bool {
        self.runs[ai][s].is_some()
    }
}
