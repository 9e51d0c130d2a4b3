//! The energy balance a run must close, `|E - E0 - W + D| <= tol * max(|W|, |E0|, |D|)`, with
//! `tol` set from the integrator and its tolerances (not an absolute constant), shared by the
//! debug suite (`tests/it`) and the release runs at scale (`tests/at_scale`).
//!
//! How `tol` follows from the method (the margins measured on every shipped scenario and every
//! any-size run are in `docs/testing.md`; each is at least 5x below its bound):
//! - dopri5: the step control holds each step's local error below `rtol` (relative to the
//!   state), and on these runs the global error stays well inside it: `tol = 10 rtol`.
//! - HHT-alpha with error control (`rtol` given): each accepted step's error estimate is below
//!   `rtol`; the balance may sum them, `tol = rtol * accepted steps`.
//! - HHT-alpha at a fixed step `h`: second order, and its balance error is made in the first
//!   steps, where the inputs meet a state at rest and start the fast modes (on the 8-element
//!   slew the error is 5.5e-4 J after two steps and the same after 4 000, and it falls as `h^2`:
//!   1.3e-4 J at `h / 2`, 2.1e-5 J at `h / 5`). A fraction of the work of those first steps, it
//!   is a fraction `h / t` of the run's: `tol = 10 h / t`.
//! - radau: error-controlled on `q` and `q'` like dopri5: `tol = 10 rtol`.
//! - rk4 at a fixed step: fourth order, with an error that depends on the model's fastest mode;
//!   a run that uses it states its own bound from that mode (the spring chain of `any_size`).

use flexlink::simulate::{IntegratorSpec, Method, Report};

/// The relative tolerance of the balance of `report`, run with `spec`; `None` for rk4, whose
/// bound needs the model's fastest frequency (see the module documentation).
pub fn tolerance(spec: &IntegratorSpec, report: &Report) -> Option<f64> {
    match spec.method {
        Method::Dopri5 => Some(10.0 * spec.rtol.unwrap_or(1e-8)),
        Method::Hht => match (spec.rtol, spec.step) {
            (Some(rtol), _) => Some(rtol * report.stats.accepted as f64),
            (None, Some(h)) => Some(10.0 * h / report.t_final),
            (None, None) => None,
        },
        // Error-controlled like dopri5, on q and q' alike; L-stable, so the modes it damps
        // numerically are those its error control has already resolved.
        Method::Radau => Some(10.0 * spec.rtol.unwrap_or(1e-8)),
        Method::Rk4 => None,
    }
}

/// `max(|W|, |E0|, |D|)`, with `W` and `D` at their largest over the run (read from the sampled
/// rows): a run whose input work returns to zero (a step of the hub and back) is measured
/// against the energy it moved, not against what is left of it at the end.
pub fn scale(report: &Report) -> f64 {
    let largest = |name: &str, last: f64| {
        let i = report.columns.iter().position(|c| c == name);
        let rows = i.map(|i| report.rows.iter().map(move |r| r[i].abs()));
        rows.into_iter()
            .flatten()
            .fold(last.abs(), |m: f64, x| m.max(x))
    };
    largest("input_work", report.input_work)
        .max(report.energy_initial.abs())
        .max(largest("dissipated", report.dissipated))
}

/// `|E - E0 - W + D| / (tol * scale)`: at most 1 for the balance to close, and at most 0.2 for
/// the margin of 5 the bounds are set with.
pub fn ratio(report: &Report, tol: f64) -> f64 {
    report.energy_balance_error.abs() / (tol * scale(report))
}

/// Asserts that `report`'s balance closes within `tol`, naming the run; returns the share of the
/// bound used.
pub fn assert_closes(name: &str, report: &Report, tol: f64) -> f64 {
    let r = ratio(report, tol);
    assert!(
        r.is_finite() && r <= 1.0,
        "{name}: energy balance {:e} against a bound of {tol:e} x {:e} ({:.2} of it)",
        report.energy_balance_error,
        scale(report),
        r
    );
    r
}
