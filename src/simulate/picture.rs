//! The strobe picture of the arm: its shapes in the inertial plane at the chosen instants,
//! early ones pale and late ones dark, on equal axes, with the hub marked, the path of the
//! payload, a time legend and the exaggeration of the deflections stated in the title. An arm
//! in space is drawn twice, in a top view and a side view, one panel under the other.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::arm::{ArmFrames, View};
use super::driver::Report;
use super::figure::FigureError;
use super::raster::{register_font, write_png, FAMILY};

/// Width of the picture in pixels; the height follows the arm's extent.
const WIDTH: u32 = 900;
/// Room around the plotting area: margin, axis labels, title.
const MARGIN: u32 = 10;
const X_LABELS: u32 = 45;
const Y_LABELS: u32 = 70;
const TITLE: u32 = 36;

/// The colour of instant `k` of `n`: from a pale to a dark blue.
pub(super) fn fade(k: usize, n: usize) -> RGBColor {
    let s = if n > 1 {
        k as f64 / (n - 1) as f64
    } else {
        1.0
    };
    let mix = |pale: f64, dark: f64| (pale + (dark - pale) * s).round() as u8;
    RGBColor(mix(170.0, 8.0), mix(200.0, 48.0), mix(235.0, 107.0))
}

/// The region a view shows: every position of the strobe instants and paths and the hub,
/// padded; `None` without positions.
pub(super) fn extent(arm: &ArmFrames, view: View) -> Option<((f64, f64), (f64, f64))> {
    let mut lo = [0.0f64, 0.0];
    let mut hi = [0.0f64, 0.0];
    let positions = arm
        .strobe
        .iter()
        .chain(&arm.frames)
        .flat_map(|f| f.shapes.iter().flatten())
        .chain(arm.paths.iter().flat_map(|(_, p)| p));
    let mut any = false;
    let [a, b] = view.axes;
    for p in positions
        .map(|p| [p[a], p[b]])
        .filter(|p| p[0].is_finite() && p[1].is_finite())
    {
        any = true;
        for i in 0..2 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
    let pad = 0.06 * span;
    any.then_some(((lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad)))
}

/// A picture's pixel size and its x and y ranges.
type Layout = ((u32, u32), (f64, f64), (f64, f64));

/// Each view with its panel's layout.
type Panels = Vec<(View, Layout)>;

/// The pixel size and axis ranges of a panel with equal scales on both axes: the plotting
/// area is measured on a throwaway drawing of the same size and title, then the ranges are
/// widened to its exact aspect.
fn layout(report: &Report, view: View) -> Option<Layout> {
    let ((x0, x1), (y0, y1)) = extent(&report.arm, view)?;
    let plot_w = f64::from(WIDTH - 2 * MARGIN - Y_LABELS);
    let plot_h = ((y1 - y0) * plot_w / (x1 - x0)).clamp(240.0, 900.0);
    let size = (WIDTH, plot_h.round() as u32 + 2 * MARGIN + X_LABELS + TITLE);
    let (w, h) = plot_pixels(&title(report, view), size)?;
    let per_pixel = ((x1 - x0) / w).max((y1 - y0) / h);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let (hw, hh) = (w * per_pixel / 2.0, h * per_pixel / 2.0);
    Some((size, (cx - hw, cx + hw), (cy - hh, cy + hh)))
}

/// The plotting area's width and height in pixels in a picture of `size` captioned `caption`.
fn plot_pixels(caption: &str, size: (u32, u32)) -> Option<(f64, f64)> {
    let mut text = String::new();
    let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
    let chart = ChartBuilder::on(&root)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .caption(caption, (FAMILY, 18))
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .ok()?;
    let (w, h) = chart.plotting_area().dim_in_pixel();
    (w > 0 && h > 0).then_some((f64::from(w), f64::from(h)))
}

/// How deflections are drawn, for titles: `deflections to scale` or exaggerated `k` times.
pub(super) fn scale_note(report: &Report) -> String {
    let k = report.arm.exaggeration;
    if k == 1.0 {
        "deflections to scale".to_string()
    } else {
        format!("deflections exaggerated {k}\u{d7}")
    }
}

/// The title of a panel: the model, the instants and how deflections are drawn, and the view
/// when there are several.
fn title(report: &Report, view: View) -> String {
    let title = format!(
        "{}: the arm at {} instants ({})",
        report.model,
        report.arm.strobe.len(),
        scale_note(report)
    );
    match view.name {
        "" => title,
        name => format!("{title}, {name}"),
    }
}

/// The panels of the picture (one per view) and its whole pixel size; `None` without
/// positions to draw.
fn panels(report: &Report) -> Option<((u32, u32), Panels)> {
    let panels: Panels = report
        .arm
        .views()
        .iter()
        .filter_map(|v| layout(report, *v).map(|l| (*v, l)))
        .collect();
    let height = panels.iter().map(|(_, ((_, h), _, _))| h).sum();
    (!panels.is_empty()).then_some(((WIDTH, height), panels))
}

/// Writes the strobe picture as SVG; `Ok(false)` when the model has no shapes to draw.
pub fn write_arm_svg(report: &Report, path: &Path) -> Result<bool, FigureError> {
    register_font();
    let Some((size, panels)) = panels(report) else {
        return Ok(false);
    };
    let root = SVGBackend::new(path, size).into_drawing_area();
    draw_panels(&root, report, &panels).map_err(|e| FigureError::draw(path, e))?;
    root.present().map_err(|e| FigureError::draw(path, e))?;
    Ok(true)
}

/// Writes the strobe picture as PNG; `Ok(false)` when the model has no shapes to draw.
pub fn write_arm_png(report: &Report, path: &Path) -> Result<bool, FigureError> {
    register_font();
    let Some((size, panels)) = panels(report) else {
        return Ok(false);
    };
    write_png(path, size, |root| {
        draw_panels(&root, report, &panels).map_err(|e| FigureError::draw(path, e))?;
        root.present().map_err(|e| FigureError::draw(path, e))
    })?;
    Ok(true)
}

/// Draws the panels one under the other, on any backend.
fn draw_panels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &Report,
    panels: &[(View, Layout)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let mut rest = root.clone();
    for (k, (view, ((_, height), xs, ys))) in panels.iter().enumerate() {
        if k + 1 == panels.len() {
            draw(&rest, report, *view, *xs, *ys)?;
        } else {
            let (panel, below) = rest.split_vertically(*height);
            draw(&panel, report, *view, *xs, *ys)?;
            rest = below;
        }
    }
    Ok(())
}

/// Draws one panel of the picture on any backend.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &Report,
    view: View,
    xs: (f64, f64),
    ys: (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let arm = &report.arm;
    root.fill(&WHITE)?;
    let unit = arm.shapes.first().map_or("", |s| s.unit.as_str());
    let axis = |n: &str| super::plot::label(n, unit);
    let [a, b] = view.axes;
    let [x_name, y_name] = view.axis_names();
    let mut chart = ChartBuilder::on(root)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .caption(title(report, view), (FAMILY, 18))
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)?;
    chart
        .configure_mesh()
        .x_desc(axis(x_name))
        .y_desc(axis(y_name))
        .x_label_formatter(&super::plot::tick)
        .y_label_formatter(&super::plot::tick)
        .label_style((FAMILY, 12))
        .axis_desc_style((FAMILY, 13))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()?;
    let grey = RGBColor(150, 150, 150);
    let traced: Vec<&str> = arm.paths.iter().map(|(n, _)| n.as_str()).collect();
    for (k, (_, path)) in arm.paths.iter().enumerate() {
        let series = chart.draw_series(LineSeries::new(path.iter().map(|p| (p[a], p[b])), grey))?;
        if k == 0 {
            let what = if arm.shapes.iter().any(|s| !s.curve) {
                traced.join(", ")
            } else {
                format!("the end of {}", traced.join(", "))
            };
            series
                .label(format!("path of {what}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], grey));
        }
    }
    let n = arm.strobe.len();
    for (k, frame) in arm.strobe.iter().enumerate() {
        let color = fade(k, n);
        let mut labelled = false;
        for (shape, positions) in arm.shapes.iter().zip(&frame.shapes) {
            let points = positions.iter().map(|p| (p[a], p[b]));
            let series = if shape.curve {
                chart.draw_series(LineSeries::new(
                    points,
                    ShapeStyle::from(&color).stroke_width(3),
                ))?
            } else {
                chart.draw_series(points.map(|p| Circle::new(p, 5, color.filled())))?
            };
            if !labelled {
                labelled = true;
                series
                    .label(format!("t = {:.2} s", frame.t))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
                    });
            }
        }
    }
    // The hub: the origin of the inertial frame, where the first link is clamped.
    chart.draw_series([EmptyElement::at((0.0, 0.0))
        + Circle::new((0, 0), 7, BLACK.filled())
        + Circle::new((0, 0), 11, BLACK.stroke_width(2))
        + Text::new("hub", (12, 8), (FAMILY, 13))])?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .label_font((FAMILY, 12))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    Ok(())
}
