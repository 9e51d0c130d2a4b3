//! The simulation loop: binds a scenario to a model, integrates, samples the dense output at
//! the output interval, integrates the input power, watches the stop events, and keeps every
//! row computed even when the run fails.

use std::time::{Duration, Instant};

use flexlink_codegen::{Ast, Condition};
use nalgebra::SVector;

use super::expr::{compile, CompileError, Compiled, CompiledCondition};
use super::scenario::{Location, Method, Scenario, ScenarioError, Value};
use super::work::{powers, work_over, Work};
use crate::dynamics::Dynamics;
use crate::integrate::{Dopri5, Hht, Rk4, State, Stats, Stepper};
use crate::model::Model;

/// Most rows a run may produce (keeps a mistyped `output_interval` from exhausting memory).
pub const MAX_ROWS: f64 = 1e7;

/// A stop event that ended the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    /// The condition as written (`u > l`).
    pub condition: String,
    /// When it first held (located by bisection on the dense output).
    pub t: f64,
}

/// What a run produced; `error` is set when it stopped early, with the rows so far kept.
#[derive(Clone, Debug)]
pub struct Report {
    /// The model's name.
    pub model: String,
    /// Which evaluation ran (generated kernel, interpreter, hand-written).
    pub evaluator: String,
    /// The integration method.
    pub method: Method,
    /// CSV column names.
    pub columns: Vec<String>,
    /// Sampled rows, one value per column.
    pub rows: Vec<Vec<f64>>,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Columns to plot.
    pub plot: Vec<String>,
    /// Time reached.
    pub t_final: f64,
    /// Final coordinates.
    pub q: Vec<f64>,
    /// Final velocities.
    pub qd: Vec<f64>,
    /// Integrator work counters.
    pub stats: Stats,
    /// `E(0)`.
    pub energy_initial: f64,
    /// `E(t_final)`.
    pub energy_final: f64,
    /// `int_0^t Q . q' dt`, the work done by the inputs.
    pub input_work: f64,
    /// `int_0^t P dt`, the energy the dissipation function took out.
    pub dissipated: f64,
    /// `E(t) - E(0) - int Q . q' dt + int P dt`: zero for exact integration.
    pub energy_balance_error: f64,
    /// Stop events that fired.
    pub events: Vec<Event>,
    /// Why the run ended early, if it did.
    pub error: Option<String>,
    /// Wall-clock time of the integration.
    pub wall_time: Duration,
}

fn located(v: &Value<String>, e: CompileError, what: &str) -> ScenarioError {
    let mut at: Location = v.at.clone();
    if e.pos.line <= 1 {
        at.column += e.pos.column.saturating_sub(1);
    } else {
        at.line += e.pos.line - 1;
        at.column = e.pos.column;
    }
    ScenarioError {
        location: at,
        message: format!("{} in {what}", e.message),
    }
}

fn parse_error(
    v: &Value<String>,
    pos: flexlink_codegen::Pos,
    message: &str,
    what: &str,
) -> ScenarioError {
    located(
        v,
        CompileError {
            pos,
            message: format!("malformed expression `{}`: {message}", v.value),
        },
        what,
    )
}

/// Slot layout of the expression environment:
/// `t, q.., q_dot.., params.., inputs.., outputs.., kinetic, potential, energy`.
struct Layout {
    names: Vec<String>,
    /// Slots that input expressions may read (t, state, parameters).
    input_visible: usize,
}

impl Layout {
    fn new(coords: &[String], params: &[String], inputs: &[String], outputs: &[String]) -> Self {
        let mut names = vec!["t".to_string()];
        names.extend(coords.iter().cloned());
        names.extend(coords.iter().map(|c| format!("{c}_dot")));
        names.extend(params.iter().cloned());
        let input_visible = names.len();
        names.extend(inputs.iter().cloned());
        names.extend(outputs.iter().cloned());
        names.extend(["kinetic", "potential", "energy"].map(String::from));
        Layout {
            names,
            input_visible,
        }
    }

    fn slot(&self, limit: usize) -> impl Fn(&str) -> Option<usize> + '_ {
        move |name| self.names[..limit].iter().position(|n| n == name)
    }

    fn known(&self, limit: usize) -> String {
        self.names[..limit]
            .iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Adds the list of known names to an unknown-name error.
fn with_known(mut e: ScenarioError, layout: &Layout, limit: usize) -> ScenarioError {
    if e.message.starts_with("unknown name") {
        e.message = format!("{}; known: {}", e.message, layout.known(limit));
    }
    e
}

fn names_list(names: &[String]) -> String {
    if names.is_empty() {
        return "none".into();
    }
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Values by model name from a scenario table; unknown names are errors.
fn by_name(
    values: &[Value<f64>],
    names: &[String],
    table: &str,
    what: &str,
) -> Result<Vec<Option<f64>>, ScenarioError> {
    let mut out = vec![None; names.len()];
    for v in values {
        match names.iter().position(|n| *n == v.name) {
            Some(i) => out[i] = Some(v.value),
            None => {
                return Err(ScenarioError {
                    location: v.at.clone(),
                    message: format!(
                        "unknown {what} `{}` in [{table}]; the model's {what}s: {}",
                        v.name,
                        names_list(names)
                    ),
                })
            }
        }
    }
    Ok(out)
}

/// Runs a scenario on a model of dimension `N`. Errors in the scenario (unknown names, missing
/// parameters, malformed expressions) are returned as `Err`; failures during integration end
/// the run with `Report::error` set and the rows computed so far kept.
pub fn simulate<const N: usize, M: Model<N> + ?Sized>(
    model: &mut M,
    scenario: &Scenario,
    evaluator: &str,
    progress: &mut dyn FnMut(f64),
) -> Result<Report, ScenarioError> {
    let coords: Vec<String> = model.coordinates().to_vec();
    let params: Vec<String> = model.parameters().to_vec();
    let input_names: Vec<String> = model.inputs().to_vec();
    let output_names: Vec<String> = model.outputs().to_vec();
    let layout = Layout::new(&coords, &params, &input_names, &output_names);
    let all = layout.names.len();

    // Parameters: every one must be given.
    let given = by_name(&scenario.params, &params, "params", "parameter")?;
    let missing: Vec<String> = params
        .iter()
        .zip(&given)
        .filter(|(_, v)| v.is_none())
        .map(|(n, _)| format!("`{n}`"))
        .collect();
    if !missing.is_empty() {
        return Err(ScenarioError {
            location: scenario.params_at.clone(),
            message: format!(
                "missing parameter(s) {} in [params]; the model `{}` needs: {}",
                missing.join(", "),
                model.name(),
                names_list(&params)
            ),
        });
    }
    let param_values: Vec<f64> = given.into_iter().map(|v| v.unwrap_or(0.0)).collect();
    model
        .set_parameters(&param_values)
        .map_err(|e| ScenarioError {
            location: scenario.params_at.clone(),
            message: e.to_string(),
        })?;
    let q0 = by_name(&scenario.initial, &coords, "initial", "coordinate")?;
    let vel_names: Vec<String> = coords.clone();
    let qd0 = by_name(
        &scenario.initial_velocity,
        &vel_names,
        "initial_velocity",
        "coordinate",
    )?;
    let q0 = SVector::<f64, N>::from_iterator(q0.into_iter().map(|v| v.unwrap_or(0.0)));
    let qd0 = SVector::<f64, N>::from_iterator(qd0.into_iter().map(|v| v.unwrap_or(0.0)));

    // Input laws.
    let mut laws: Vec<Option<Compiled>> = (0..input_names.len()).map(|_| None).collect();
    for v in &scenario.inputs {
        let Some(i) = input_names.iter().position(|n| *n == v.name) else {
            return Err(ScenarioError {
                location: v.at.clone(),
                message: format!(
                    "unknown input `{}` in [inputs]; the model's inputs: {}",
                    v.name,
                    names_list(&input_names)
                ),
            });
        };
        let what = format!("[inputs] `{}`", v.name);
        let ast = Ast::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let f = compile(&ast, &layout.slot(layout.input_visible))
            .map_err(|e| with_known(located(v, e, &what), &layout, layout.input_visible))?;
        laws[i] = Some(f);
    }
    let mut conditions = Vec::new();
    for v in &scenario.stop_when {
        let what = format!("`{}`", v.name);
        let c =
            Condition::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let c = CompiledCondition::new(&c, &layout.slot(all))
            .map_err(|e| with_known(located(v, e, &what), &layout, all))?;
        // Conditions on t and the state alone need no model evaluation to be checked.
        let derived = Condition::parse_str(&v.value)
            .map(|c| {
                c.lhs
                    .names()
                    .iter()
                    .chain(c.rhs.names().iter())
                    .any(|(n, _)| layout.slot(layout.input_visible)(n).is_none())
            })
            .unwrap_or(true);
        conditions.push((v.value.clone(), c, derived));
    }
    let mut records = Vec::new();
    for v in &scenario.record {
        let what = format!("[record] `{}`", v.name);
        let ast = Ast::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let f = compile(&ast, &layout.slot(all))
            .map_err(|e| with_known(located(v, e, &what), &layout, all))?;
        records.push((v.name.clone(), f));
    }

    let mut columns = vec!["t".to_string()];
    columns.extend(coords.iter().cloned());
    columns.extend(coords.iter().map(|c| format!("{c}_dot")));
    columns.extend(
        [
            "kinetic",
            "potential",
            "energy",
            "input_work",
            "dissipated",
            "energy_error",
        ]
        .map(String::from),
    );
    columns.extend(input_names.iter().cloned());
    columns.extend(output_names.iter().cloned());
    columns.extend(records.iter().map(|(n, _)| n.clone()));
    let mut plot = Vec::new();
    for v in &scenario.plot {
        // `x:y` draws column y against column x (a path), any other entry against time.
        let mut parts = v.value.splitn(2, ':');
        if let Some(bad) = parts.find(|c| !columns.iter().any(|k| k == c)) {
            return Err(ScenarioError {
                location: v.at.clone(),
                message: format!(
                    "unknown column `{bad}` in `plot`; the columns: {}",
                    names_list(&columns)
                ),
            });
        }
        plot.push(v.value.clone());
    }
    if plot.is_empty() {
        plot.extend(coords.iter().cloned());
        plot.push("energy".into());
    }
    if scenario.t_end / scenario.output_interval > MAX_ROWS {
        return Err(ScenarioError {
            location: Location {
                file: scenario.file.clone(),
                line: 1,
                column: 1,
                key: "output_interval".into(),
            },
            message: format!(
                "`output_interval` = {} would write more than {MAX_ROWS:e} rows over `t_end` = {}",
                scenario.output_interval, scenario.t_end
            ),
        });
    }

    // The input law reads a slot array owned by the closure: no allocation per call.
    let mut law_slots = vec![0.0; layout.input_visible];
    law_slots[1 + 2 * N..].copy_from_slice(&param_values);
    let law = move |t: f64, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]| {
        law_slots[0] = t;
        law_slots[1..1 + N].copy_from_slice(q.as_slice());
        law_slots[1 + N..1 + 2 * N].copy_from_slice(qd.as_slice());
        for (o, f) in out.iter_mut().zip(&laws) {
            *o = f.as_ref().map_or(0.0, |f| f(&law_slots));
        }
    };
    let model: &M = model;
    let mut sys = Dynamics::new(model, law);
    let spec = &scenario.integrator;
    let start = State::new(0.0, q0, qd0);
    let default_step = (scenario.output_interval / 10.0).min(scenario.t_end / 100.0);
    let ctx = Context {
        scenario,
        conditions: &conditions,
        records: &records,
        params: &param_values,
        n_inputs: input_names.len(),
        n_outputs: output_names.len(),
        all,
        progress,
    };
    let setup_error = |e: crate::integrate::IntegrateError| ScenarioError {
        location: Location {
            file: scenario.file.clone(),
            line: 1,
            column: 1,
            key: "integrator".into(),
        },
        message: e.to_string(),
    };
    let wall = Instant::now();
    let mut out = match spec.method {
        Method::Rk4 => {
            let st = Rk4::new(start, spec.step.unwrap_or(default_step)).map_err(setup_error)?;
            drive(st, &mut sys, ctx)
        }
        Method::Dopri5 => {
            let st = Dopri5::new(
                start,
                spec.rtol.unwrap_or(1e-8),
                spec.atol.unwrap_or(1e-10),
                spec.step,
            )
            .map_err(setup_error)?
            .with_max_step(spec.max_step.unwrap_or(f64::INFINITY));
            drive(st, &mut sys, ctx)
        }
        Method::Hht => {
            let st = Hht::new(
                start,
                spec.step.unwrap_or(default_step),
                spec.alpha.unwrap_or(-0.05),
                spec.rtol.unwrap_or(1e-10),
                spec.atol.unwrap_or(1e-12),
            )
            .map_err(setup_error)?;
            drive(st, &mut sys, ctx)
        }
    };
    out.wall_time = wall.elapsed();
    out.model = model.name().to_string();
    out.evaluator = evaluator.to_string();
    out.method = spec.method;
    out.columns = columns;
    out.coordinates = coords;
    out.plot = plot;
    Ok(out)
}

type Conditions = [(String, CompiledCondition, bool)];

struct Context<'a> {
    scenario: &'a Scenario,
    conditions: &'a Conditions,
    records: &'a [(String, Compiled)],
    params: &'a [f64],
    n_inputs: usize,
    n_outputs: usize,
    all: usize,
    progress: &'a mut dyn FnMut(f64),
}

/// `t = ..: message`, with the likely cause added for a coordinate outside a mesh.
fn state_message(t: f64, message: &str) -> String {
    if message.contains("outside the mesh") && !message.contains("left the beam") {
        format!("t = {t}: {message} (has the particle left the beam?)")
    } else {
        format!("t = {t}: {message}")
    }
}

fn drive<const N: usize, M: Model<N> + ?Sized, L: crate::dynamics::InputLaw<N>, I: Stepper<N>>(
    mut st: I,
    sys: &mut Dynamics<'_, M, L, N>,
    ctx: Context<'_>,
) -> Report {
    let Context {
        scenario,
        conditions,
        records,
        params,
        n_inputs,
        n_outputs,
        all,
        progress,
    } = ctx;
    let t_end = scenario.t_end;
    let dt = scenario.output_interval;
    let mut slots = vec![0.0; all];
    slots[1 + 2 * N..1 + 2 * N + params.len()].copy_from_slice(params);
    let mut outputs = vec![0.0; n_outputs];
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut events = Vec::new();
    let mut error = None;

    // Fills the slot array at a state; `full` also evaluates the model for the derived slots.
    let fill = |sys: &mut Dynamics<'_, M, L, N>,
                slots: &mut [f64],
                outputs: &mut [f64],
                s: &State<N>,
                full: bool| {
        slots[0] = s.t;
        slots[1..1 + N].copy_from_slice(s.q.as_slice());
        slots[1 + N..1 + 2 * N].copy_from_slice(s.qd.as_slice());
        if full {
            let base = 1 + 2 * N + params.len();
            let (ev, inputs) = sys.evaluate(s.t, &s.q, &s.qd);
            let (kin, pot) = (ev.kinetic, ev.potential);
            slots[base..base + n_inputs].copy_from_slice(inputs);
            sys.model().eval_outputs(&s.q, &s.qd, outputs);
            slots[base + n_inputs..base + n_inputs + n_outputs].copy_from_slice(outputs);
            slots[all - 3] = kin;
            slots[all - 2] = pot;
            slots[all - 1] = kin + pot;
        }
    };
    let state0 = *st.state();
    fill(sys, &mut slots, &mut outputs, &state0, true);
    let e0 = slots[all - 1];
    let make_row = |sys: &mut Dynamics<'_, M, L, N>,
                    slots: &mut [f64],
                    outputs: &mut [f64],
                    s: &State<N>,
                    work: Work| {
        fill(sys, slots, outputs, s, true);
        let base = 1 + 2 * N + params.len();
        let mut row = Vec::with_capacity(2 * N + 7 + n_inputs + n_outputs + records.len());
        row.extend_from_slice(&slots[..1 + 2 * N]);
        let energy = slots[all - 1];
        row.extend_from_slice(&[
            slots[all - 3],
            slots[all - 2],
            energy,
            work.input,
            work.dissipated,
            energy - e0 - work.input + work.dissipated,
        ]);
        row.extend_from_slice(&slots[base..base + n_inputs + n_outputs]);
        row.extend(records.iter().map(|(_, f)| f(slots)));
        row
    };

    let mut work = Work::default();
    let mut p_prev = powers(sys, &state0);
    let mut k: u64 = 0; // next sample index: t = k dt
    let holds_at = |sys: &mut Dynamics<'_, M, L, N>,
                    slots: &mut [f64],
                    outputs: &mut [f64],
                    s: &State<N>,
                    c: &(String, CompiledCondition, bool)| {
        fill(sys, slots, outputs, s, c.2);
        c.1.holds(slots)
    };
    // An event already true at the start ends the run at once.
    for c in conditions {
        if holds_at(sys, &mut slots, &mut outputs, &state0, c) {
            events.push(Event {
                condition: c.0.clone(),
                t: state0.t,
            });
        }
    }
    let mut done = !events.is_empty();
    if done {
        rows.push(make_row(
            sys,
            &mut slots,
            &mut outputs,
            &state0,
            Work::default(),
        ));
    } else if let Some(message) = sys.model().state_error(&state0.q) {
        error = Some(state_message(state0.t, &message));
        done = true;
    }
    // The last state inside the model's domain, when the run left it.
    let mut last_valid = None;
    let mut last_report = 0u64;
    while !done {
        if let Err(e) = st.step(sys, t_end) {
            error = Some(e.to_string());
            break;
        }
        let (a, b) = (st.previous_time(), st.state().t);
        // Earliest event in this step, located by bisection on the dense output.
        let mut stop_at = None;
        for c in conditions {
            let end = *st.state();
            if holds_at(sys, &mut slots, &mut outputs, &end, c) {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..200 {
                    if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1.0) {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    if holds_at(sys, &mut slots, &mut outputs, &st.interpolate(mid), c) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                if stop_at.as_ref().is_none_or(|(t, _)| hi < *t) {
                    stop_at = Some((hi, c.0.clone()));
                }
            }
        }
        // A state outside the model's domain (a particle past the end of the mesh) ends the run
        // unless an event fired first; the step is cut where the domain was left.
        let end = *st.state();
        if let Some(message) = sys.model().state_error(&end.q) {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1.0) {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                if sys.model().state_error(&st.interpolate(mid).q).is_some() {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            if stop_at.as_ref().is_none_or(|(t, _)| *t > hi) {
                stop_at = None;
                error = Some(state_message(end.t, &message));
                last_valid = Some(st.interpolate(lo));
            }
        }
        let until = match (&stop_at, &last_valid) {
            (Some((t, _)), _) => *t,
            (None, Some(s)) => s.t,
            (None, None) => b,
        };
        // Samples inside the step (those on or before the stop time).
        loop {
            let ts = k as f64 * dt;
            if ts > until || ts > t_end {
                break;
            }
            let s = if k == 0 { state0 } else { st.interpolate(ts) };
            let (w, _) = work_over(&st, sys, a, p_prev, ts);
            rows.push(make_row(sys, &mut slots, &mut outputs, &s, work + w));
            k += 1;
        }
        let (w, p) = work_over(&st, sys, a, p_prev, until);
        work = work + w;
        p_prev = p;
        if let Some((t, condition)) = stop_at {
            let s = st.interpolate(t);
            if rows.last().is_none_or(|r| r[0] < t) {
                rows.push(make_row(sys, &mut slots, &mut outputs, &s, work));
            }
            events.push(Event { condition, t });
            done = true;
        } else if error.is_some() || b >= t_end {
            done = true;
        }
        let steps = st.stats().accepted;
        if steps - last_report >= 64 {
            last_report = steps;
            progress(b / t_end);
        }
    }
    progress(1.0);
    // The final state: the event point, the end time, or the last good state before a failure.
    let last = match (events.last(), last_valid) {
        (Some(e), _) if e.t > state0.t => st.interpolate(e.t),
        (Some(_), _) => state0,
        (None, Some(s)) => s,
        (None, None) => *st.state(),
    };
    if rows.last().is_none_or(|r| r[0] < last.t) {
        rows.push(make_row(sys, &mut slots, &mut outputs, &last, work));
    }
    fill(sys, &mut slots, &mut outputs, &last, true);
    let e1 = slots[all - 1];
    Report {
        model: String::new(),
        evaluator: String::new(),
        method: Method::Dopri5,
        columns: Vec::new(),
        rows,
        coordinates: Vec::new(),
        plot: Vec::new(),
        t_final: last.t,
        q: last.q.iter().copied().collect(),
        qd: last.qd.iter().copied().collect(),
        stats: st.stats(),
        energy_initial: e0,
        energy_final: e1,
        input_work: work.input,
        dissipated: work.dissipated,
        energy_balance_error: e1 - e0 - work.input + work.dissipated,
        events,
        error,
        wall_time: Duration::ZERO,
    }
}
