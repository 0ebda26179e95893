//! A study's numbers, computed once from its run directories: per metric
//! (declared primary first) each method's mean, interval, IQM and per-seed
//! values, the study's comparisons (default against default), and its
//! grid's factors (`grid_summary.rs`). `report.md`, `report.json` and the
//! CSV tables are all written from this one record (`report.rs`).

use crate::compare::{compare, Comparison, Terms};
use crate::contrasts::{arm_contrasts, cell_contrasts, ArmContrast};
use crate::equivalence::{self, Verdict};
use crate::grid_summary::{factor_summaries, FactorSummary};
use crate::interval::Interval;
use crate::metric::Metric;
use crate::multiplicity::{benjamini_hochberg, holm};
use crate::results::Results;
use crate::stats::{iqm, mean};
use crate::study::Study;
use serde::Serialize;

/// The version of `report.json`'s layout (2: per-metric `grid`, and the
/// metrics `success_length`, `spl`, `late_success`; 3: `conditions` and
/// `controllers`; 4: comparisons' 90 % intervals, margins, TOST p,
/// verdicts and sentences, the permutation p's Monte Carlo error,
/// exploratory families with Benjamini–Hochberg q, and shared runs; 5:
/// intervals from 10 seeds widened, and `widths`, the factors).
pub const FORMAT_VERSION: u32 = 5;

/// The factors the study's intervals were widened by at its seed count
/// (`interval::width_factor`, `compare::difference_width_factor`); a
/// method with fewer finished seeds takes its own count's.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Widths {
    pub mean: f64,
    pub difference: f64,
}

/// One comparison of a study on one metric: the two methods and the result
/// (`None` when either has no finished run).
#[derive(Clone, Debug, Serialize)]
pub struct Compared {
    pub method: String,
    pub against: String,
    pub result: Option<Comparison>,
    /// What the comparison shows (`equivalence.rs`), and the report's
    /// sentence for it, generated from these numbers.
    pub verdict: Option<Verdict>,
    pub sentence: Option<String>,
}

/// The terms of a comparison on `metric` in this study; `declared` takes
/// the study's margin (exploratory contrasts carry none).
pub fn terms(study: &Study, results: &Results, metric: &Metric, declared: bool) -> Terms {
    Terms {
        higher_is_better: metric.higher_is_better,
        episodes: if metric.counted { results.test_episodes() } else { None },
        margin: if declared { study.margin(metric.key) } else { None },
    }
}

/// The study's declared comparisons on `metric`, Holm-adjusted as one
/// family, each with its verdict and sentence.
pub fn comparisons(study: &Study, results: &Results, metric: &Metric) -> Vec<Compared> {
    let index = |m: &str| study.methods.iter().position(|x| x == m).expect("comparisons name study methods");
    let terms = terms(study, results, metric, true);
    let mut out: Vec<Compared> = study
        .comparisons()
        .into_iter()
        .enumerate()
        .map(|(k, (method, against))| {
            let (x, y) = (results.values(index(&method), metric), results.values(index(&against), metric));
            let result = (!x.is_empty() && !y.is_empty()).then(|| compare(&x, &y, terms, k as u64));
            Compared { method, against, result, verdict: None, sentence: None }
        })
        .collect();
    let p: Vec<f64> = out.iter().filter_map(|c| c.result.as_ref().map(|r| r.p)).collect();
    let mut adjusted = holm(&p).into_iter();
    for c in out.iter_mut() {
        let Some(r) = c.result.as_mut() else { continue };
        r.p_holm = adjusted.next().unwrap_or(f64::NAN);
        let v = equivalence::verdict(r);
        c.sentence = Some(equivalence::sentence(&c.method, &c.against, metric, r, v));
        c.verdict = Some(v);
    }
    out
}

/// Sets Benjamini–Hochberg's q on every exploratory contrast of one metric
/// (one family); returns the family's size.
pub fn control_exploratory<'a>(family: impl Iterator<Item = &'a mut Comparison>) -> usize {
    let family: Vec<&mut Comparison> = family.collect();
    let p: Vec<f64> = family.iter().map(|c| c.p).collect();
    for (c, q) in family.into_iter().zip(benjamini_hochberg(&p)) {
        c.q_bh = q;
    }
    p.len()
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
    /// Every grid point against its method at the defaults (exploratory;
    /// empty without a grid).
    pub arm_contrasts: Vec<ArmContrast>,
    /// The proposed method against the reference at a factorial grid's
    /// cells beyond the one-at-a-time slice (exploratory).
    pub cell_contrasts: Vec<ArmContrast>,
    /// The declared equivalence margin, if any.
    pub margin: Option<f64>,
    /// How many exploratory contrasts the metric's family has (the
    /// proposed method against the reference at the grid's levels other
    /// than the default and at its factorial cells, every grid point
    /// against its method's defaults and, on the primary metric, the same
    /// under each test condition), over which `q_bh` is computed.
    pub exploratory: usize,
}

/// Everything the report shows, as `report.json` holds it.
#[derive(Clone, Debug, Serialize)]
pub struct StudySummary {
    pub format_version: u32,
    pub study: String,
    pub scenario: String,
    pub seeds: u64,
    pub steps: u64,
    pub widths: Widths,
    pub proposed: String,
    pub reference: Option<String>,
    pub missing: Vec<String>,
    pub metrics: Vec<MetricSummary>,
    /// The declared test conditions on the primary metric (`conditions.rs`).
    pub conditions: Vec<crate::conditions::ConditionSummary>,
    /// The declared classical controllers (`controllers.rs`).
    pub controllers: Vec<crate::controllers::ControllerSummary>,
    /// The runs this study shares with the studies beside it (`shared.rs`).
    pub shared: Vec<crate::shared::SharedRun>,
}

impl StudySummary {
    /// The summary of a study's results, with its conditions' and
    /// controllers' (computed from their own files, `conditions.rs` and
    /// `controllers.rs`) and the runs it shares (`shared.rs`).
    pub fn compute(
        study: &Study,
        results: &Results,
        conditions: Vec<crate::conditions::ConditionSummary>,
        controllers: Vec<crate::controllers::ControllerSummary>,
        shared: Vec<crate::shared::SharedRun>,
    ) -> Self {
        let (primary, secondary) = study.metrics();
        let mut conditions = conditions;
        let mut metrics = Vec::new();
        for (metric, is_primary) in std::iter::once((primary, true)).chain(secondary.into_iter().map(|m| (m, false))) {
            let values = |ai: usize| results.values(ai, &metric);
            let exploratory = terms(study, results, &metric, false);
            let mut m = MetricSummary {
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
                grid: factor_summaries(study, results, &metric, &exploratory),
                arm_contrasts: arm_contrasts(study, values, &exploratory, 0),
                cell_contrasts: cell_contrasts(study, values, &exploratory),
                margin: study.margin(metric.key),
                exploratory: 0,
            };
            // The metric's exploratory family: the grid's level contrasts
            // (the default's is a declared comparison), the factorial
            // cells, the grid points against their defaults, and on the
            // primary metric the same under every test condition.
            let levels = m.grid.iter_mut().flat_map(|f| f.contrasts.iter_mut().filter(|c| !c.default));
            let own = levels
                .filter_map(|c| c.result.as_mut())
                .chain(m.cell_contrasts.iter_mut().filter_map(|c| c.result.as_mut()))
                .chain(m.arm_contrasts.iter_mut().filter_map(|c| c.result.as_mut()));
            m.exploratory = if is_primary {
                let under = conditions.iter_mut().flat_map(|c| c.contrasts.iter_mut());
                control_exploratory(own.chain(under.filter_map(|c| c.result.as_mut())))
            } else {
                control_exploratory(own)
            };
            metrics.push(m);
        }
        StudySummary {
            format_version: FORMAT_VERSION,
            study: study.name.clone(),
            scenario: study.scenario.clone(),
            seeds: study.seeds,
            steps: study.steps,
            widths: Widths {
                mean: crate::interval::width_factor(study.seeds as usize),
                difference: crate::compare::difference_width_factor(study.seeds as usize),
            },
            proposed: study.proposed.clone(),
            reference: study.reference.clone(),
            missing: results.missing.clone(),
            metrics,
            conditions,
            controllers,
            shared,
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
