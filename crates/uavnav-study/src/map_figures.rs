//! Maps and flights drawn with plotters: the top view of a map (obstacles
//! shaded by height, start, goal region, workspace), optionally with
//! trajectories coloured by outcome, and the side view of 3D trajectories
//! (altitude against distance flown). Trajectories are drawn to the
//! millimetre, as a publication keeps them, and simplified below half a
//! pixel, so a figure from a slimmed publication equals one from the full
//! files.

use crate::error::{Result, StudyError};
use crate::figures::{render, report_svg};
use crate::precision::mm;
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

/// The vertices of a line worth drawing: those that `polyline::simplify`
/// keeps at half a pixel, in the pixels `to_px` maps them to.
fn drawn(points: Vec<(f64, f64)>, to_px: impl Fn(&(f64, f64)) -> (i32, i32)) -> Vec<(f64, f64)> {
    let pixels: Vec<(f64, f64)> = points.iter().map(&to_px).map(|(x, y)| (f64::from(x), f64::from(y))).collect();
    crate::polyline::simplify(&pixels, 0.5).into_iter().map(|i| points[i]).collect()
}

/// A primitive's footprint as a polygon; circles get about one vertex per
/// `VERTEX_PX` pixels of circumference (6 to 28), so a map of a thousand small
/// trees stays a small SVG without a visible change.
fn outline(p: &Primitive, px_per_m: f64) -> Vec<(f64, f64)> {
    const VERTEX_PX: f64 = 4.0;
    let circle = |c: DVec2, r: f64| {
        let n = (std::f64::consts::TAU * r * px_per_m / VERTEX_PX).ceil().clamp(6.0, 28.0) as usize;
        (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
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
    render(path, (900, 900), &|r| draw_top(r, scene, tracks, title), &|r| draw_top(r, scene, tracks, title))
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
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| StudyError::Figure(format!("drawing failed: {err:?}"));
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
    let px_per_m = f64::from(chart.plotting_area().dim_in_pixel().0) / (w.x[1] - w.x[0]);
    let area = chart.plotting_area().clone();
    for o in order {
        let c = height_colour(o.top(), h_max);
        let shape = outline(o, px_per_m);
        // A footprint thinner than a pixel in x or y fills nothing: skip it.
        let px: Vec<(i32, i32)> = shape.iter().map(|p| area.map_coordinate(p)).collect();
        if px.iter().all(|p| p.0 == px[0].0) || px.iter().all(|p| p.1 == px[0].1) {
            continue;
        }
        chart.draw_series(std::iter::once(Polygon::new(shape, c.filled()))).map_err(e)?;
    }

    // Movers: where each is at time 0, and the path its centre follows.
    let mover = RGBColor(230, 140, 30);
    for m in &scene.movers {
        let a = m.shape.aabb();
        let c = (a.min + a.max) * 0.5;
        let pts: Vec<(f64, f64)> = match m.path {
            uavnav_sim::geometry::Path::Shuttle { displacement: d, .. } => vec![(c.x, c.y), (c.x + d.x, c.y + d.y)],
            uavnav_sim::geometry::Path::Orbit { center, .. } => {
                let r = c.truncate() - center;
                (0..=72)
                    .map(|i| {
                        let p = center + glam::DVec2::from_angle(i as f64 / 72.0 * std::f64::consts::TAU).rotate(r);
                        (p.x, p.y)
                    })
                    .collect()
            }
        };
        chart.draw_series(std::iter::once(PathElement::new(pts, mover.stroke_width(1)))).map_err(e)?;
        chart.draw_series(std::iter::once(Polygon::new(outline(&m.at(0.0), px_per_m), mover.filled()))).map_err(e)?;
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
        let pts = drawn(t.points.iter().map(|p| (mm(p[0]), mm(p[1]))).collect(), |p| area.map_coordinate(p));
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

/// Colour of an episode outcome in trajectory figures.
pub fn outcome_colour(o: uavnav_sim::Outcome) -> RGBColor {
    match o {
        uavnav_sim::Outcome::Success => RGBColor(30, 150, 60),
        uavnav_sim::Outcome::Collision => RGBColor(210, 40, 40),
        uavnav_sim::Outcome::OutOfBounds => RGBColor(240, 150, 20),
        _ => RGBColor(120, 120, 120),
    }
}

/// Altitude against distance flown (the side view of 3D trajectories).
pub fn side_view(tracks: &[Track], ceiling: f64, title: &str, path: &Path) -> Result<()> {
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        tracks: &[Track],
        ceiling: f64,
        title: &str,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let e = |err: DrawingAreaErrorKind<DB::ErrorType>| StudyError::Figure(format!("drawing failed: {err:?}"));
        root.fill(&WHITE).map_err(e)?;
        let along = |t: &Track| -> Vec<(f64, f64)> {
            // To the millimetre, as a publication keeps trajectories.
            let points: Vec<[f64; 3]> = t.points.iter().map(|p| p.map(mm)).collect();
            let mut s = 0.0;
            let mut out = Vec::with_capacity(points.len());
            for (i, p) in points.iter().enumerate() {
                if i > 0 {
                    let q = points[i - 1];
                    s += ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
                }
                out.push((s, p[2]));
            }
            out
        };
        let s_max = tracks.iter().map(|t| along(t).last().map_or(0.0, |p| p.0)).fold(1.0, f64::max);
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(0.0..s_max, 0.0..ceiling)
            .map_err(e)?;
        chart.configure_mesh().x_desc("distance flown (m)").y_desc("altitude (m)").draw().map_err(e)?;
        let area = chart.plotting_area().clone();
        for t in tracks {
            let pts = drawn(along(t), |p| area.map_coordinate(p));
            chart.draw_series(LineSeries::new(pts, t.colour.stroke_width(2))).map_err(e)?;
        }
        Ok(())
    }
    let stem = path.with_extension("");
    report_svg(&stem, (1100, 450), &|r| draw(r, tracks, ceiling, title))
}
