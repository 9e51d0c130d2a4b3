//! What a run leaves behind in text: the CSV of sampled rows, the human summary and the
//! one-object JSON (the pictures are in `plot`, `picture` and `animate`).

use std::fmt::Write as _;
use std::path::Path;

use super::driver::Report;

/// A number as the CSV writes it: the shortest decimal that reads back as the same `f64`, in
/// plain notation (`0.005`, `-12.5`, `0`, never `-0`) unless its magnitude is below `1e-5` or
/// from `1e15` up, where it is scientific (`1.5e-7`, `2e20`).
pub fn csv_number(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let scientific = format!("{v:e}");
    let exponent: i32 = scientific
        .rsplit_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    if (-5..15).contains(&exponent) {
        format!("{v}")
    } else {
        scientific
    }
}

/// The comment line that opens the CSV: the model, the scenario and each column's unit.
pub fn csv_header_comment(report: &Report) -> String {
    let units: Vec<String> = report
        .columns
        .iter()
        .zip(report.units.iter().chain(std::iter::repeat(&String::new())))
        .map(|(c, u)| super::plot::label(c, u))
        .collect();
    format!(
        "# model {} ({}), scenario {}; units: {}",
        report.model,
        report.evaluator,
        report.scenario,
        units.join(", ")
    )
}

/// Writes the rows as CSV after one `#` comment line naming the model, the scenario and the
/// units; when the run failed, the error is stated in a final `#` comment so that the rows
/// already computed stay usable.
pub fn write_csv(report: &Report, path: &Path) -> std::io::Result<()> {
    let mut s = String::with_capacity(report.rows.len() * report.columns.len() * 16 + 256);
    s.push_str(&csv_header_comment(report).replace('\n', " "));
    s.push('\n');
    s.push_str(&report.columns.join(","));
    s.push('\n');
    for row in &report.rows {
        for (i, v) in row.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            s.push_str(&csv_number(*v));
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
    if st.velocity_tolerance_lifted > 0 {
        let _ = writeln!(
            s,
            "warning      {} steps held some velocities only to their rounding (eps |q| w, the \
             coordinate's rounding times its frequency), above `atol` + `rtol` |q'|: the \
             tolerance asked for is below what f64 carries there",
            st.velocity_tolerance_lifted
        );
    }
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

/// The rejected steps split by cause; `null` for HHT-alpha, which does not split its Newton
/// failures.
fn rejections(report: &Report) -> serde_json::Value {
    let r = report.stats.rejections;
    if report.method == crate::simulate::Method::Hht {
        return serde_json::Value::Null;
    }
    serde_json::json!({
        "error": r.error,
        "newton_diverged": r.newton_diverged,
        "newton_slow": r.newton_slow,
        "singular": r.singular,
    })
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
        "factorizations": report.stats.factorizations,
        "node_landings": report.stats.landings,
        "rejections": rejections(report),
        "newton_rounding_converged": report.stats.rounding_converged,
        "velocity_tolerance_lifted": report.stats.velocity_tolerance_lifted,
        "energy_initial": report.energy_initial,
        "energy_final": report.energy_final,
        "input_work": report.input_work,
        "dissipated": report.dissipated,
        "energy_balance_error": report.energy_balance_error,
        "events": report.events.iter().map(|e| serde_json::json!({"condition": e.condition, "t": e.t})).collect::<Vec<_>>(),
        "recorded_events": report.recorded.iter().map(|e| serde_json::json!({"condition": e.condition, "t": e.t})).collect::<Vec<_>>(),
        "model": report.model,
        "evaluator": report.evaluator_kind.map_or(report.evaluator.as_str(), |e| e.as_str()),
        "evaluator_detail": report.evaluator,
        "fallback": report.fallback,
        "method": report.method.name(),
        "rows": report.rows.len(),
        "wall_time_s": report.wall_time.as_secs_f64(),
        "error": report.error,
    })
}
