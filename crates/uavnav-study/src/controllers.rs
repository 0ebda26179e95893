//! The classical controllers a study declares (`controllers = ["straight",
//! "apf"]`): the floor a learned policy must beat. Each is flown, once per
//! distinct arm environment, on the arm's own test episodes and under every
//! declared condition, exactly as the runs' policies are
//! (`uavnav_rl::transfer::run_controller`):
//!
//! ```text
//! STUDY/controllers/apf@training=randomized/transfer.json            own test set
//!                                          /test_episodes.jsonl
//!                                          /transfer/NAME/transfer.json  under condition NAME
//! ```
//!
//! The stand-in's name is the arm's label with the method replaced by the
//! controller; arms of several methods with one environment share it, and
//! so do arms that differ only in what their policy sees (a controller
//! reads the band risks whatever the observation). A
//! controller is deterministic, so its interval is a binomial one over the
//! test episodes (Wilson), not one over seeds.

use crate::error::{Result, StudyError};
use crate::interval::Interval;
use crate::plan::Plan;
use crate::study::Study;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use uavnav_rl::transfer::{self, Target, TransferResult};
use uavnav_sim::{EnvFactory, Stop};

pub const DIR: &str = "controllers";

/// One controller stand-in: its name and the environment it flies.
struct StandIn {
    name: String,
    controller: String,
    scenario: String,
    env: uavnav_sim::registry::EnvOptions,
    episodes: usize,
}

/// The stand-ins of a study, one per controller and distinct arm
/// environment. A controller reads its own sensor (the band risks), not
/// what the arm's policy sees, so arms that differ only in their
/// observation (`env.observation`, `env.cells`) share one, named after
/// the first of them.
fn stand_ins(study: &Study) -> Result<Vec<StandIn>> {
    let mut seen = Vec::new();
    let mut out = Vec::new();
    for arm in study.arms() {
        let suffix = arm.label[arm.method.len()..].to_string();
        let cfg =
            study.request(&arm, 0).config().map_err(|e| StudyError::Invalid(format!("arm {}: {e}", arm.label)))?;
        let mut env = cfg.env.clone();
        env.variants.observation = None;
        env.variants.cells = None;
        for c in &study.controllers {
            let key = (c.clone(), cfg.scenario.clone(), env.clone());
            if !seen.contains(&key) {
                seen.push(key);
                out.push(StandIn {
                    name: format!("{c}{suffix}"),
                    controller: c.clone(),
                    scenario: cfg.scenario.clone(),
                    env: env.clone(),
                    episodes: cfg.eval.test_episodes,
                });
            }
        }
    }
    Ok(out)
}

fn dir_of(out: &Path, name: &str) -> PathBuf {
    out.join(DIR).join(name)
}

/// Flies every stand-in on its own test set and under each condition that
/// has no result yet; `false` if `stop` cut that short.
pub fn fly(plan: &Plan, out: &Path, envs: &dyn EnvFactory, stop: &Stop) -> Result<bool> {
    let study = plan.study();
    for s in stand_ins(study)? {
        let root = dir_of(out, &s.name);
        let fail = |what: &str, e: transfer::TransferError| StudyError::Invalid(format!("{} ({what}): {e}", s.name));
        let own = Target { episodes: s.episodes, ..Default::default() };
        let targets = std::iter::once((root.clone(), "test", own)).chain(
            study.tests.iter().map(|c| (root.join(transfer::DIR).join(&c.name), c.name.as_str(), c.target(s.episodes))),
        );
        for (dir, what, target) in targets {
            if dir.join(transfer::RESULT).exists() {
                continue;
            }
            let flown = transfer::run_controller(&s.controller, &s.scenario, &s.env, &target, &dir, envs, stop)
                .map_err(|e| fail(what, e))?;
            if flown.is_none() {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// A stand-in's results: its own test, then each condition's (`None`: not flown).
struct Row {
    name: String,
    own: Option<TransferResult>,
    tested: Vec<Option<TransferResult>>,
}

fn read(study: &Study, out: &Path) -> Result<Vec<Row>> {
    let load = |path: PathBuf| -> Result<Option<TransferResult>> {
        if path.exists() {
            Ok(Some(TransferResult::read(&path)?))
        } else {
            Ok(None)
        }
    };
    stand_ins(study)?
        .into_iter()
        .map(|s| {
            let root = dir_of(out, &s.name);
            Ok(Row {
                own: load(root.join(transfer::RESULT))?,
                tested: study
                    .tests
                    .iter()
                    .map(|c| load(root.join(transfer::DIR).join(&c.name).join(transfer::RESULT)))
                    .collect::<Result<_>>()?,
                name: s.name,
            })
        })
        .collect()
}

/// One stand-in's success on its own test (`condition` "own test") and
/// under each condition (`report.json`'s `controllers`).
#[derive(Clone, Debug, Serialize)]
pub struct ControllerSummary {
    pub name: String,
    pub results: Vec<ControllerCell>,
}

/// A success rate with its 95 % Wilson interval (`None`: not flown yet).
#[derive(Clone, Debug, Serialize)]
pub struct ControllerCell {
    pub condition: String,
    pub success_rate: Option<f64>,
    pub ci: Option<Interval>,
}

/// The label of a stand-in's own test set.
pub const OWN_TEST: &str = "own test";

/// Every stand-in's results.
pub fn summarize(study: &Study, out: &Path) -> Result<Vec<ControllerSummary>> {
    let labels: Vec<String> =
        std::iter::once(OWN_TEST.to_string()).chain(study.tests.iter().map(|c| c.name.clone())).collect();
    Ok(read(study, out)?
        .into_iter()
        .map(|r| ControllerSummary {
            results: std::iter::once(&r.own)
                .chain(&r.tested)
                .zip(&labels)
                .map(|(t, label)| {
                    let rate = t.as_ref().map(rate);
                    ControllerCell { condition: label.clone(), success_rate: rate.map(|r| r.0), ci: rate.map(|r| r.1) }
                })
                .collect(),
            name: r.name,
        })
        .collect())
}

/// A success rate and its 95 % Wilson interval over the test episodes.
fn rate(r: &TransferResult) -> (f64, Interval) {
    let n = r.summary.episodes;
    let k = (r.summary.success_rate * n as f64).round() as usize;
    (r.summary.success_rate, crate::interval::wilson_interval(k, n))
}

/// The report's section: each stand-in's success rate with a 95 % Wilson
/// interval over its test episodes, on its own test set and under each
/// condition.
pub fn write(study: &Study, rows: &[ControllerSummary], md: &mut String) {
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(md, "## Classical controllers (the floor)\n");
    let _ = writeln!(md, "Success rate of each declared controller (`crates/uavnav-sim/src/heuristics.rs`) on the same test episodes as the arm whose name it shares (method replaced by the controller), on its own test set and under each condition (`controllers/NAME/`). A controller is deterministic: the interval is a 95 % Wilson interval over the episodes, not one over seeds.\n");
    let mut head = String::from("| controller | own test |");
    let mut rule = String::from("|---|---|");
    for c in &study.tests {
        let _ = write!(head, " `{}` |", c.name);
        rule.push_str("---|");
    }
    let _ = writeln!(md, "{head}\n{rule}");
    let cell = |c: &ControllerCell| match (c.success_rate, c.ci) {
        (Some(p), Some(i)) => format!("{p:.3} [{:.3}, {:.3}]", i.lo, i.hi),
        _ => "not flown yet".to_string(),
    };
    for r in rows {
        let cells: Vec<String> = r.results.iter().map(cell).collect();
        let _ = writeln!(md, "| `{}` | {} |", r.name, cells.join(" | "));
    }
    let _ = writeln!(md);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// perception-3d's 12 arms are 2 maps for a controller: each of its two
    /// controllers flies nh-center and the thin map once, with the band
    /// risks (APF could not fly a grid or an image observation).
    #[test]
    fn arms_that_differ_in_their_observation_share_a_controller() {
        let study = Study::resolve("perception-3d").expect("a built-in study");
        let names: Vec<String> = stand_ins(&study).expect("stand-ins").into_iter().map(|s| s.name).collect();
        assert_eq!(names, ["straight", "apf", "straight@map=thin", "apf@map=thin"]);
        for s in stand_ins(&study).expect("stand-ins") {
            assert_eq!((s.env.variants.observation, s.env.variants.cells), (None, None), "{}", s.name);
        }
    }
}
