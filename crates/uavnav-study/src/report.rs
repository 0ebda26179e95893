//! The statistical report of a study directory (`uavnav report DIR`),
//! built from its run directories alone: per metric (the declared primary
//! one first), the mean with a 95 % interval over seeds, the IQM and the
//! per-seed values beside the paper's single-seed numbers; then the
//! study's comparisons (`Study::comparisons`), each with the difference of
//! means and its interval, permutation and Holm-adjusted p-values, the
//! probability of improvement with its interval, and what the seeds could
//! resolve (`power.rs`).

use crate::error::{io, Result};
use crate::figures::{self, Bar, Curve, Track, PALETTE};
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

/// Writes `DIR/report.md`, `DIR/report.json`, `DIR/tables/*.csv` and
/// `DIR/figures/` from the study's run directories; returns the numbers.
pub fn build(dir: &Path) -> Result<StudySummary> {
    let study = Study::read(dir)?;
    let results = Results::read(dir, &study)?;
    let primary = study.metrics().0;
    let tested = crate::conditions::read(dir, &study)?;
    let conditions = crate::conditions::summarize(&study, &results, &tested, &primary);
    let controllers = crate::controllers::summarize(&study, dir)?;
    let summary = StudySummary::compute(&study, &results, conditions, controllers);
    let mut md = markdown(dir, &study, &summary);
    crate::grid_report::write(dir, &study, &summary, &mut md)?;
    crate::conditions::write(&summary.conditions, &primary, &mut md);
    crate::controllers::write(&study, &summary.controllers, &mut md);
    draw_figures(dir, &study, &results, &mut md)?;
    crate::conditions::figure(dir, &study, &results, &tested, &summary.controllers, &primary, &mut md)?;
    write(&dir.join("report.md"), md.as_bytes())?;
    let json = serde_json::to_string_pretty(&summary).expect("the summary serialises");
    write(&dir.join("report.json"), json.as_bytes())?;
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
    let _ = writeln!(md, "Built by `uavnav report {}` from the run directories alone; every number is also in `report.json` and `tables/*.csv`. Each value is one run's result on the fixed test episodes shared by all methods (seeds from 1000000). The study declared its primary metric, **{primary}**, before any run; the others are secondary. Intervals are 95 % intervals of the mean over seeds: Student's t below 10 seeds, the studentized bootstrap from 10, which hold their level on simulated populations like ours where the percentile bootstrap does not (`docs/statistics.md`). IQM is the interquartile mean. The paper's column is its own single-seed AirSim result.\n", dir.display());
    if !summary.missing.is_empty() {
        let _ = writeln!(
            md,
            "**Missing runs** (not finished, left out of every statistic): {}.\n",
            summary.missing.join(", ")
        );
    }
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
    let _ = writeln!(md, "The study's comparisons: {who}. Seed k of two methods are unrelated runs, so each method's seeds are resampled on their own and no episodes are pooled. Difference: mean of the first minus mean of the second, with a 95 % studentized-bootstrap interval (Welch's standard error). p: two-sided permutation test of the difference of means (exact up to 200 000 splits; with 5 seeds a side it cannot go below 2/252 = 0.008). Holm: adjusted across the comparisons of that metric, so that the chance of any false claim among them stays at the level read. P(improvement): the probability that a run of the first beats a run of the second (ties half; rliable's definition), with a 95 % percentile-bootstrap interval. Detectable: the smallest difference a two-sided t-test at α = {ALPHA} detects with {:.0} % power at these seed counts and the observed spread; the last two columns are the seeds per method that differences of 0.05 and 0.10 would need. A non-significant difference below the detectable one is not evidence of no difference.\n", POWER * 100.0);
    for m in &summary.metrics {
        let metric: Metric = metric::by_key(m.key).expect("summaries hold known metrics");
        let _ = writeln!(md, "### {} ({})\n", m.title, role(m.primary));
        let _ = writeln!(md, "| comparison | difference [95% CI] | p | Holm p | P(improvement) [95% CI] | detectable (80 %) | seeds for 0.05 | seeds for 0.10 |\n|---|---|---|---|---|---|---|---|");
        for c in &m.comparisons {
            let name = format!("`{}` − `{}`", c.method, c.against);
            let Some(r) = &c.result else {
                let _ = writeln!(md, "| {name} | no finished runs | | | | | | |");
                continue;
            };
            let f = |x: f64| metric.fmt(x);
            let _ = writeln!(
                md,
                "| {name} | {} [{}, {}] | {:.3} | {:.3} | {:.2} [{:.2}, {:.2}] | {} | {} | {} |",
                f(r.difference),
                f(r.difference_ci.lo),
                f(r.difference_ci.hi),
                r.p,
                r.p_holm,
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
        let tracks: Vec<Track> =
            shown.iter().map(|e| Track { points: &e.trajectory, colour: figures::outcome_colour(e.outcome) }).collect();
        let stem = fig.join(format!("trajectories_{m}"));
        let caption = format!("{m} (seed {seed}): first {} test episodes", shown.len());
        figures::top_view(&scene, &tracks, &caption, &stem.with_extension("svg"))?;
        let _ = write!(md, "![{m} trajectories](figures/trajectories_{m}.svg)");
        if three_d {
            let side = fig.join(format!("trajectories_{m}_side.svg"));
            figures::side_view(&tracks, scene.workspace.z[1], &format!("{m} (seed {seed}): altitude"), &side)?;
            let _ = write!(md, " ![{m} altitude](figures/trajectories_{m}_side.svg)");
        }
        md.push_str("\n\n");
    }
    Ok(())
}
