//! The animated picture of the arm: one self-contained SVG whose shapes move through the
//! run's frames in real time with SVG's own animation elements (no script, nothing fetched),
//! so any browser plays it offline.

use std::fmt::Write as _;
use std::path::Path;

use super::arm::View;
use super::driver::Report;
use super::figure::FigureError;
use super::picture::{extent, fade, scale_note};

/// Most pixels the arm takes across and down; the other extent follows at the same scale.
const WIDTH: f64 = 800.0;
const HEIGHT: f64 = 700.0;
/// Room above a panel of an arm in space for its caption.
const CAPTION: f64 = 22.0;

/// Writes the animation; `Ok(false)` when the model has no shapes to draw.
pub fn write_arm_animation(report: &Report, path: &Path) -> Result<bool, FigureError> {
    let Some(svg) = animation(report) else {
        return Ok(false);
    };
    std::fs::write(path, svg).map_err(|e| FigureError::write(path, e))?;
    Ok(true)
}

/// The SVG text of the animation, `None` without frames. An arm in space moves in two panels,
/// a top view over a side view, on one scale.
pub fn animation(report: &Report) -> Option<String> {
    let arm = &report.arm;
    let views = arm.views();
    let extents = views
        .iter()
        .map(|v| extent(arm, *v))
        .collect::<Option<Vec<_>>>()?;
    let (first, last) = (arm.frames.first()?, arm.frames.last()?);
    // One scale for both axes and every view: the arm fits WIDTH across and HEIGHT down.
    let per_view = HEIGHT / views.len() as f64;
    let scale = extents
        .iter()
        .map(|((x0, x1), (y0, y1))| (WIDTH / (x1 - x0)).min(per_view / (y1 - y0)))
        .fold(f64::INFINITY, f64::min);
    // Wide enough for the title.
    let width = extents
        .iter()
        .map(|((x0, x1), _)| (x1 - x0) * scale)
        .fold(640.0, f64::max);
    let top = 60.0;
    let captions = |v: &View| if v.name.is_empty() { 0.0 } else { CAPTION };
    let panels: f64 = views
        .iter()
        .zip(&extents)
        .map(|(v, (_, (y0, y1)))| captions(v) + (y1 - y0) * scale)
        .sum();
    let (w, h) = (width, top + panels + 20.0);
    let span = (last.t - first.t).max(1e-9);
    let key_times: Vec<String> = arm
        .frames
        .iter()
        .map(|f| format!("{:.5}", ((f.t - first.t) / span).clamp(0.0, 1.0)))
        .collect();
    let key_times = key_times.join(";");
    let dur = format!("{:.3}s", span);
    let anim = |attr: &str, values: &str| {
        format!(
            r#"<animate attributeName="{attr}" dur="{dur}" repeatCount="indefinite" calcMode="linear" keyTimes="{key_times}" values="{values}"/>"#
        )
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="10" y="22" font-size="16">{}: the arm in motion, in real time ({})</text>"#,
        escape(&report.model),
        scale_note(report)
    );
    let color = fade(1, 1);
    let stroke = format!("rgb({},{},{})", color.0, color.1, color.2);
    let mut panel_top = top;
    for (view, ((x0, x1), (y0, y1))) in views.iter().zip(&extents) {
        let [a, b] = view.axes;
        if !view.name.is_empty() {
            let [right, up] = view.axis_names();
            let _ = writeln!(
                s,
                r#"<text x="10" y="{:.1}" font-size="13">{} ({right} to the right, {up} up)</text>"#,
                panel_top + CAPTION - 6.0,
                view.name
            );
        }
        let height = (y1 - y0) * scale;
        let origin = panel_top + captions(view);
        panel_top = origin + height;
        // Positions to pixels, the view's vertical axis up, centred.
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let px = |p: [f64; 3]| {
            (
                width / 2.0 + (p[a] - cx) * scale,
                origin + height / 2.0 - (p[b] - cy) * scale,
            )
        };
        // Paths of the payload, faint, as in the strobe picture.
        for (_, path) in &arm.paths {
            let points: Vec<String> = path
                .iter()
                .map(|p| {
                    let (x, y) = px(*p);
                    format!("{x:.1},{y:.1}")
                })
                .collect();
            let _ = writeln!(
                s,
                r#"<polyline points="{}" fill="none" stroke="rgb(190,190,190)" stroke-width="1"/>"#,
                points.join(" ")
            );
        }
        let (hx, hy) = px([0.0; 3]);
        let _ = writeln!(
            s,
            r#"<circle cx="{hx:.1}" cy="{hy:.1}" r="7" fill="black"/><text x="{:.1}" y="{:.1}" font-size="13">hub</text>"#,
            hx + 12.0,
            hy + 18.0
        );
        for (i, shape) in arm.shapes.iter().enumerate() {
            let frame_points = |f: &super::arm::Frame| -> Vec<(f64, f64)> {
                f.shapes
                    .get(i)
                    .map_or(Vec::new(), |p| p.iter().map(|p| px(*p)).collect())
            };
            if shape.curve {
                let values: Vec<String> = arm
                    .frames
                    .iter()
                    .map(|f| {
                        frame_points(f)
                            .iter()
                            .map(|(x, y)| format!("{x:.1},{y:.1}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    })
                    .collect();
                let _ = writeln!(
                    s,
                    r#"<polyline points="{}" fill="none" stroke="{stroke}" stroke-width="3" stroke-linejoin="round">{}</polyline>"#,
                    values[0],
                    anim("points", &values.join(";"))
                );
            } else {
                let xs: Vec<String> = arm
                    .frames
                    .iter()
                    .map(|f| {
                        frame_points(f)
                            .first()
                            .map_or(String::new(), |p| format!("{:.1}", p.0))
                    })
                    .collect();
                let ys: Vec<String> = arm
                    .frames
                    .iter()
                    .map(|f| {
                        frame_points(f)
                            .first()
                            .map_or(String::new(), |p| format!("{:.1}", p.1))
                    })
                    .collect();
                let _ = writeln!(
                    s,
                    r#"<circle cx="{}" cy="{}" r="6" fill="{stroke}">{}{}</circle>"#,
                    xs[0],
                    ys[0],
                    anim("cx", &xs.join(";")),
                    anim("cy", &ys.join(";"))
                );
            }
        }
    }
    // A time bar under the title: its length is the fraction of the run played.
    let bar = w - 20.0;
    let _ = writeln!(
        s,
        r#"<rect x="10" y="32" width="{bar:.0}" height="6" fill="rgb(230,230,230)"/><rect x="10" y="32" width="0" height="6" fill="{stroke}"><animate attributeName="width" dur="{dur}" repeatCount="indefinite" values="0;{bar:.0}"/></rect>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="10" y="54" font-size="12">t = {:.2} s</text><text x="{:.0}" y="54" font-size="12" text-anchor="end">t = {:.2} s</text>"#,
        first.t,
        w - 10.0,
        last.t
    );
    s.push_str("</svg>\n");
    Some(s)
}

/// Text escaped for XML.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
