//! A grid's numbers on one metric: each factor as a curve over its levels
//! for each method it applies to (the other factors at their defaults, so a
//! factorial grid shows its one-at-a-time slice here), and, where the
//! factor applies to both the proposed method and the reference, their
//! difference at every level with whether their order is the one at the
//! defaults. These contrasts are exploratory: they carry Benjamini–Hochberg
//! q-values over the metric's exploratory family (`multiplicity.rs`), the
//! study's claims rest on its default-against-default comparisons, and a
//! best-of-grid setting needs fresh seeds before it is claimed.

use crate::compare::{compare, Comparison, Terms};
use crate::grid::{Arm, Grid};
use crate::interval::Interval;
use crate::metric::Metric;
use crate::results::Results;
use crate::stats::mean;
use crate::study::Study;
use serde::Serialize;

/// One level of a factor for one method.
#[derive(Clone, Debug, Serialize)]
pub struct LevelStats {
    pub level: String,
    /// The arm's label (its run directories' name).
    pub arm: String,
    pub n: usize,
    pub mean: Option<f64>,
    pub ci: Option<Interval>,
}

#[derive(Clone, Debug, Serialize)]
pub struct FactorCurve {
    pub method: String,
    pub points: Vec<LevelStats>,
}

/// The proposed method minus the reference at one level.
#[derive(Clone, Debug, Serialize)]
pub struct LevelContrast {
    pub level: String,
    /// The default level: its contrast is the study's declared comparison
    /// (when it has one) and is not counted in the exploratory family.
    pub default: bool,
    pub result: Option<Comparison>,
    /// Whether the difference has the sign it has at the defaults (`None`
    /// when either is missing or zero).
    pub same_order: Option<bool>,
}

#[derive(Clone, Debug, Serialize)]
pub struct FactorSummary {
    pub name: String,
    pub key: String,
    pub default: String,
    pub curves: Vec<FactorCurve>,
    /// Empty unless the factor applies to both the proposed method and the reference.
    pub contrasts: Vec<LevelContrast>,
}

/// The arm of `method` with factor `f` at `level` and every other factor at
/// its default (the method's own arm at the default level).
fn arm_index(study: &Study, arms: &[Arm], grid: &Grid, method: &str, f: usize, level: &toml::Value) -> Option<usize> {
    if *level == grid.factors[f].default {
        return study.methods.iter().position(|m| m == method);
    }
    arms.iter().position(|a| a.method == method && a.levels.len() == 1 && a.levels[0] == (f, level.clone()))
}

/// Every factor's summary on `metric` (empty without a grid).
pub fn factor_summaries(study: &Study, results: &Results, metric: &Metric, terms: &Terms) -> Vec<FactorSummary> {
    let Some(grid) = &study.grid else { return Vec::new() };
    let arms = study.arms();
    let mut out = Vec::new();
    for (f, factor) in grid.factors.iter().enumerate() {
        let methods: Vec<&String> = study.methods.iter().filter(|m| factor.applies_to(m)).collect();
        let curves = methods
            .iter()
            .map(|m| FactorCurve {
                method: m.to_string(),
                points: factor
                    .levels
                    .iter()
                    .filter_map(|level| {
                        let ai = arm_index(study, &arms, grid, m, f, level)?;
                        let v = results.values(ai, metric);
                        Some(LevelStats {
                            level: factor.level_label(level),
                            arm: arms[ai].label.clone(),
                            n: v.len(),
                            mean: (!v.is_empty()).then(|| mean(&v)),
                            ci: (!v.is_empty()).then(|| metric.interval(&v)),
                        })
                    })
                    .collect(),
            })
            .collect();
        let mut contrasts = Vec::new();
        if let Some(reference) = study.reference.as_ref().filter(|r| factor.applies_to(r)) {
            if factor.applies_to(&study.proposed) && *reference != study.proposed {
                let diff_at = |level: &toml::Value, k: u64| {
                    let (p, r) = (
                        arm_index(study, &arms, grid, &study.proposed, f, level)?,
                        arm_index(study, &arms, grid, reference, f, level)?,
                    );
                    let (x, y) = (results.values(p, metric), results.values(r, metric));
                    (!x.is_empty() && !y.is_empty()).then(|| compare(&x, &y, *terms, k))
                };
                let at_default = diff_at(&factor.default, 0).map(|c| c.difference);
                for (k, level) in factor.levels.iter().enumerate() {
                    let result = diff_at(level, (f * 100 + k) as u64);
                    let same_order = match (result.as_ref().map(|c| c.difference), at_default) {
                        (Some(d), Some(d0)) if d != 0.0 && d0 != 0.0 => Some((d > 0.0) == (d0 > 0.0)),
                        _ => None,
                    };
                    contrasts.push(LevelContrast {
                        level: factor.level_label(level),
                        default: *level == factor.default,
                        result,
                        same_order,
                    });
                }
            }
        }
        out.push(FactorSummary {
            name: factor.name.clone(),
            key: factor.key.clone(),
            default: factor.level_label(&factor.default),
            curves,
            contrasts,
        });
    }
    out
}
