//! A study's numbers, computed once from its run directories: per metric
//! (declared primary first) each method's mean, interval, IQM and per-seed
//! values, the study's comparisons (default against default), and its
//! grid's factors (`grid_summary.rs`). `report.md`, `report.json` and the
//! CSV tables are all written from this one record (`report.rs`).

use crate::compare::{compare, holm, Comparison};
use crate::grid_summary::{factor_summaries, FactorSummary};
use crate::interval::Interval;
use crate::metric::Metric;
use crate::results::Results;
use crate::stats::{iqm, mean};
use crate::study::Study;
use serde::Serialize;

/// The version of `report.json`'s layout (2: per-metric `grid`, and the
/// metrics `success_length`, `spl`, `late_success`; 3: `conditions` and
/// `controllers`).
pub const FORMAT_VERSION: u32 = 3;

/// One comparison of a study on one metric: the two methods and the result
/// (`None` when either has no finished run).
#[derive(Clone, Debug, Serialize)]
pub struct Compared {
    pub method: String,
    pub against: String,
    pub result: Option<Comparison>,
}

/// The study's comparisons on `metric`, Holm-adjusted as one family.
pub fn comparisons(study: &Study, results: &Results, metric: &Metric) -> Vec<Compared> {
    let index = |m: &str| study.methods.iter().position(|x| x == m).expect("comparisons name study methods");
    let mut out: Vec<Compared> = study
        .comparisons()
        .into_iter()
        .enumerate()
        .map(|(k, (method, against))| {
            let (x, y) = (results.values(index(&method), metric), results.values(index(&against), metric));
            let result = (!x.is_empty() && !y.is_empty()).then(|| compare(&x, &y, metric.higher_is_better, k as u64));
            Compared { method, against, result }
        })
        .collect();
    let p: Vec<f64> = out.iter().filter_map(|c| c.result.as_ref().map(|r| r.p)).collect();
    let mut adjusted = holm(&p).into_iter();
    for r in out.iter_mut().filter_map(|c| c.result.as_mut()) {
        r.p_holm = adjusted.next().unwrap_or(f64::NAN);
    }
    out
}

/// One method's values of one metric.
#[derive(Clone, Debug, Serialize)]
pub struct MethodStats {
    pub method: String,
    /// Finished seeds.
    pub n: usize,
    /// `None` without a finished seed (and then the rest are too).
    pub mean: Option<f64>,
    pub ci: Option<Interval>,
    pub iqm: Option<f64>,
    /// Seed by seed, `None` where the run has not finished.
    pub per_seed: Vec<Option<f64>>,
    /// The paper's single-seed value, where its text gives one.
    pub paper: Option<f64>,
}

/// One metric of the study: every method's values and the comparisons.
#[derive(Clone, Debug, Serialize)]
pub struct MetricSummary {
    pub key: &'static str,
    pub title: &'static str,
    pub primary: bool,
    pub higher_is_better: bool,
    pub methods: Vec<MethodStats>,
    pub comparisons: Vec<Compared>,
    /// The grid's factors, each as curves over its levels (empty without a grid).
    pub grid: Vec<FactorSummary>,
}

/// Everything the report shows, as `report.json` holds it.
#[derive(Clone, Debug, Serialize)]
pub struct StudySummary {
    pub format_version: u32,
    pub study: String,
    pub scenario: String,
    pub seeds: u64,
    pub steps: u64,
    pub proposed: String,
    pub reference: Option<String>,
    pub missing: Vec<String>,
    pub metrics: Vec<MetricSummary>,
    /// The declared test conditions on the primary metric (`conditions.rs`).
    pub conditions: Vec<crate::conditions::ConditionSummary>,
    /// The declared classical controllers (`controllers.rs`).
    pub controllers: Vec<crate::controllers::ControllerSummary>,
}

impl StudySummary {
    /// The summary of a study's results, with its conditions' and
    /// controllers' (computed from their own files, `conditions.rs` and
    /// `controllers.rs`).
    pub fn compute(
        study: &Study,
        results: &Results,
        conditions: Vec<crate::conditions::ConditionSummary>,
        controllers: Vec<crate::controllers::ControllerSummary>,
    ) -> Self {
        let (primary, secondary) = study.metrics();
        let metrics = std::iter::once((primary, true))
            .chain(secondary.into_iter().map(|m| (m, false)))
            .map(|(metric, is_primary)| MetricSummary {
                key: metric.key,
                title: metric.title,
                primary: is_primary,
                higher_is_better: metric.higher_is_better,
                methods: study
                    .methods
                    .iter()
                    .enumerate()
                    .map(|(mi, m)| method_stats(study, results, mi, m, &metric))
                    .collect(),
                comparisons: comparisons(study, results, &metric),
                grid: factor_summaries(study, results, &metric),
            })
            .collect();
        StudySummary {
            format_version: FORMAT_VERSION,
            study: study.name.clone(),
            scenario: study.scenario.clone(),
            seeds: study.seeds,
            steps: study.steps,
            proposed: study.proposed.clone(),
            reference: study.reference.clone(),
            missing: results.missing.clone(),
            metrics,
            conditions,
            controllers,
        }
    }
}

fn method_stats(study: &Study, results: &Results, mi: usize, method: &str, metric: &Metric) -> MethodStats {
    let v = results.values(mi, metric);
    let paper = study.paper.get(method).and_then(|p| match metric.key {
        "success_rate" => p.success_rate,
        "collision_rate" => p.collision_rate,
        "avg_episode_length" => p.avg_episode_length,
        _ => None,
    });
    let some = !v.is_empty();
    MethodStats {
        method: method.to_string(),
        n: v.len(),
        mean: some.then(|| mean(&v)),
        ci: some.then(|| metric.interval(&v)),
        iqm: some.then(|| iqm(&v)),
        per_seed: results.per_seed(mi, metric),
        paper,
    }
}
