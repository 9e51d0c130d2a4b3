//! The animated picture of the arm: one self-contained SVG whose shapes move through the
//! run's frames in real time with SVG's own animation elements (no script, nothing fetched),
//! so any browser plays it offline.

use std::fmt::Write as _;
use std::path::Path;

use super::driver::Report;
use super::figure::FigureError;
use super::picture::{extent, fade, scale_note};

/// Most pixels the arm takes across and down; the other extent follows at the same scale.
const WIDTH: f64 = 800.0;
const HEIGHT: f64 = 700.0;

/// Writes the animation; `Ok(false)` when the model has no shapes to draw.
pub fn write_arm_animation(report: &Report, path: &Path) -> Result<bool, FigureError> {
    let Some(svg) = animation(report) else {
        return Ok(false);
    };
    std::fs::write(path, svg).map_err(|e| FigureError::write(path, e))?;
    Ok(true)
}

/// The SVG text of the animation, `None` without frames.
pub fn animation(report: &Report) -> Option<String> {
    let arm = &report.arm;
    let ((x0, x1), (y0, y1)) = extent(arm)?;
    let (first, last) = (arm.frames.first()?, arm.frames.last()?);
    // One scale for both axes: the arm fits WIDTH across and HEIGHT down.
    let scale = (WIDTH / (x1 - x0)).min(HEIGHT / (y1 - y0));
    // Wide enough for the title.
    let (width, height) = (((x1 - x0) * scale).max(640.0), (y1 - y0) * scale);
    let top = 60.0;
    let (w, h) = (width, height + top + 20.0);
    // Plane coordinates to pixels, y up, centred.
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let px = |p: [f64; 2]| {
        (
            width / 2.0 + (p[0] - cx) * scale,
            top + height / 2.0 - (p[1] - cy) * scale,
        )
    };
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
    let (hx, hy) = px([0.0, 0.0]);
    let _ = writeln!(
        s,
        r#"<circle cx="{hx:.1}" cy="{hy:.1}" r="7" fill="black"/><text x="{:.1}" y="{:.1}" font-size="13">hub</text>"#,
        hx + 12.0,
        hy + 18.0
    );
    let color = fade(1, 1);
    let stroke = format!("rgb({},{},{})", color.0, color.1, color.2);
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
