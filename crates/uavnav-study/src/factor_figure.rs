//! The grid's figure: one panel per factor, its levels along x (in the
//! study file's order, as categories) and each method's mean with its 95 %
//! interval as a line with whiskers; the default level is marked.

use crate::error::{Result, StudyError};
use crate::figures::{category_label, report_svg, PALETTE};
use crate::grid_summary::FactorSummary;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Panels side by side: two, or one across the whole width.
fn columns(factors: usize) -> usize {
    if factors == 1 {
        1
    } else {
        2
    }
}

/// Draws `stem.svg` for the factors of one metric.
pub fn factor_panels(factors: &[FactorSummary], methods: &[String], title: &str, stem: &Path) -> Result<()> {
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        factors: &[FactorSummary],
        methods: &[String],
        title: &str,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let e = |err: DrawingAreaErrorKind<DB::ErrorType>| StudyError::Figure(format!("drawing failed: {err:?}"));
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
        let cols = columns(factors.len());
        let rows = factors.len().div_ceil(cols);
        for (area, f) in root.split_evenly((rows, cols)).iter().zip(factors) {
            let levels: Vec<String> =
                f.curves.first().map(|c| c.points.iter().map(|p| p.level.clone()).collect()).unwrap_or_default();
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for p in f.curves.iter().flat_map(|c| &c.points) {
                if let Some(ci) = p.ci {
                    lo = lo.min(ci.lo);
                    hi = hi.max(ci.hi);
                }
            }
            if !lo.is_finite() {
                (lo, hi) = (0.0, 1.0);
            }
            let pad = ((hi - lo) * 0.08).max(0.02 * hi.abs().max(1.0));
            let n = levels.len().max(1);
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{} ({}; default {})", f.name, f.key, f.default), ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(50)
                .build_cartesian_2d(-0.5..(n as f64 - 0.5), (lo - pad)..(hi + pad))
                .map_err(e)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(n)
                .x_label_formatter(&|x| category_label(&levels, *x))
                .draw()
                .map_err(e)?;
            let shift = |k: usize| 0.06 * (k as f64 - (f.curves.len() as f64 - 1.0) / 2.0);
            for (k, c) in f.curves.iter().enumerate() {
                let mi = methods.iter().position(|m| *m == c.method).unwrap_or(k);
                let colour = PALETTE[mi % PALETTE.len()];
                let pts: Vec<(f64, f64, f64, f64)> = c
                    .points
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| Some((i as f64 + shift(k), p.mean?, p.ci?.lo, p.ci?.hi)))
                    .collect();
                chart
                    .draw_series(LineSeries::new(pts.iter().map(|p| (p.0, p.1)), colour.stroke_width(2)))
                    .map_err(e)?
                    .label(&c.method)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3)));
                for &(x, m, l, h) in &pts {
                    chart
                        .draw_series(std::iter::once(PathElement::new(vec![(x, l), (x, h)], colour.stroke_width(2))))
                        .map_err(e)?;
                    chart.draw_series(std::iter::once(Circle::new((x, m), 4, colour.filled()))).map_err(e)?;
                }
                // The default level, hollow.
                if let Some(i) = levels.iter().position(|l| *l == f.default) {
                    if let Some(p) = pts.iter().find(|p| (p.0 - shift(k) - i as f64).abs() < 1e-9) {
                        chart.draw_series(std::iter::once(Circle::new((p.0, p.1), 7, BLACK))).map_err(e)?;
                    }
                }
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
    let height = 120 + 380 * factors.len().div_ceil(columns(factors.len())) as u32;
    report_svg(stem, (1300, height), &|r| draw(r, factors, methods, title))
}
