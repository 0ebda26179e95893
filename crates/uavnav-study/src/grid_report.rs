//! The grid's part of `report.md`: on the primary metric, each factor's
//! levels against each method with intervals, the proposed method's
//! difference to the reference at every level and whether their order is
//! the one at the defaults; and the factor figure. Every metric's grid
//! numbers are in `report.json` and `tables/grid.csv`.

use crate::contrasts::contrast_table;
use crate::error::Result;
use crate::factor_figure::factor_panels;
use crate::grid::Design;
use crate::metric::{self, Metric};
use crate::study::Study;
use crate::summary::StudySummary;
use std::fmt::Write as _;
use std::path::Path;

/// Appends the grid section to `md` and draws `figures/grid.svg`;
/// does nothing for a study without a grid.
pub fn write(dir: &Path, study: &Study, summary: &StudySummary, md: &mut String) -> Result<()> {
    let Some(grid) = &study.grid else { return Ok(()) };
    let Some(m) = summary.metrics.iter().find(|m| m.primary) else { return Ok(()) };
    let metric: Metric = metric::by_key(m.key).expect("summaries hold known metrics");
    let design = match grid.design {
        Design::OneAtATime => "one factor at a time",
        Design::Factorial => "full factorial (shown here as its one-at-a-time slice; every cell is in report.json)",
    };
    let _ = writeln!(md, "## Grid: {design} ({}, primary)\n", m.title);
    let _ = writeln!(md, "Each factor's levels with every other setting at its default; the default level's runs are the methods' own, and every point has the study's {} seeds. The study's conclusions rest on the comparisons above (default against default); these curves show how much each setting matters. The differences below are exploratory: p is unadjusted and q is Benjamini–Hochberg's over the metric's exploratory family of {} contrasts (the proposed method against the reference at every non-default level and factorial cell, every grid point against its method's defaults{}), so reading every q ≤ 0.05 as a lead keeps the expected share of false leads at 5 %; picking the best level here and quoting its score would be biased upward (the same runs would select and score it): a chosen setting is retrained on fresh seeds before any claim. An order counts as resolved only where the difference's interval excludes 0.\n", study.seeds, m.exploratory, if summary.conditions.iter().any(|c| !c.contrasts.is_empty()) { ", and the same under each test condition" } else { "" });
    for f in &m.grid {
        let _ = writeln!(md, "### `{}` (`{}`, default {})\n", f.name, f.key, f.default);
        let mut head = String::from("| level |");
        let mut rule = String::from("|---|");
        for c in &f.curves {
            let _ = write!(head, " `{}` |", c.method);
            rule.push_str("---|");
        }
        let contrast = !f.contrasts.is_empty();
        if contrast {
            let reference = study.reference.as_deref().unwrap_or("");
            let _ = write!(head, " `{}` − `{reference}` [95% CI] | p | q | order as at the default |", study.proposed);
            rule.push_str("---|---|---|---|");
        }
        let _ = writeln!(md, "{head}\n{rule}");
        let levels: Vec<String> =
            f.curves.first().map(|c| c.points.iter().map(|p| p.level.clone()).collect()).unwrap_or_default();
        for (i, level) in levels.iter().enumerate() {
            let mark = if *level == f.default { " (default)" } else { "" };
            let _ = write!(md, "| {level}{mark} |");
            for c in &f.curves {
                match c.points.get(i).and_then(|p| Some((p.mean?, p.ci?, p.n))) {
                    Some((mean, ci, n)) => {
                        let _ = write!(
                            md,
                            " {} [{}, {}] (n={n}) |",
                            metric.fmt(mean),
                            metric.fmt(ci.lo),
                            metric.fmt(ci.hi)
                        );
                    }
                    None => md.push_str(" no finished run |"),
                }
            }
            if let Some(k) = f.contrasts.get(i).filter(|_| contrast) {
                match &k.result {
                    Some(r) => {
                        let order = match k.same_order {
                            Some(true) => "same",
                            Some(false) => "reversed",
                            None => "—",
                        };
                        let q = if k.default { "(declared)".to_string() } else { format!("{:.3}", r.q_bh) };
                        let _ = write!(
                            md,
                            " {} [{}, {}] | {} | {q} | {order} |",
                            metric.fmt(r.difference),
                            metric.fmt(r.difference_ci.lo),
                            metric.fmt(r.difference_ci.hi),
                            r.p_shown()
                        );
                    }
                    None => md.push_str(" no finished runs | | | |"),
                }
            }
            md.push('\n');
        }
        md.push('\n');
    }
    if !m.cell_contrasts.is_empty() {
        let _ = writeln!(md, "### The proposed method against the reference at the other cells\n");
        let intro = format!(
            "The factorial's cells with two or more factors off their defaults; exploratory, q over the family of {}.",
            m.exploratory
        );
        contrast_table(&m.cell_contrasts, &metric, &intro, md);
    }
    if !m.arm_contrasts.is_empty() {
        let _ = writeln!(md, "### Each grid point against its method at the defaults\n");
        let intro = format!("Unrelated runs, so unpaired; exploratory, q over the family of {}.", m.exploratory);
        contrast_table(&m.arm_contrasts, &metric, &intro, md);
    }
    let fig = dir.join("figures");
    std::fs::create_dir_all(&fig).map_err(|e| crate::error::io(&fig, format!("cannot create: {e}")))?;
    let title = format!("{}: {} by factor (mean and 95% CI, {} seeds)", study.name, m.title, study.seeds);
    factor_panels(&m.grid, &study.methods, &title, &fig.join("grid"))?;
    let _ = writeln!(md, "![grid](figures/grid.svg)\n");
    Ok(())
}
