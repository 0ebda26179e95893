//! A study's test conditions (`[[test]]`): after a run has trained and
//! passed its own test, its policy is flown on the same test episodes under
//! each declared condition — another scenario or scene, other env options
//! (an imperfection, a held-out map range, a difficulty level) — with
//! `uavnav_rl::transfer`, into `RUN/transfer/NAME/`. The report then sets
//! each condition beside the nominal test, run by run: the change is a
//! paired difference (the same policy, the same episode seeds), so its
//! interval is the interval of a mean of per-seed differences. With a grid,
//! each grid point is also set against its method at the defaults under
//! every condition (unrelated runs, so an unpaired comparison): exploratory
//! contrasts, counted in the primary metric's family (`multiplicity.rs`).

use crate::compare::Terms;
use crate::contrasts::{arm_contrasts, ArmContrast};
use crate::error::{Result, StudyError};
use crate::interval::Interval;
use crate::metric::{Metric, RunResult};
use crate::results::Results;
use crate::stats::mean;
use crate::study::Study;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;
use uavnav_rl::transfer::{self, TransferResult};
use uavnav_sim::{EnvFactory, Stop};

/// Flies the finished run of `seed` under every condition that flies its
/// seed and has not flown it yet, on as many test episodes as its own test
/// had (or the condition's first `episodes`); `false` if `stop` cut that
/// short (the conditions flown stay; the one under way keeps the episodes
/// it ended and resumes after them, `uavnav_rl::flight_journal`).
pub fn fly(study: &Study, run: &Path, seed: u64, envs: &dyn EnvFactory, stop: &Stop) -> Result<bool> {
    let Some(test) = RunDir::new(run).read_test()? else { return Ok(true) };
    let episodes = (test.seeds[1] - test.seeds[0] + 1) as usize;
    for c in study.tests.iter().filter(|c| c.flies_seed(seed)) {
        if run.join(transfer::DIR).join(&c.name).join(transfer::RESULT).exists() {
            continue;
        }
        let flown = transfer::run(run, &c.target(episodes), envs, stop)
            .map_err(|e| StudyError::Invalid(format!("{}: test {}: {e}", run.display(), c.name)))?;
        if flown.is_none() {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Every condition's results, `[condition][arm][seed]`.
pub fn read(dir: &Path, study: &Study) -> Result<Vec<Vec<Vec<Option<RunResult>>>>> {
    let arms = study.arms();
    study
        .tests
        .iter()
        .map(|c| {
            arms.iter()
                .map(|arm| {
                    (0..study.seeds)
                        .map(|s| {
                            let path = study
                                .run_dir(dir, &arm.label, s)
                                .join(transfer::DIR)
                                .join(&c.name)
                                .join(transfer::RESULT);
                            if !path.exists() {
                                return Ok(None);
                            }
                            let r = TransferResult::read(&path)?;
                            Ok(Some(RunResult { test: r.summary, late_success: None }))
                        })
                        .collect::<Result<Vec<_>>>()
                })
                .collect::<Result<Vec<_>>>()
        })
        .collect()
}

/// A mean over seeds with its 95 % interval.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct MeanCi {
    pub mean: f64,
    pub ci: Interval,
}

/// One arm under one condition, over the seeds with both results.
#[derive(Clone, Debug, Serialize)]
pub struct ArmUnder {
    pub arm: String,
    pub seeds: usize,
    /// `None` until some seed has both results.
    pub nominal: Option<MeanCi>,
    pub under: Option<MeanCi>,
    /// The paired change (under − nominal), its interval that of the mean
    /// of the per-seed changes.
    pub change: Option<MeanCi>,
}

/// One declared condition on the primary metric (`report.json`'s `conditions`).
#[derive(Clone, Debug, Serialize)]
pub struct ConditionSummary {
    pub name: String,
    pub scenario: Option<String>,
    pub set: Vec<String>,
    /// The condition its change is measured against (`None`: the run's own test).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub against: Option<String>,
    pub metric: &'static str,
    pub arms: Vec<ArmUnder>,
    /// Each grid point against its method at the defaults, both under
    /// this condition (empty without a grid).
    pub contrasts: Vec<ArmContrast>,
}

/// Every condition's numbers on `primary`: each arm's nominal and
/// conditioned mean with intervals, the paired change, and the grid
/// points' contrasts with their methods' defaults (compared on `terms`).
pub fn summarize(
    study: &Study,
    results: &Results,
    tested: &[Vec<Vec<Option<RunResult>>>],
    primary: &Metric,
    terms: &Terms,
) -> Vec<ConditionSummary> {
    study
        .tests
        .iter()
        .enumerate()
        .map(|(ci, c)| ConditionSummary {
            name: c.name.clone(),
            scenario: c.scenario.clone(),
            set: c.set.clone(),
            against: c.against.clone(),
            metric: primary.key,
            arms: study
                .arms()
                .iter()
                .enumerate()
                .map(|(ai, arm)| {
                    // The baseline: the run's own test, or the condition it is
                    // paired with (validated to exist, on the same episodes).
                    let nominal: Vec<Option<f64>> =
                        match c.against.as_ref().and_then(|n| study.tests.iter().position(|d| &d.name == n)) {
                            Some(di) => tested[di][ai].iter().map(|r| r.as_ref().and_then(primary.read)).collect(),
                            None => results.per_seed(ai, primary),
                        };
                    let there = tested[ci][ai].iter().map(|r| r.as_ref().and_then(primary.read));
                    let pairs: Vec<(f64, f64)> =
                        nominal.iter().zip(there).filter_map(|(a, b)| Some(((*a)?, b?))).collect();
                    let (a, b): (Vec<f64>, Vec<f64>) = pairs.iter().copied().unzip();
                    let d: Vec<f64> = pairs.iter().map(|(x, y)| y - x).collect();
                    let stat = |v: &[f64], ci: Interval| (!v.is_empty()).then(|| MeanCi { mean: mean(v), ci });
                    let some = !pairs.is_empty();
                    ArmUnder {
                        arm: arm.label.clone(),
                        seeds: pairs.len(),
                        nominal: if some { stat(&a, primary.interval(&a)) } else { None },
                        under: if some { stat(&b, primary.interval(&b)) } else { None },
                        change: if some { stat(&d, crate::interval::mean_interval(&d)) } else { None },
                    }
                })
                .collect(),
            contrasts: arm_contrasts(
                study,
                |ai| tested[ci][ai].iter().flatten().filter_map(primary.read).collect(),
                terms,
                (ci as u64 + 1) * 1000,
            ),
        })
        .collect()
}

/// The report's section: for each condition, each arm's (each method at
/// its defaults, then the grid's points) nominal and conditioned mean of
/// the primary metric with intervals, and the paired change with its
/// interval; with a grid, each point against its method's defaults there,
/// with p and q over the primary metric's exploratory family of `family`.
pub fn write(conditions: &[ConditionSummary], primary: &Metric, family: usize, md: &mut String) {
    if conditions.is_empty() {
        return;
    }
    let _ = writeln!(md, "## Tested elsewhere ({}, primary)\n", primary.title);
    let _ = writeln!(md, "Each finished run's policy flown again on the same test episodes under each condition the study declared (`[[test]]`, results in `METHOD/seedS/transfer/NAME/`). Nominal is the run's own test. The change is paired (the same policy and episode seeds): its interval is that of the mean of the per-seed changes, over the seeds with both results.\n");
    if conditions.iter().any(|c| c.against.is_some()) {
        let _ = writeln!(md, "A condition flown on fewer seeds or episodes is measured against the condition it names, flown on the same ones, never against the whole test.\n");
    }
    for c in conditions {
        let what = c
            .scenario
            .iter()
            .map(|s| format!("scenario {s}"))
            .chain(c.set.iter().map(|s| format!("`{s}`")))
            .collect::<Vec<_>>();
        let _ = writeln!(md, "### `{}` ({})\n", c.name, what.join(", "));
        let baseline = c.against.as_ref().map_or("nominal".to_string(), |n| format!("under `{n}`"));
        let _ = writeln!(
            md,
            "| arm | {baseline} [95% CI] | under `{}` [95% CI] | change [95% CI] | seeds |\n|---|---|---|---|---|",
            c.name
        );
        let cell = |m: &Option<MeanCi>| match m {
            Some(m) => format!("{} [{}, {}]", primary.fmt(m.mean), primary.fmt(m.ci.lo), primary.fmt(m.ci.hi)),
            None => String::new(),
        };
        for a in &c.arms {
            if a.seeds == 0 {
                let _ = writeln!(md, "| `{}` | | not flown yet | | 0 |", a.arm);
                continue;
            }
            let _ = writeln!(
                md,
                "| `{}` | {} | {} | {} | {} |",
                a.arm,
                cell(&a.nominal),
                cell(&a.under),
                cell(&a.change),
                a.seeds
            );
        }
        let _ = writeln!(md);
        if !c.contrasts.is_empty() {
            let intro = format!("Under `{}`, each grid point against its method at the defaults (unrelated runs, unpaired; exploratory: q is Benjamini–Hochberg's over the family of {family} contrasts):", c.name);
            crate::contrasts::contrast_table(&c.contrasts, primary, &intro, md);
        }
    }
}

/// The figure of the conditions (`figures/conditions.svg`): the
/// primary metric of every arm (mean over seeds with its interval) on its
/// own test and under each condition in the declared order, and, when the
/// primary metric is the success rate, each classical controller's with
/// its Wilson interval. Appends its link to `md`.
pub fn figure(
    dir: &Path,
    study: &Study,
    results: &Results,
    tested: &[Vec<Vec<Option<RunResult>>>],
    controllers: &[crate::controllers::ControllerSummary],
    primary: &Metric,
    md: &mut String,
) -> Result<()> {
    use crate::grid_summary::{FactorCurve, FactorSummary, LevelStats};
    if study.tests.is_empty() {
        return Ok(());
    }
    const OWN: &str = crate::controllers::OWN_TEST;
    let levels: Vec<String> =
        std::iter::once(OWN.to_string()).chain(study.tests.iter().map(|c| c.name.clone())).collect();
    let stats = |level: &str, arm: &str, v: Vec<f64>, ci: Option<crate::interval::Interval>| LevelStats {
        level: level.to_string(),
        arm: arm.to_string(),
        n: v.len(),
        mean: (!v.is_empty()).then(|| crate::stats::mean(&v)),
        ci: if v.is_empty() { None } else { ci },
    };
    let mut curves = Vec::new();
    for (ai, arm) in study.arms().iter().enumerate() {
        let columns = std::iter::once(results.per_seed(ai, primary))
            .chain(tested.iter().map(|c| c[ai].iter().map(|r| r.as_ref().and_then(primary.read)).collect()));
        let points = levels
            .iter()
            .zip(columns)
            .map(|(level, column)| {
                let v: Vec<f64> = column.into_iter().flatten().collect();
                let ci = (!v.is_empty()).then(|| primary.interval(&v));
                stats(level, &arm.label, v, ci)
            })
            .collect();
        curves.push(FactorCurve { method: arm.label.clone(), points });
    }
    if primary.key == "success_rate" {
        for c in controllers {
            let points = c
                .results
                .iter()
                .map(|cell| match cell.success_rate {
                    Some(p) => stats(&cell.condition, &c.name, vec![p], cell.ci),
                    None => stats(&cell.condition, &c.name, Vec::new(), None),
                })
                .collect();
            curves.push(FactorCurve { method: c.name.clone(), points });
        }
    }
    let names: Vec<String> = curves.iter().map(|c| c.method.clone()).collect();
    let panel = FactorSummary {
        name: "test condition".into(),
        key: "[[test]]".into(),
        default: OWN.into(),
        curves,
        contrasts: Vec::new(),
    };
    let stem = dir.join("figures").join("conditions");
    let title = format!("{}: {} by test condition", study.name, primary.title);
    crate::factor_figure::factor_panels(std::slice::from_ref(&panel), &names, &title, &stem)?;
    let _ = writeln!(md, "![conditions](figures/conditions.svg)\n");
    Ok(())
}
