//! What a declared comparison shows, in one of four verdicts, and the
//! sentence the report prints for it — generated from the numbers, so that
//! no prose can say more than they do (`docs/statistics.md`, "Verdicts"):
//!
//! - *different*: the Holm-adjusted permutation p is below α = 0.05;
//! - *equivalent within ±m*: the two one-sided tests at α = 0.05 reject
//!   |δ| ≥ m, i.e. the 90 % interval of the kind the report prints lies
//!   inside (−m, m), for the margin m the study declared for the metric;
//! - *different but within ±m*: both (a difference too small to matter);
//! - *neither*: the data show neither.
//!
//! Without a declared margin there is no equivalence claim, only
//! *different* or *neither*. Always given: the smallest margin at which the
//! data would show equivalence, so that a reader with another margin in
//! mind can apply it.

use crate::compare::{fmt_p, Comparison};
use crate::metric::Metric;
use crate::power::ALPHA;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Different,
    Equivalent,
    DifferentButEquivalent,
    Neither,
}

/// A verdict as `report.json` and the tables spell it.
pub fn name(v: Verdict) -> &'static str {
    match v {
        Verdict::Different => "different",
        Verdict::Equivalent => "equivalent",
        Verdict::DifferentButEquivalent => "different_but_equivalent",
        Verdict::Neither => "neither",
    }
}

/// A verdict as the report's tables print it, at margin `m`.
pub fn label(v: Verdict, m: Option<f64>, metric: &Metric) -> String {
    let within = m.map_or(String::new(), |m| format!(" ±{}", metric.fmt(m)));
    match (v, m) {
        (Verdict::Different, _) => "different".into(),
        (Verdict::Equivalent, _) => format!("equivalent within{within}"),
        (Verdict::DifferentButEquivalent, _) => format!("different but within{within}"),
        (Verdict::Neither, Some(_)) => "neither".into(),
        (Verdict::Neither, None) => "not shown different".into(),
    }
}

/// The verdict of a declared comparison whose `p_holm` is set, at the
/// margin `c.margin` (none declared: no equivalence claim).
pub fn verdict(c: &Comparison) -> Verdict {
    let different = c.p_holm < ALPHA;
    let equivalent = c.margin.is_some_and(|m| -m < c.difference_ci90.lo && c.difference_ci90.hi < m);
    match (different, equivalent) {
        (true, true) => Verdict::DifferentButEquivalent,
        (true, false) => Verdict::Different,
        (false, true) => Verdict::Equivalent,
        (false, false) => Verdict::Neither,
    }
}

/// A signed difference as the report prints it: `+0.005`, `−0.250`.
fn signed(metric: &Metric, x: f64) -> String {
    let s = metric.fmt(x.abs());
    // No sign on a value that prints as zero.
    let shown_nonzero = s.chars().any(|c| c.is_ascii_digit() && c != '0');
    match (shown_nonzero, x < 0.0) {
        (false, _) => s,
        (true, true) => format!("−{s}"),
        (true, false) => format!("+{s}"),
    }
}

/// The report's sentence for `method` − `against` on `metric`: the
/// difference with its 95 % interval and Holm's p, the verdict, the 90 %
/// interval with the TOST p where a margin is declared, and the smallest
/// margin shown.
pub fn sentence(method: &str, against: &str, metric: &Metric, c: &Comparison, v: Verdict) -> String {
    let f = |x: f64| metric.fmt(x);
    let head = format!(
        "`{method}` − `{against}`, {}: {} [95 % CI {}, {}], Holm p {}",
        metric.title.to_lowercase(),
        signed(metric, c.difference),
        signed(metric, c.difference_ci.lo),
        signed(metric, c.difference_ci.hi),
        fmt_p(c.p_holm)
    );
    let better = (c.difference > 0.0) == metric.higher_is_better;
    let who = if better { format!("`{method}` is better") } else { format!("`{against}` is better") };
    let tost = |m: f64| {
        format!(
            "90 % CI {}, {}, TOST p {:.3} at ±{}",
            signed(metric, c.difference_ci90.lo),
            signed(metric, c.difference_ci90.hi),
            c.tost_p.unwrap_or(f64::NAN),
            f(m)
        )
    };
    let smallest = format!("equivalence would need a margin above ±{}", f(c.equivalent_within));
    match (v, c.margin) {
        (Verdict::Different, Some(m)) => {
            format!("{head} → **different** ({who}); not within ±{} ({}); {smallest}.", f(m), tost(m))
        }
        (Verdict::Different | Verdict::DifferentButEquivalent, None) => {
            format!("{head} → **different** ({who}); no margin declared; {smallest}.")
        }
        (Verdict::DifferentButEquivalent, Some(m)) => {
            format!("{head} → **different but within ±{}** ({who}, by less than the margin; {}).", f(m), tost(m))
        }
        (Verdict::Equivalent, Some(m)) => format!(
            "{head} → **equivalent within ±{}** ({}); it holds for any margin above ±{}.",
            f(m),
            tost(m),
            f(c.equivalent_within)
        ),
        (Verdict::Neither, Some(m)) => {
            format!("{head} → **neither** shown different nor equivalent within ±{} ({}); {smallest}.", f(m), tost(m))
        }
        (Verdict::Neither | Verdict::Equivalent, None) => {
            format!("{head} → **not shown different**; no margin declared, so no equivalence claim; {smallest}.")
        }
    }
}
