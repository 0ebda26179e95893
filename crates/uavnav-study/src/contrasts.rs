//! Each grid point against its method at the defaults — on the own test
//! (`summary.rs`, every metric) and under each test condition
//! (`conditions.rs`, the primary metric) — and the proposed method against
//! the reference at a factorial grid's cells beyond its one-at-a-time
//! slice: unrelated runs, so unpaired comparisons, and exploratory ones,
//! counted in the metric's family for Benjamini–Hochberg's q
//! (`multiplicity.rs`).

use crate::compare::{compare, Comparison, Terms};
use crate::metric::Metric;
use crate::study::Study;
use serde::Serialize;
use std::fmt::Write as _;

/// One arm against another (a grid point against its method at the
/// defaults): unrelated runs, so an unpaired comparison.
#[derive(Clone, Debug, Serialize)]
pub struct ArmContrast {
    pub arm: String,
    pub against: String,
    pub result: Option<Comparison>,
}

/// Every grid point against its method at the defaults, on the values
/// `values(arm index)` gives (the own test's, or a test condition's);
/// `seed` offsets the resampling. Empty without a grid.
pub fn arm_contrasts(study: &Study, values: impl Fn(usize) -> Vec<f64>, terms: &Terms, seed: u64) -> Vec<ArmContrast> {
    let arms = study.arms();
    arms.iter()
        .enumerate()
        .skip(study.methods.len())
        .map(|(ai, arm)| {
            let di = study.methods.iter().position(|m| *m == arm.method).expect("grid arms are of study methods");
            let (x, y) = (values(ai), values(di));
            ArmContrast {
                arm: arm.label.clone(),
                against: arms[di].label.clone(),
                result: (!x.is_empty() && !y.is_empty()).then(|| compare(&x, &y, *terms, seed + ai as u64)),
            }
        })
        .collect()
}

/// The proposed method against the reference at every cell of a factorial
/// grid outside its one-at-a-time slice (two or more factors off their
/// defaults; the slice's cells are the factors' own contrasts,
/// `grid_summary.rs`), where both methods have the cell. Empty otherwise.
pub fn cell_contrasts(study: &Study, values: impl Fn(usize) -> Vec<f64>, terms: &Terms) -> Vec<ArmContrast> {
    let Some(reference) = &study.reference else { return Vec::new() };
    let arms = study.arms();
    arms.iter()
        .enumerate()
        .filter(|(_, a)| a.method == study.proposed && a.levels.len() > 1)
        .filter_map(|(pi, p)| {
            let ri = arms.iter().position(|a| a.method == *reference && a.levels == p.levels)?;
            let (x, y) = (values(pi), values(ri));
            Some(ArmContrast {
                arm: p.label.clone(),
                against: arms[ri].label.clone(),
                result: (!x.is_empty() && !y.is_empty()).then(|| compare(&x, &y, *terms, 500 + pi as u64)),
            })
        })
        .collect()
}

/// A table of arm contrasts with p and q, after `intro`.
pub fn contrast_table(contrasts: &[ArmContrast], metric: &Metric, intro: &str, md: &mut String) {
    let _ = writeln!(md, "{intro}\n\n| arm − arm | difference [95% CI] | p | q |\n|---|---|---|---|");
    for k in contrasts {
        let name = format!("`{}` − `{}`", k.arm, k.against);
        match &k.result {
            Some(r) => {
                let f = |x: f64| metric.fmt(x);
                let (d, lo, hi) = (f(r.difference), f(r.difference_ci.lo), f(r.difference_ci.hi));
                let _ = writeln!(md, "| {name} | {d} [{lo}, {hi}] | {} | {:.3} |", r.p_shown(), r.q_bh);
            }
            None => {
                let _ = writeln!(md, "| {name} | no finished runs | | |");
            }
        }
    }
    md.push('\n');
}
