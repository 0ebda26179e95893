//! The statistical report of a study directory (`uavnav report DIR`),
//! built from its run directories alone: per metric, mean with a 95%
//! bootstrap interval over seeds, IQM and per-seed values beside the paper's
//! single-seed numbers; the probability that the proposed method beats each
//! baseline; and a paired comparison on the shared test episodes.

use crate::error::{io, Result, StudyError};
use crate::figures::{self, Bar, Curve, Track, PALETTE};
use crate::stats::{bootstrap_ci, iqm, mean, probability_of_improvement};
use crate::study::Study;
use std::fmt::Write as _;
use std::path::Path;
use uavnav_rl::run_dir::RunDir;
use uavnav_sim::rollout::{Episode, Summary};
use uavnav_sim::Outcome;

/// A reported metric: its name, how to read it from a `Summary`, and
/// whether higher is better.
type Metric = (&'static str, fn(&Summary) -> f64, bool);

const METRICS: [Metric; 4] = [
    ("Success rate", |s| s.success_rate, true),
    ("Collision rate", |s| s.collision_rate, false),
    ("Average episode length", |s| s.avg_episode_length, false),
    ("Normalized return", |s| s.normalized_return, true),
];

fn read_summary(run: &Path) -> Result<Option<Summary>> {
    Ok(RunDir::new(run).read_test()?.map(|t| t.summary))
}

fn read_episodes(run: &Path) -> Result<Vec<Episode>> {
    Ok(RunDir::new(run).read_test_episodes()?)
}

fn fmt(x: f64, length: bool) -> String {
    if length {
        format!("{x:.1}")
    } else {
        format!("{x:.3}")
    }
}

/// Writes `DIR/report.md` and `DIR/figures/` from the study's run directories.
pub fn build(dir: &Path) -> Result<()> {
    let study = Study::read(dir)?;
    // summaries[m][s]
    let mut summaries: Vec<Vec<Option<Summary>>> = Vec::new();
    let mut missing = Vec::new();
    for m in &study.methods {
        let mut row = Vec::new();
        for s in 0..study.seeds {
            let r = read_summary(&study.run_dir(dir, m, s))?;
            if r.is_none() {
                missing.push(format!("{m}/seed{s}"));
            }
            row.push(r);
        }
        summaries.push(row);
    }
    let values = |mi: usize, f: fn(&Summary) -> f64| -> Vec<f64> { summaries[mi].iter().flatten().map(f).collect() };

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
    let _ = writeln!(md, "Built by `uavnav report {}` from the run directories alone. Each value is one run's result on the fixed test episodes shared by all methods (seeds from 1000000); intervals are 95% percentile-bootstrap intervals of the mean over seeds (exact enumeration for ≤ 6 seeds); IQM is the interquartile mean. The paper's column is its own single-seed AirSim result.\n", dir.display());
    if !missing.is_empty() {
        let _ = writeln!(md, "**Missing runs** (not finished, left out of every statistic): {}.\n", missing.join(", "));
    }
    for (name, f, higher) in METRICS {
        let length = name.starts_with("Average");
        let _ = writeln!(md, "## {name} ({} is better)\n", if higher { "higher" } else { "lower" });
        if length {
            let _ = writeln!(md, "Collisions end episodes early too: read lengths together with the success rate.\n");
        }
        let _ = writeln!(md, "| method | mean [95% CI] | IQM | per seed | paper (1 seed) |\n|---|---|---|---|---|");
        for (mi, m) in study.methods.iter().enumerate() {
            let v = values(mi, f);
            let paper = study.paper.get(m).and_then(|p| match name {
                "Success rate" => p.success_rate,
                "Collision rate" => p.collision_rate,
                "Average episode length" => p.avg_episode_length,
                _ => None,
            });
            let paper = paper.map_or("—".to_string(), |x| fmt(x, length));
            if v.is_empty() {
                let _ = writeln!(md, "| `{m}` | no finished run | | | {paper} |");
                continue;
            }
            let (lo, hi) = bootstrap_ci(&v);
            let per_seed: Vec<String> =
                summaries[mi].iter().map(|s| s.as_ref().map_or("–".into(), |s| fmt(f(s), length))).collect();
            let _ = writeln!(
                md,
                "| `{m}` | {} [{}, {}] | {} | {} | {paper} |",
                fmt(mean(&v), length),
                fmt(lo, length),
                fmt(hi, length),
                fmt(iqm(&v), length),
                per_seed.join(", ")
            );
        }
        md.push('\n');
    }

    let p = study.methods.iter().position(|m| *m == study.proposed).expect("validated: proposed is a method");
    let _ = writeln!(md, "## Probability that `{}` beats each baseline\n", study.proposed);
    let _ = writeln!(md, "P(X > Y) + ½ P(X = Y) over pairs of runs (the Mann–Whitney statistic as rliable defines it); 0.5 means no difference, and with few seeds values near 0.5 say nothing either way.\n");
    let _ = writeln!(
        md,
        "| baseline | success rate | collision rate | episode length | normalized return |\n|---|---|---|---|---|"
    );
    for (mi, m) in study.methods.iter().enumerate() {
        if mi == p {
            continue;
        }
        let cells: Vec<String> = METRICS
            .iter()
            .map(|(_, f, higher)| {
                let (x, y) = (values(p, *f), values(mi, *f));
                if x.is_empty() || y.is_empty() {
                    "—".into()
                } else {
                    format!("{:.2}", probability_of_improvement(&x, &y, *higher))
                }
            })
            .collect();
        let _ = writeln!(md, "| `{m}` | {} |", cells.join(" | "));
    }

    let _ = writeln!(md, "\n## Paired comparison on the shared test episodes\n");
    let _ = writeln!(md, "Test episode i of seed s of `{}` against the same episode (same start, goal and map) of the same seed of each baseline, pooled over seeds.\n", study.proposed);
    let _ = writeln!(
        md,
        "| baseline | pairs | both succeed | only `{}` | only baseline | neither |\n|---|---|---|---|---|---|",
        study.proposed
    );
    for (mi, m) in study.methods.iter().enumerate() {
        if mi == p {
            continue;
        }
        let (mut n, mut both, mut only_p, mut only_b, mut neither) = (0, 0, 0, 0, 0);
        for s in 0..study.seeds {
            let (rp, rb) = (study.run_dir(dir, &study.proposed, s), study.run_dir(dir, m, s));
            if summaries[p][s as usize].is_none() || summaries[mi][s as usize].is_none() {
                continue;
            }
            let (ep, eb) = (read_episodes(&rp)?, read_episodes(&rb)?);
            for (a, b) in ep.iter().zip(&eb) {
                if a.seed != b.seed {
                    return Err(StudyError::Invalid(format!(
                        "{} and {}: test episodes differ (seed {} vs {})",
                        rp.display(),
                        rb.display(),
                        a.seed,
                        b.seed
                    )));
                }
                n += 1;
                match (a.outcome == Outcome::Success, b.outcome == Outcome::Success) {
                    (true, true) => both += 1,
                    (true, false) => only_p += 1,
                    (false, true) => only_b += 1,
                    (false, false) => neither += 1,
                }
            }
        }
        let _ = writeln!(md, "| `{m}` | {n} | {both} | {only_p} | {only_b} | {neither} |");
    }
    draw_figures(dir, &study, &summaries, &mut md)?;
    let path = dir.join("report.md");
    uavnav_sim::scene::file::write_atomic(&path, md.as_bytes()).map_err(|e| io(&path, format!("cannot write: {e}")))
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
fn draw_figures(dir: &Path, study: &Study, summaries: &[Vec<Option<Summary>>], md: &mut String) -> Result<()> {
    let fig = dir.join("figures");
    std::fs::create_dir_all(&fig).map_err(|e| io(&fig, format!("cannot create: {e}")))?;
    let names = ["Success rate", "Collision rate", "Episode length", "Normalized return"];
    let mut curve_panels: Vec<(String, Vec<Curve>)> = names.iter().map(|n| (n.to_string(), Vec::new())).collect();
    let mut bar_panels: Vec<(String, Vec<Bar>)> = names.iter().map(|n| (n.to_string(), Vec::new())).collect();
    for (mi, m) in study.methods.iter().enumerate() {
        let colour = PALETTE[mi % PALETTE.len()];
        let runs: Vec<Vec<[f64; 5]>> = (0..study.seeds)
            .filter(|&s| summaries[mi][s as usize].is_some())
            .map(|s| read_evals(&study.run_dir(dir, m, s)))
            .collect::<Result<_>>()?;
        let n_points = runs.iter().map(Vec::len).min().unwrap_or(0);
        for (k, (_, curves)) in curve_panels.iter_mut().enumerate() {
            let mut c =
                Curve { label: m.clone(), colour, x: Vec::new(), mean: Vec::new(), lo: Vec::new(), hi: Vec::new() };
            for j in 0..n_points {
                let v: Vec<f64> = runs.iter().map(|r| r[j][k + 1]).collect();
                let (lo, hi) = bootstrap_ci(&v);
                c.x.push(runs[0][j][0]);
                c.mean.push(mean(&v));
                c.lo.push(lo);
                c.hi.push(hi);
            }
            if n_points > 0 {
                curves.push(c);
            }
        }
        for (k, (_, bars)) in bar_panels.iter_mut().enumerate() {
            let v: Vec<f64> = summaries[mi].iter().flatten().map(METRICS[k].1).collect();
            if !v.is_empty() {
                let (lo, hi) = bootstrap_ci(&v);
                bars.push(Bar { label: m.clone(), colour, mean: mean(&v), lo, hi });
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
        let Some(seed) = (0..study.seeds).find(|&s| summaries[mi][s as usize].is_some()) else { continue };
        let episodes = read_episodes(&study.run_dir(dir, m, seed))?;
        let shown: Vec<&Episode> = episodes.iter().take(12).collect();
        let tracks: Vec<Track> =
            shown.iter().map(|e| Track { points: &e.trajectory, colour: figures::outcome_colour(e.outcome) }).collect();
        let stem = fig.join(format!("trajectories_{m}"));
        let caption = format!("{m} (seed {seed}): first {} test episodes", shown.len());
        figures::top_view(&scene, &tracks, &caption, &stem.with_extension("svg"))?;
        figures::top_view(&scene, &tracks, &caption, &stem.with_extension("png"))?;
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
