//! What a run leaves behind: the CSV of sampled rows, an SVG with one panel per plotted
//! column, the human summary and the one-object JSON.

use std::fmt::Write as _;
use std::path::Path;

use plotters::prelude::*;

use super::driver::Report;

/// Writes the rows as CSV; when the run failed, the error is stated in a final `#` comment so
/// that the rows already computed stay usable.
pub fn write_csv(report: &Report, path: &Path) -> std::io::Result<()> {
    let mut s = String::with_capacity(report.rows.len() * report.columns.len() * 16 + 256);
    s.push_str(&report.columns.join(","));
    s.push('\n');
    for row in &report.rows {
        for (i, v) in row.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            let _ = write!(s, "{v:e}");
        }
        s.push('\n');
    }
    if let Some(e) = &report.error {
        let _ = writeln!(s, "# error: {}", e.replace('\n', " "));
    }
    for e in &report.events {
        let _ = writeln!(s, "# stopped: `{}` at t = {}", e.condition, e.t);
    }
    for e in &report.recorded {
        let _ = writeln!(s, "# event: `{}` at t = {}", e.condition, e.t);
    }
    std::fs::write(path, s)
}

/// Draws one panel per plotted column against time, or per `x:y` entry column `y` against
/// column `x` (a path, such as the payload's in the plane).
pub fn write_svg(report: &Report, path: &Path) -> Result<(), String> {
    let panels = report.plot.len().max(1);
    let root = SVGBackend::new(path, (900, 220 * panels as u32)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| format!("cannot draw `{}`: {e}", path.display());
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let areas = root.split_evenly((panels, 1));
    let t_max = report
        .rows
        .last()
        .map_or(1.0, |r| r[0])
        .max(f64::MIN_POSITIVE);
    let colors = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
    ];
    for (i, (name, area)) in report.plot.iter().zip(areas.iter()).enumerate() {
        let column = |n: &str| report.columns.iter().position(|c| c == n);
        let (x_name, y_name) = name.split_once(':').unwrap_or(("t", name.as_str()));
        let (Some(xc), Some(col)) = (column(x_name).or(Some(0)), column(y_name)) else {
            continue;
        };
        let points: Vec<(f64, f64)> = report
            .rows
            .iter()
            .map(|r| (r[xc], r[col]))
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let (x_lo, x_hi) = if xc == 0 {
            (0.0, t_max)
        } else {
            let (lo, hi) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.0), hi.max(p.0))
                });
            let pad = 0.05 * (hi - lo).max(1e-12);
            if lo.is_finite() && hi.is_finite() {
                (lo - pad, hi + pad)
            } else {
                (-1.0, 1.0)
            }
        };
        let (mut lo, mut hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            });
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (-1.0, 1.0);
        }
        let pad = if hi > lo {
            0.05 * (hi - lo)
        } else {
            0.5 * lo.abs().max(1e-12)
        };
        let (lo, hi) = (lo - pad, hi + pad);
        let mut chart = ChartBuilder::on(area)
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(70)
            .caption(name, ("sans-serif", 16))
            .build_cartesian_2d(x_lo..x_hi, lo..hi)
            .map_err(|x| e(&x))?;
        chart
            .configure_mesh()
            .x_desc(if i + 1 == panels || xc != 0 {
                x_name
            } else {
                ""
            })
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|x| e(&x))?;
        chart
            .draw_series(LineSeries::new(
                points,
                ShapeStyle::from(&colors[i % colors.len()]).stroke_width(2),
            ))
            .map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

fn fmt_state(names: &[String], values: &[f64], suffix: &str) -> String {
    names
        .iter()
        .zip(values)
        .map(|(n, v)| format!("{n}{suffix} = {v:.6e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The human summary: what ran, where it ended, the work done and the energy balance.
pub fn summary(report: &Report) -> String {
    let mut s = String::new();
    let st = &report.stats;
    let _ = writeln!(s, "model        {} ({})", report.model, report.evaluator);
    let _ = writeln!(s, "integrator   {}", report.method.name());
    let _ = writeln!(s, "t_final      {}", report.t_final);
    let _ = writeln!(
        s,
        "q            {}",
        fmt_state(&report.coordinates, &report.q, "")
    );
    let _ = writeln!(
        s,
        "qd           {}",
        fmt_state(&report.coordinates, &report.qd, "_dot")
    );
    let _ = writeln!(
        s,
        "steps        {} accepted, {} rejected, {} right-hand-side evaluations{}",
        st.accepted,
        st.rejected,
        st.evaluations,
        if st.newton_iterations > 0 {
            format!(", {} Newton iterations", st.newton_iterations)
        } else {
            String::new()
        } + &if st.landings > 0 {
            format!(", {} steps landed on mesh nodes", st.landings)
        } else {
            String::new()
        }
    );
    let scale = report
        .energy_initial
        .abs()
        .max(report.energy_final.abs())
        .max(report.input_work.abs())
        .max(report.dissipated.abs());
    let rel = if scale > 0.0 {
        report.energy_balance_error / scale
    } else {
        0.0
    };
    let _ = writeln!(
        s,
        "energy       E(0) = {:.9e}, E(t) = {:.9e}, input work = {:.9e}, dissipated = {:.9e}",
        report.energy_initial, report.energy_final, report.input_work, report.dissipated
    );
    let _ = writeln!(
        s,
        "balance      E(t) - E(0) - input work + dissipated = {:.3e} ({rel:.2e} relative)",
        report.energy_balance_error
    );
    for e in &report.events {
        let _ = writeln!(s, "stopped      `{}` at t = {}", e.condition, e.t);
    }
    for e in &report.recorded {
        let _ = writeln!(s, "event        `{}` at t = {}", e.condition, e.t);
    }
    let _ = writeln!(s, "rows         {}", report.rows.len());
    let _ = writeln!(s, "wall time    {:.3} s", report.wall_time.as_secs_f64());
    if let Some(e) = &report.error {
        let _ = writeln!(s, "error        {e}");
    }
    s
}

/// The machine-readable result, one JSON object.
pub fn json(report: &Report) -> serde_json::Value {
    let map = |suffix: &str, values: &[f64]| {
        serde_json::Value::Object(
            report
                .coordinates
                .iter()
                .zip(values)
                .map(|(n, v)| (format!("{n}{suffix}"), serde_json::json!(v)))
                .collect(),
        )
    };
    serde_json::json!({
        "t_final": report.t_final,
        "q": map("", &report.q),
        "qd": map("", &report.qd),
        "steps": report.stats.accepted,
        "rejected": report.stats.rejected,
        "evaluations": report.stats.evaluations,
        "newton_iterations": report.stats.newton_iterations,
        "jacobians": report.stats.jacobians,
        "node_landings": report.stats.landings,
        "energy_initial": report.energy_initial,
        "energy_final": report.energy_final,
        "input_work": report.input_work,
        "dissipated": report.dissipated,
        "energy_balance_error": report.energy_balance_error,
        "events": report.events.iter().map(|e| serde_json::json!({"condition": e.condition, "t": e.t})).collect::<Vec<_>>(),
        "recorded_events": report.recorded.iter().map(|e| serde_json::json!({"condition": e.condition, "t": e.t})).collect::<Vec<_>>(),
        "model": report.model,
        "evaluator": report.evaluator,
        "method": report.method.name(),
        "rows": report.rows.len(),
        "wall_time_s": report.wall_time.as_secs_f64(),
        "error": report.error,
    })
}
