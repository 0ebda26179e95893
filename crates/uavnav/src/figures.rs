//! Figures drawn with plotters: the top view of a map (obstacles shaded by
//! height, start, goal region, workspace), optionally with trajectories.
//! The format follows the file name: `.svg` or `.png`.

use anyhow::{bail, Context, Result};
use glam::DVec2;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use uavnav_sim::geometry::Primitive;
use uavnav_sim::scene::{GoalSpec, Scene};

/// A path flown over a map, drawn in `colour`.
pub struct Track<'a> {
    pub points: &'a [[f64; 3]],
    pub colour: RGBColor,
}

/// Height shading: light sand for low obstacles to dark slate for tall ones.
fn height_colour(h: f64, h_max: f64) -> RGBColor {
    let t = (h / h_max.max(1e-9)).clamp(0.0, 1.0);
    let (a, b) = ((222.0, 205.0, 160.0), (40.0, 52.0, 80.0));
    let lerp = |x: f64, y: f64| (x + (y - x) * t) as u8;
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

fn outline(p: &Primitive) -> Vec<(f64, f64)> {
    let circle = |c: DVec2, r: f64| {
        (0..28)
            .map(|i| {
                let a = i as f64 / 28.0 * std::f64::consts::TAU;
                (c.x + r * a.cos(), c.y + r * a.sin())
            })
            .collect()
    };
    match p {
        Primitive::Box(b) => b.corners_xy().iter().map(|c| (c.x, c.y)).collect(),
        Primitive::Cylinder(c) => circle(c.center, c.radius),
        Primitive::Sphere(s) => circle(s.center.truncate(), s.radius),
    }
}

/// Draws the top view of `scene` with `tracks` into `path` (.svg or .png).
pub fn top_view(scene: &Scene, tracks: &[Track], title: &str, path: &Path) -> Result<()> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let size = (900, 900);
    match ext {
        "svg" => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            draw_top(&root, scene, tracks, title)?;
            root.present().with_context(|| format!("cannot write {}", path.display()))?;
        }
        "png" => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw_top(&root, scene, tracks, title)?;
            root.present().with_context(|| format!("cannot write {}", path.display()))?;
        }
        _ => bail!("--out {}: unknown figure format `{ext}`; allowed are .svg and .png", path.display()),
    }
    Ok(())
}

fn draw_top<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    scene: &Scene,
    tracks: &[Track],
    title: &str,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("drawing failed: {err:?}");
    root.fill(&WHITE).map_err(e)?;
    let w = scene.workspace;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(44)
        .build_cartesian_2d(w.x[0]..w.x[1], w.y[0]..w.y[1])
        .map_err(e)?;
    chart.configure_mesh().x_desc("x (m)").y_desc("y (m)").light_line_style(WHITE.mix(0.0)).draw().map_err(e)?;

    let h_max = scene.obstacles.iter().map(|o| o.top()).fold(1.0, f64::max);
    let mut order: Vec<&Primitive> = scene.obstacles.iter().collect();
    order.sort_by(|a, b| a.top().total_cmp(&b.top()));
    for o in order {
        let c = height_colour(o.top(), h_max);
        chart.draw_series(std::iter::once(Polygon::new(outline(o), c.filled()))).map_err(e)?;
    }

    // The goal region: where goals are drawn, with the accept radius around it.
    let s = scene.start;
    let goal_style = ShapeStyle { color: RGBColor(30, 140, 60).to_rgba(), filled: false, stroke_width: 2 };
    match scene.goal {
        GoalSpec::Ring { radius, .. } => {
            let pts: Vec<_> = (0..=120)
                .map(|i| {
                    let a = i as f64 / 120.0 * std::f64::consts::TAU;
                    (s.x + radius * a.cos(), s.y + radius * a.sin())
                })
                .collect();
            chart.draw_series(std::iter::once(PathElement::new(pts, goal_style))).map_err(e)?;
        }
        GoalSpec::SquareBoundary { half, .. } => {
            let pts = vec![
                (s.x - half, s.y - half),
                (s.x + half, s.y - half),
                (s.x + half, s.y + half),
                (s.x - half, s.y + half),
                (s.x - half, s.y - half),
            ];
            chart.draw_series(std::iter::once(PathElement::new(pts, goal_style))).map_err(e)?;
        }
        GoalSpec::Fixed { position } => {
            chart.draw_series(std::iter::once(Circle::new((position.x, position.y), 6, goal_style))).map_err(e)?;
        }
    }
    for t in tracks {
        let pts: Vec<(f64, f64)> = t.points.iter().map(|p| (p[0], p[1])).collect();
        if let Some(&end) = pts.last() {
            chart.draw_series(std::iter::once(PathElement::new(pts, t.colour.stroke_width(2)))).map_err(e)?;
            chart.draw_series(std::iter::once(Cross::new(end, 5, t.colour.stroke_width(2)))).map_err(e)?;
        }
    }
    chart
        .draw_series(std::iter::once(TriangleMarker::new((s.x, s.y), 9, RGBColor(200, 30, 30).filled())))
        .map_err(e)?;
    Ok(())
}
