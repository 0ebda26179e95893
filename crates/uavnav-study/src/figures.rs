//! Figures drawn with plotters, and what every figure shares: the embedded
//! font, rendering by file extension (`.svg`, or `.png` for maps), the
//! palette; here the report's charts (training curves with interval bands,
//! bars with whiskers). Maps and trajectories are in `map_figures.rs`.

use crate::error::{io, Result, StudyError};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// DejaVu Sans, the figures' only face (its licence beside it): embedded,
/// so drawing needs no font on the machine and no system font library.
const SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded face as "sans-serif", once per process.
fn fonts() -> Result<()> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, SANS).is_ok());
    if ok {
        Ok(())
    } else {
        Err(StudyError::Figure("the embedded DejaVu Sans font does not load".into()))
    }
}

/// Renders into `path`, SVG or PNG by its extension.
pub(crate) fn render(
    path: &Path,
    size: (u32, u32),
    draw_svg: &dyn Fn(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
    draw_png: &dyn Fn(&DrawingArea<BitMapBackend, Shift>) -> Result<()>,
) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "svg" => svg(path, size, draw_svg),
        "png" => {
            fonts()?;
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw_png(&root)?;
            root.present().map_err(|e| io(path, format!("cannot write: {e}")))
        }
        ext => Err(StudyError::Invalid(format!(
            "--out {}: unknown figure format `{ext}`; allowed are .svg and .png",
            path.display()
        ))),
    }
}

/// Renders into the SVG file `path`.
fn svg(path: &Path, size: (u32, u32), draw: &dyn Fn(&DrawingArea<SVGBackend, Shift>) -> Result<()>) -> Result<()> {
    fonts()?;
    let root = SVGBackend::new(path, size).into_drawing_area();
    draw(&root)?;
    root.present().map_err(|e| io(path, format!("cannot write: {e}")))
}

/// Colours for methods, in study order.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(214, 39, 40),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The label at `x` of an axis of categories at 0, 1, 2, …; none between them.
pub(crate) fn category_label(labels: &[String], x: f64) -> String {
    let i = x.round();
    match labels.get(i as usize) {
        Some(l) if (x - i).abs() < 1e-6 && i >= 0.0 => l.clone(),
        _ => String::new(),
    }
}

/// Draws a report's figure into `stem.svg`: reports keep one format (SVG:
/// vector, small, shown by browsers and GitHub; maps alone can also be
/// drawn as PNG, `uavnav scene show --out map.png`).
pub(crate) fn report_svg(
    stem: &Path,
    size: (u32, u32),
    draw: &dyn Fn(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
) -> Result<()> {
    svg(&stem.with_extension("svg"), size, draw)
}

/// One method's curve in one panel: x, mean and its interval at each x.
pub struct Curve {
    pub label: String,
    pub colour: RGBColor,
    pub x: Vec<f64>,
    pub mean: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
}

/// Four panels (as the paper's Figures 5 and 8) of curves with CI bands.
pub fn curve_panels(panels: &[(String, Vec<Curve>)], title: &str, stem: &Path) -> Result<()> {
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        panels: &[(String, Vec<Curve>)],
        title: &str,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let e = |err: DrawingAreaErrorKind<DB::ErrorType>| StudyError::Figure(format!("drawing failed: {err:?}"));
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
        for (area, (name, curves)) in root.split_evenly((2, 2)).iter().zip(panels) {
            let x_max = curves.iter().flat_map(|c| c.x.iter().copied()).fold(1.0, f64::max);
            let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for c in curves {
                for v in c.lo.iter().chain(&c.hi) {
                    y_lo = y_lo.min(*v);
                    y_hi = y_hi.max(*v);
                }
            }
            if !y_lo.is_finite() {
                (y_lo, y_hi) = (0.0, 1.0);
            }
            let pad = ((y_hi - y_lo) * 0.05).max(1e-3);
            let mut chart = ChartBuilder::on(area)
                .caption(name, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..x_max, (y_lo - pad)..(y_hi + pad))
                .map_err(e)?;
            chart
                .configure_mesh()
                .x_desc("env steps")
                .x_label_formatter(&|x| format!("{}k", (x / 1000.0).round()))
                .max_light_lines(2)
                .draw()
                .map_err(e)?;
            for c in curves {
                let mut band: Vec<(f64, f64)> = c.x.iter().zip(&c.hi).map(|(x, y)| (*x, *y)).collect();
                band.extend(c.x.iter().zip(&c.lo).rev().map(|(x, y)| (*x, *y)));
                chart.draw_series(std::iter::once(Polygon::new(band, c.colour.mix(0.18).filled()))).map_err(e)?;
                chart
                    .draw_series(LineSeries::new(
                        c.x.iter().zip(&c.mean).map(|(x, y)| (*x, *y)),
                        c.colour.stroke_width(2),
                    ))
                    .map_err(e)?
                    .label(&c.label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.colour.stroke_width(3)));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 12))
                .draw()
                .map_err(e)?;
        }
        Ok(())
    }
    report_svg(stem, (1300, 900), &|r| draw(r, panels, title))
}

/// One bar: label, colour, mean and interval.
pub struct Bar {
    pub label: String,
    pub colour: RGBColor,
    pub mean: f64,
    pub lo: f64,
    pub hi: f64,
}

/// Panels of bars with CI whiskers (as the paper's Figures 6 and 10).
pub fn bar_panels(panels: &[(String, Vec<Bar>)], title: &str, stem: &Path) -> Result<()> {
    fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, panels: &[(String, Vec<Bar>)], title: &str) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let e = |err: DrawingAreaErrorKind<DB::ErrorType>| StudyError::Figure(format!("drawing failed: {err:?}"));
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
        for (area, (name, bars)) in root.split_evenly((2, 2)).iter().zip(panels) {
            let y_hi = bars.iter().map(|b| b.hi.max(b.mean)).fold(0.0, f64::max);
            let y_lo = bars.iter().map(|b| b.lo.min(b.mean)).fold(0.0, f64::min);
            let pad = ((y_hi - y_lo) * 0.08).max(1e-3);
            let n = bars.len();
            let labels: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
            let mut chart = ChartBuilder::on(area)
                .caption(name, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(40)
                .y_label_area_size(50)
                .build_cartesian_2d(-0.5..(n as f64 - 0.5), (y_lo - pad.min(y_lo.abs()))..(y_hi + pad))
                .map_err(e)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(n)
                .x_label_formatter(&|x| category_label(&labels, *x))
                .draw()
                .map_err(e)?;
            for (i, b) in bars.iter().enumerate() {
                let x = i as f64;
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x - 0.35, 0.0), (x + 0.35, b.mean)],
                        b.colour.mix(0.8).filled(),
                    )))
                    .map_err(e)?;
                let whisker = vec![(x, b.lo), (x, b.hi)];
                chart.draw_series(std::iter::once(PathElement::new(whisker, BLACK.stroke_width(2)))).map_err(e)?;
                for y in [b.lo, b.hi] {
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![(x - 0.1, y), (x + 0.1, y)],
                            BLACK.stroke_width(2),
                        )))
                        .map_err(e)?;
                }
            }
        }
        Ok(())
    }
    report_svg(stem, (1300, 900), &|r| draw(r, panels, title))
}
