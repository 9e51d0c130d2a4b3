//! Time plots of a run: one panel per entry of the scenario's `plot`, several columns on one
//! panel when the entry lists them, every axis labelled with its column's unit; drawn on any
//! plotters backend (SVG, or a bitmap for PNG).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::driver::Report;
use super::figure::FigureError;
use super::raster::{register_font, write_png, FAMILY};

/// Colours of the curves of one panel, in order.
pub(super) const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// The pixel size of the time plots of a report.
fn size(report: &Report) -> (u32, u32) {
    (900, 240 * report.plot.len().max(1) as u32)
}

/// Writes the time plots as SVG.
pub fn write_svg(report: &Report, path: &Path) -> Result<(), FigureError> {
    register_font();
    let root = SVGBackend::new(path, size(report)).into_drawing_area();
    draw_panels(&root, report).map_err(|e| FigureError::draw(path, e))?;
    root.present().map_err(|e| FigureError::draw(path, e))
}

/// Writes the time plots as PNG.
pub fn write_png_plot(report: &Report, path: &Path) -> Result<(), FigureError> {
    write_png(path, size(report), |root| {
        draw_panels(&root, report).map_err(|e| FigureError::draw(path, e))?;
        root.present().map_err(|e| FigureError::draw(path, e))
    })
}

/// A column's axis label: `theta [rad]`, or the name alone when its unit is unknown.
pub fn label(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name} [{unit}]")
    }
}

/// The label of several columns on one axis: `q1, q2 [m]` when they share a unit, each with
/// its own otherwise.
pub fn axis_label(names: &[&str], units: &[&str]) -> String {
    let shared = units.first().filter(|u| units.iter().all(|v| v == *u));
    match shared {
        Some(u) if names.len() > 1 => label(&names.join(", "), u),
        _ => names
            .iter()
            .zip(units)
            .map(|(n, u)| label(n, u))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// A tick label: at most six decimals, trailing zeros dropped, never `-0`.
pub(super) fn tick(v: &f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".to_string(),
        s => s.to_string(),
    }
}

/// The smallest interval holding `values`, padded by 5 % (or around a constant value).
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-12)
    };
    (lo - pad, hi + pad)
}

/// Draws every panel of the report's `plot` into `root`.
fn draw_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &Report,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let areas = root.split_evenly((report.plot.len().max(1), 1));
    let column = |n: &str| report.columns.iter().position(|c| c == n);
    let unit = |c: usize| report.units.get(c).map_or("", |u| u.as_str());
    for (panel, area) in report.plot.iter().zip(areas.iter()) {
        // (x column, y column) of each curve; `x:y` is a path, a plain name is against time.
        let curves: Vec<(usize, usize, &str)> = panel
            .iter()
            .filter_map(|name| {
                let (x, y) = name.split_once(':').unwrap_or(("t", name.as_str()));
                Some((column(x)?, column(y)?, name.as_str()))
            })
            .collect();
        let Some(&(xc, _, _)) = curves.first() else {
            continue;
        };
        let series: Vec<Vec<(f64, f64)>> = curves
            .iter()
            .map(|(x, y, _)| {
                report
                    .rows
                    .iter()
                    .map(|r| (r[*x], r[*y]))
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .collect()
            })
            .collect();
        let (x_lo, x_hi) = if xc == 0 {
            let t_max = report.rows.last().map_or(1.0, |r| r[0]);
            (0.0, t_max.max(f64::MIN_POSITIVE))
        } else {
            range(series.iter().flatten().map(|p| p.0))
        };
        let (lo, hi) = range(series.iter().flatten().map(|p| p.1));
        let y_names: Vec<&str> = curves
            .iter()
            .map(|(_, y, _)| report.columns[*y].as_str())
            .collect();
        let y_units: Vec<&str> = curves.iter().map(|(_, y, _)| unit(*y)).collect();
        let caption = panel.join(", ");
        let mut chart = ChartBuilder::on(area)
            .margin(8)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .caption(&caption, (FAMILY, 16))
            .build_cartesian_2d(x_lo..x_hi, lo..hi)?;
        chart
            .configure_mesh()
            .x_desc(label(&report.columns[xc], unit(xc)))
            .y_desc(axis_label(&y_names, &y_units))
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FAMILY, 12))
            .axis_desc_style((FAMILY, 13))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (k, (points, (_, y, name))) in series.into_iter().zip(&curves).enumerate() {
            let color = COLORS[k % COLORS.len()];
            let legend = label(name, unit(*y));
            chart
                .draw_series(LineSeries::new(
                    points,
                    ShapeStyle::from(&color).stroke_width(2),
                ))?
                .label(legend)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
        }
        if curves.len() > 1 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(RGBColor(200, 200, 200))
                .label_font((FAMILY, 12))
                .position(SeriesLabelPosition::UpperRight)
                .draw()?;
        }
    }
    Ok(())
}
