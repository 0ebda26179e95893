//! The statistical report of a study directory (`uavnav report DIR`),
//! built from its run directories alone: per metric (the declared primary
//! one first), the mean with a 95 % interval over seeds, the IQM and the
//! per-seed values beside the paper's single-seed numbers; then the
//! study's comparisons (`Study::comparisons`), each with the difference of
//! means and its interval, permutation and Holm-adjusted p-values, the
//! probability of improvement with its interval, and what the seeds could
//! resolve (`power.rs`).

use crate::equivalence;
use crate::error::{io, Result};
use crate::figures::{self, Bar, Curve, PALETTE};
use crate::map_figures::{self, Track};
use crate::metric::{self, Metric};
use crate::power::{ALPHA, POWER};
use crate::results::Results;
use crate::stats::mean;
use crate::study::Study;
use crate::summary::StudySummary;
use std::fmt::Write as _;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;
use uavnav_sim::rollout::Episode;

fn read_episodes(run: &Path) -> Result<Vec<Episode>> {
    Ok(RunDir::new(run).read_test_episodes()?)
}

fn seeds(n: Option<usize>) -> String {
    n.map_or("—".into(), |n| n.to_string())
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    uavnav_sim::scene::file::write_atomic(path, bytes).map_err(|e| io(path, format!("cannot write: {e}")))
}

/// A study directory read and summarised: what every output of the
/// report is written from.
pub struct Analysis {
    pub study: Study,
    pub results: Results,
    /// The test conditions' results, `[condition][arm][seed]`.
    pub tested: Vec<Vec<Vec<Option<crate::metric::RunResult>>>>,
    pub summary: StudySummary,
}

/// Reads a study directory and computes its numbers, writing nothing.
pub fn analyse(dir: &Path) -> Result<Analysis> {
    let study = Study::read(dir)?;
    let results = Results::read(dir, &study)?;
    let primary = study.metrics().0;
    let tested = crate::conditions::read(dir, &study)?;
    let terms = crate::summary::terms(&study, &results, &primary, false);
    let conditions = crate::conditions::summarize(&study, &results, &tested, &primary, &terms);
    let controllers = crate::controllers::summarize(&study, dir)?;
    let shared = crate::shared::find(dir, &study)?;
    let summary = StudySummary::compute(&study, &results, conditions, controllers, shared);
    Ok(Analysis { study, results, tested, summary })
}

/// `report.json`'s text for a summary.
pub fn json(summary: &StudySummary) -> String {
    serde_json::to_string_pretty(summary).expect("the summary serialises")
}

/// Writes `DIR/report.md`, `DIR/report.json`, `DIR/tables/*.csv` and
/// `DIR/figures/` from the study's run directories; returns the numbers.
pub fn build(dir: &Path) -> Result<StudySummary> {
    let Analysis { study, results, tested, summary } = analyse(dir)?;
    let primary = study.metrics().0;
    let mut md = markdown(dir, &study, &summary);
    crate::grid_report::write(dir, &study, &summary, &mut md)?;
    let family = summary.metrics.iter().find(|m| m.primary).map_or(0, |m| m.exploratory);
    crate::conditions::write(&summary.conditions, &primary, family, &mut md);
    crate::controllers::write(&study, &summary.controllers, &mut md);
    draw_figures(dir, &study, &results, &mut md)?;
    crate::conditions::figure(dir, &study, &results, &tested, &summary.controllers, &primary, &mut md)?;
    write(&dir.join("report.md"), md.as_bytes())?;
    write(&dir.join("report.json"), json(&summary).as_bytes())?;
    crate::tables::write_all(&dir.join("tables"), &summary)?;
    Ok(summary)
}

/// `report.md` up to the figures.
fn markdown(dir: &Path, study: &Study, summary: &StudySummary) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# {}: {} methods on {}, {} seeds × {} steps\n",
        study.name,
        study.methods.len(),
        study.scenario,
        study.seeds,
        study.steps
    );
    let primary = summary.metrics.iter().find(|m| m.primary).map_or("", |m| m.title);
    let n = study.seeds as usize;
    let pivot = if n < crate::interval::BOOTSTRAP_FROM { "Student's t" } else { "the studentized bootstrap" };
    let intervals = format!(
        "{pivot} widened by κ = {:.2}, the factor calibrated for {n} seeds on nh-center's own seeds (unwidened, \
         intervals covered 0.91–0.92 of them at 10 and 20 seeds: a collapsed seed is missing from most samples)",
        crate::interval::width_factor(n)
    );
    let _ = writeln!(md, "Built by `uavnav report {}` from the run directories alone; every number is also in `report.json` and `tables/*.csv`. Each value is one run's result on the fixed test episodes shared by all methods (seeds from 1000000). The study declared its primary metric, **{primary}**, before any run; the others are secondary. Intervals are 95 % intervals of the mean over seeds, {intervals} (`docs/statistics.md`). IQM is the interquartile mean. The paper's column is its own single-seed AirSim result.\n", dir.display());
    if !summary.missing.is_empty() {
        let _ = writeln!(
            md,
            "**Missing runs** (not finished, left out of every statistic): {}.\n",
            summary.missing.join(", ")
        );
    }
    verdicts(study, summary, &mut md);
    shared_runs(summary, &mut md);
    let role = |primary: bool| if primary { "primary" } else { "secondary" };
    for m in &summary.metrics {
        let metric: Metric = metric::by_key(m.key).expect("summaries hold known metrics");
        let better = if m.higher_is_better { "higher" } else { "lower" };
        let _ = writeln!(md, "## {} ({}; {better} is better)\n", m.title, role(m.primary));
        if m.key == "avg_episode_length" {
            let _ = writeln!(md, "Collisions end episodes early too: read lengths together with the success rate.\n");
        }
        let _ = writeln!(md, "| method | mean [95% CI] | IQM | per seed | paper (1 seed) |\n|---|---|---|---|---|");
        for s in &m.methods {
            let paper = s.paper.map_or("—".to_string(), |x| metric.fmt(x));
            let (Some(mean), Some(ci), Some(iqm)) = (s.mean, s.ci, s.iqm) else {
                let _ = writeln!(md, "| `{}` | no finished run | | | {paper} |", s.method);
                continue;
            };
            let per_seed: Vec<String> = s.per_seed.iter().map(|v| v.map_or("–".into(), |v| metric.fmt(v))).collect();
            let (f, name) = (|x| metric.fmt(x), &s.method);
            let _ = writeln!(
                md,
                "| `{name}` | {} [{}, {}] | {} | {} | {paper} |",
                f(mean),
                f(ci.lo),
                f(ci.hi),
                f(iqm),
                per_seed.join(", ")
            );
        }
        md.push('\n');
    }

    let _ = writeln!(md, "## Comparisons\n");
    let who = match &study.reference {
        Some(r) => {
            format!(
                "every method against the reference `{r}`, and the proposed `{}` against every other",
                study.proposed
            )
        }
        None => format!("the proposed `{}` against every other method", study.proposed),
    };
    let _ = writeln!(md, "The study's comparisons: {who}. Seed k of two methods are unrelated runs, so each method's seeds are resampled on their own and no episodes are pooled. Difference: mean of the first minus mean of the second, with its 95 % interval (Welch's t below 10 seeds a side, the studentized bootstrap with Welch's standard error from 10) and the 90 % interval of the same kind, which the two one-sided tests of equivalence read. p: two-sided permutation test of the difference of means, on the integer counts where the metric is a share of the test episodes — exact up to 200 000 splits (with 5 seeds a side it cannot go below 2/252 = 0.008), else 10⁶ random splits, its Monte Carlo error shown after ±. Holm: adjusted across the comparisons of that metric, so that the chance of any false claim among them stays at the level read. Verdict and ≈ within: as above; ≈ within is the smallest margin at which the data show equivalence. P(improvement): the probability that a run of the first beats a run of the second (ties half; rliable's definition), with a 95 % BCa interval (rliable's percentile interval is short below 20 seeds). Detectable: the smallest difference a two-sided t-test at α = {ALPHA} detects with {:.0} % power at these seed counts and the observed spread; the last two columns are the seeds per method that differences of 0.05 and 0.10 would need. A non-significant difference below the detectable one is not evidence of no difference.\n", POWER * 100.0);
    for m in &summary.metrics {
        let metric: Metric = metric::by_key(m.key).expect("summaries hold known metrics");
        let _ = writeln!(md, "### {} ({})\n", m.title, role(m.primary));
        let _ = writeln!(md, "| comparison | difference [95% CI] | 90% CI | p | Holm p | verdict | ≈ within | P(improvement) [95% CI] | detectable (80 %) | seeds for 0.05 | seeds for 0.10 |\n|---|---|---|---|---|---|---|---|---|---|---|");
        for c in &m.comparisons {
            let name = format!("`{}` − `{}`", c.method, c.against);
            let Some(r) = &c.result else {
                let _ = writeln!(md, "| {name} | no finished runs | | | | | | | | | |");
                continue;
            };
            let f = |x: f64| metric.fmt(x);
            let verdict = c.verdict.map_or(String::new(), |v| equivalence::label(v, r.margin, &metric));
            let _ = writeln!(
                md,
                "| {name} | {} [{}, {}] | [{}, {}] | {} | {} | {verdict} | {} | {:.2} [{:.2}, {:.2}] | {} | {} | {} |",
                f(r.difference),
                f(r.difference_ci.lo),
                f(r.difference_ci.hi),
                f(r.difference_ci90.lo),
                f(r.difference_ci90.hi),
                r.p_shown(),
                crate::compare::fmt_p(r.p_holm),
                f(r.equivalent_within),
                r.improvement,
                r.improvement_ci.lo,
                r.improvement_ci.hi,
                f(r.detectable),
                seeds(r.seeds_for_005),
                seeds(r.seeds_for_010)
            );
        }
        md.push('\n');
    }
    md
}

/// The runs shared with the studies beside this one, per arm.
fn shared_runs(summary: &StudySummary, md: &mut String) {
    if summary.shared.is_empty() {
        return;
    }
    let _ = writeln!(md, "## Shared runs\n");
    let _ = writeln!(md, "{} of this study's runs are byte for byte runs of the studies beside it (same method, seed, settings and model; every one is listed in `report.json`'s `shared`). They are not independent replications: a claim that cites this study and one of those must not count them twice.\n", summary.shared.len());
    for (arm, n, studies) in crate::shared::by_arm(&summary.shared) {
        let _ = writeln!(md, "- `{arm}`: {n} runs, also in {}", studies.into_iter().collect::<Vec<_>>().join(", "));
    }
    md.push('\n');
}

/// The report's verdicts: each declared comparison on every metric with a
/// margin, and on the primary metric always, in the sentence generated from
/// its numbers (`equivalence.rs`).
fn verdicts(study: &Study, summary: &StudySummary, md: &mut String) {
    let _ = writeln!(md, "## Verdicts\n");
    let margins: Vec<String> = summary
        .metrics
        .iter()
        .filter_map(|m| Some(format!("{} ±{}", m.key, metric::by_key(m.key)?.fmt(m.margin?))))
        .collect();
    let declared = match &study.equivalence {
        None => "The study declares no margin of equivalence, so no comparison can be shown equivalent; each is *different* or *not shown different*.".to_string(),
        Some(e) => format!(
            "Margins of equivalence: {}, declared {}.",
            margins.join(", "),
            if e.declared_after_runs {
                "after the runs had been seen (the study was published before margins existed): read the verdicts at them as after the fact, and the smallest margin shown as the data's own answer"
            } else {
                "in the study file before any run"
            }
        ),
    };
    let _ = writeln!(md, "Each declared comparison gets one of four verdicts by the rules of `docs/statistics.md`: *different* (Holm-adjusted permutation p < 0.05), *equivalent within ±m* (the two one-sided tests at α = 0.05: the 90 % interval lies inside ±m), *different but within ±m* (both), or *neither*. {declared} These sentences are generated from `report.json`'s numbers.\n");
    for m in summary.metrics.iter().filter(|m| m.primary || m.margin.is_some()) {
        for c in &m.comparisons {
            if let Some(s) = &c.sentence {
                let _ = writeln!(md, "- {s}");
            }
        }
    }
    md.push('\n');
}

/// The evaluation curves of one run: (step, success, collision, length, normalized return).
fn read_evals(run: &Path) -> Result<Vec<[f64; 5]>> {
    Ok(RunDir::new(run)
        .read_evals()?
        .iter()
        .map(|e| [e.step as f64, e.success_rate, e.collision_rate, e.avg_episode_length, e.normalized_return])
        .collect())
}

/// Training curves with CI bands, bar charts of the test metrics, and test
/// trajectories over the map; links are appended to the report.
fn draw_figures(dir: &Path, study: &Study, results: &Results, md: &mut String) -> Result<()> {
    let fig = dir.join("figures");
    std::fs::create_dir_all(&fig).map_err(|e| io(&fig, format!("cannot create: {e}")))?;
    let names = ["Success rate", "Collision rate", "Episode length", "Normalized return"];
    let mut curve_panels: Vec<(String, Vec<Curve>)> = names.iter().map(|n| (n.to_string(), Vec::new())).collect();
    let mut bar_panels: Vec<(String, Vec<Bar>)> = names.iter().map(|n| (n.to_string(), Vec::new())).collect();
    for (mi, m) in study.methods.iter().enumerate() {
        let colour = PALETTE[mi % PALETTE.len()];
        let runs: Vec<Vec<[f64; 5]>> = (0..study.seeds)
            .filter(|&s| results.finished(mi, s as usize))
            .map(|s| read_evals(&study.run_dir(dir, m, s)))
            .collect::<Result<_>>()?;
        let n_points = runs.iter().map(Vec::len).min().unwrap_or(0);
        for (k, (_, curves)) in curve_panels.iter_mut().enumerate() {
            let mut c =
                Curve { label: m.clone(), colour, x: Vec::new(), mean: Vec::new(), lo: Vec::new(), hi: Vec::new() };
            for j in 0..n_points {
                let v: Vec<f64> = runs.iter().map(|r| r[j][k + 1]).collect();
                let ci = crate::metric::METRICS[k].interval(&v);
                c.x.push(runs[0][j][0]);
                c.mean.push(mean(&v));
                c.lo.push(ci.lo);
                c.hi.push(ci.hi);
            }
            if n_points > 0 {
                curves.push(c);
            }
        }
        for (k, (_, bars)) in bar_panels.iter_mut().enumerate() {
            let metric = &crate::metric::METRICS[k];
            let v = results.values(mi, metric);
            if !v.is_empty() {
                let ci = metric.interval(&v);
                bars.push(Bar { label: m.clone(), colour, mean: mean(&v), lo: ci.lo, hi: ci.hi });
            }
        }
    }
    let title = format!("{} on {} ({} seeds, mean and 95% CI)", study.name, study.scenario, study.seeds);
    figures::curve_panels(&curve_panels, &format!("Training: {title}"), &fig.join("training_curves"))?;
    figures::bar_panels(&bar_panels, &format!("Test: {title}"), &fig.join("test_metrics"))?;
    let _ = writeln!(md, "\n## Figures\n");
    let _ =
        writeln!(md, "![training curves](figures/training_curves.svg)\n\n![test metrics](figures/test_metrics.svg)\n");

    // Trajectories of each method's first finished seed over the map, coloured
    // by outcome (green success, red collision, orange out of bounds, grey timeout).
    let Ok(cfg) = uavnav_sim::ScenarioConfig::resolve(&study.scenario) else { return Ok(()) };
    let scene = cfg.scene(cfg.map.seed)?;
    let three_d = cfg.task.mode == uavnav_sim::task::Mode::ThreeD;
    for (mi, m) in study.methods.iter().enumerate() {
        let Some(seed) = (0..study.seeds).find(|&s| results.finished(mi, s as usize)) else { continue };
        let episodes = read_episodes(&study.run_dir(dir, m, seed))?;
        let shown: Vec<&Episode> = episodes.iter().take(12).collect();
        let tracks: Vec<Track> = shown
            .iter()
            .map(|e| Track { points: &e.trajectory, colour: map_figures::outcome_colour(e.outcome) })
            .collect();
        let stem = fig.join(format!("trajectories_{m}"));
        let caption = format!("{m} (seed {seed}): first {} test episodes", shown.len());
        map_figures::top_view(&scene, &tracks, &caption, &stem.with_extension("svg"))?;
        let _ = write!(md, "![{m} trajectories](figures/trajectories_{m}.svg)");
        if three_d {
            let side = fig.join(format!("trajectories_{m}_side.svg"));
            map_figures::side_view(&tracks, scene.workspace.z[1], &format!("{m} (seed {seed}): altitude"), &side)?;
            let _ = write!(md, " ![{m} altitude](figures/trajectories_{m}_side.svg)");
        }
        md.push_str("\n\n");
    }
    Ok(())
}
