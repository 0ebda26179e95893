//! The report's tables as CSV (the `csv` crate), one file per table, for
//! users' own analysis: `summary.csv` (per metric and method), `seeds.csv`
//! (per metric, method and seed), `comparisons.csv`, and for a study with
//! a grid `grid.csv` (per metric, factor, level and method), with test
//! conditions `conditions.csv`, the grid points against their methods'
//! defaults `contrasts.csv`,
//! with controllers `controllers.csv`.

use crate::error::{io, Result};
use crate::summary::StudySummary;
use std::path::Path;

/// Writes the three tables into `dir` (created if needed).
pub fn write_all(dir: &Path, s: &StudySummary) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| io(dir, format!("cannot create: {e}")))?;
    let (num, count) = (cell::<f64>, cell::<usize>);
    let mut summary = vec![csv_row(&["metric", "role", "method", "n", "mean", "ci_lo", "ci_hi", "iqm", "paper"])];
    let mut seeds = vec![csv_row(&["metric", "method", "seed", "value"])];
    let mut comparisons = vec![csv_row(&[
        "metric",
        "role",
        "method",
        "against",
        "difference",
        "difference_ci_lo",
        "difference_ci_hi",
        "difference_ci90_lo",
        "difference_ci90_hi",
        "equivalent_within",
        "margin",
        "tost_p",
        "p",
        "p_mc_error",
        "p_holm",
        "verdict",
        "improvement",
        "improvement_ci_lo",
        "improvement_ci_hi",
        "detectable_80",
        "seeds_for_0.05",
        "seeds_for_0.10",
    ])];
    for m in &s.metrics {
        let role = if m.primary { "primary" } else { "secondary" };
        for ms in &m.methods {
            summary.push(csv_row(&[
                m.key,
                role,
                &ms.method,
                &ms.n.to_string(),
                &num(ms.mean),
                &num(ms.ci.map(|c| c.lo)),
                &num(ms.ci.map(|c| c.hi)),
                &num(ms.iqm),
                &num(ms.paper),
            ]));
            for (seed, v) in ms.per_seed.iter().enumerate() {
                seeds.push(csv_row(&[m.key, &ms.method, &seed.to_string(), &num(*v)]));
            }
        }
        for c in &m.comparisons {
            let r = c.result.as_ref();
            comparisons.push(csv_row(&[
                m.key,
                role,
                &c.method,
                &c.against,
                &num(r.map(|r| r.difference)),
                &num(r.map(|r| r.difference_ci.lo)),
                &num(r.map(|r| r.difference_ci.hi)),
                &num(r.map(|r| r.difference_ci90.lo)),
                &num(r.map(|r| r.difference_ci90.hi)),
                &num(r.map(|r| r.equivalent_within)),
                &num(r.and_then(|r| r.margin)),
                &num(r.and_then(|r| r.tost_p)),
                &num(r.map(|r| r.p)),
                &num(r.map(|r| r.p_mc_error)),
                &num(r.map(|r| r.p_holm)),
                &c.verdict.map_or(String::new(), |v| crate::equivalence::name(v).to_string()),
                &num(r.map(|r| r.improvement)),
                &num(r.map(|r| r.improvement_ci.lo)),
                &num(r.map(|r| r.improvement_ci.hi)),
                &num(r.map(|r| r.detectable)),
                &count(r.and_then(|r| r.seeds_for_005)),
                &count(r.and_then(|r| r.seeds_for_010)),
            ]));
        }
    }
    let mut tables = vec![("summary.csv", summary), ("seeds.csv", seeds), ("comparisons.csv", comparisons)];
    if s.metrics.iter().any(|m| !m.grid.is_empty()) {
        tables.push(("grid.csv", grid_rows(s)));
    }
    if !s.conditions.is_empty() {
        tables.push(("conditions.csv", condition_rows(s)));
    }
    if s.metrics.iter().any(|m| !m.arm_contrasts.is_empty()) {
        tables.push(("contrasts.csv", contrast_rows(s)));
    }
    if !s.controllers.is_empty() {
        tables.push(("controllers.csv", controller_rows(s)));
    }
    for (name, rows) in tables {
        let path = dir.join(name);
        let mut w = csv::Writer::from_writer(Vec::new());
        for row in rows {
            w.write_record(&row).map_err(|e| io(&path, format!("cannot write: {e}")))?;
        }
        let bytes = w.into_inner().map_err(|e| io(&path, format!("cannot write: {e}")))?;
        uavnav_sim::scene::file::write_atomic(&path, &bytes).map_err(|e| io(&path, format!("cannot write: {e}")))?;
    }
    Ok(())
}

/// One row per metric, factor, level and method; the proposed method's
/// rows also carry its difference to the reference at that level.
fn grid_rows(s: &StudySummary) -> Vec<Vec<String>> {
    let num = cell::<f64>;
    let mut rows = vec![csv_row(&[
        "metric",
        "role",
        "factor",
        "key",
        "level",
        "is_default",
        "method",
        "arm",
        "n",
        "mean",
        "ci_lo",
        "ci_hi",
        "difference_to_reference",
        "difference_ci_lo",
        "difference_ci_hi",
        "p",
        "q_bh",
        "same_order",
    ])];
    for m in &s.metrics {
        let role = if m.primary { "primary" } else { "secondary" };
        for f in &m.grid {
            for c in &f.curves {
                for (i, p) in c.points.iter().enumerate() {
                    let contrast = (c.method == s.proposed).then(|| f.contrasts.get(i)).flatten();
                    let r = contrast.and_then(|k| k.result.as_ref());
                    rows.push(csv_row(&[
                        m.key,
                        role,
                        &f.name,
                        &f.key,
                        &p.level,
                        &(p.level == f.default).to_string(),
                        &c.method,
                        &p.arm,
                        &p.n.to_string(),
                        &num(p.mean),
                        &num(p.ci.map(|c| c.lo)),
                        &num(p.ci.map(|c| c.hi)),
                        &num(r.map(|r| r.difference)),
                        &num(r.map(|r| r.difference_ci.lo)),
                        &num(r.map(|r| r.difference_ci.hi)),
                        &num(r.map(|r| r.p)),
                        &num(r.map(|r| r.q_bh).filter(|q| !q.is_nan())),
                        &contrast.and_then(|k| k.same_order).map_or(String::new(), |b| b.to_string()),
                    ]));
                }
            }
        }
    }
    rows
}

/// One row per condition and arm: nominal, under the condition, and the
/// paired change, each a mean with its interval.
fn condition_rows(s: &StudySummary) -> Vec<Vec<String>> {
    let mut rows = vec![csv_row(&[
        "condition",
        "metric",
        "arm",
        "seeds",
        "nominal",
        "nominal_ci_lo",
        "nominal_ci_hi",
        "under",
        "under_ci_lo",
        "under_ci_hi",
        "change",
        "change_ci_lo",
        "change_ci_hi",
    ])];
    for c in &s.conditions {
        for a in &c.arms {
            let mut row = csv_row(&[&c.name, c.metric, &a.arm, &a.seeds.to_string()]);
            for m in [&a.nominal, &a.under, &a.change] {
                row.extend([cell(m.map(|m| m.mean)), cell(m.map(|m| m.ci.lo)), cell(m.map(|m| m.ci.hi))]);
            }
            rows.push(row);
        }
    }
    rows
}

/// One row per metric, test (the own test, then each condition on the
/// primary metric) and grid point against its method's defaults: the
/// difference, its interval, p and Benjamini–Hochberg's q.
fn contrast_rows(s: &StudySummary) -> Vec<Vec<String>> {
    let mut rows = vec![csv_row(&["metric", "test", "arm", "against", "difference", "ci_lo", "ci_hi", "p", "q_bh"])];
    let own = s
        .metrics
        .iter()
        .flat_map(|m| m.cell_contrasts.iter().chain(&m.arm_contrasts).map(move |k| (m.key, "own test", k)));
    let under = s.conditions.iter().flat_map(|c| c.contrasts.iter().map(move |k| (c.metric, c.name.as_str(), k)));
    for (metric, test, k) in own.chain(under) {
        let r = k.result.as_ref();
        let mut row = csv_row(&[metric, test, &k.arm, &k.against]);
        row.extend([
            cell(r.map(|r| r.difference)),
            cell(r.map(|r| r.difference_ci.lo)),
            cell(r.map(|r| r.difference_ci.hi)),
            cell(r.map(|r| r.p)),
            cell(r.map(|r| r.q_bh)),
        ]);
        rows.push(row);
    }
    rows
}

/// One row per controller stand-in and condition ("own test" first).
fn controller_rows(s: &StudySummary) -> Vec<Vec<String>> {
    let mut rows = vec![csv_row(&["controller", "condition", "success_rate", "ci_lo", "ci_hi"])];
    for c in &s.controllers {
        for r in &c.results {
            rows.push(vec![
                c.name.clone(),
                r.condition.clone(),
                cell(r.success_rate),
                cell(r.ci.map(|i| i.lo)),
                cell(r.ci.map(|i| i.hi)),
            ]);
        }
    }
    rows
}

/// A value as a CSV cell: empty where there is none.
fn cell<T: ToString>(x: Option<T>) -> String {
    x.map_or(String::new(), |v| v.to_string())
}

fn csv_row(fields: &[&str]) -> Vec<String> {
    fields.iter().map(|f| f.to_string()).collect()
}
