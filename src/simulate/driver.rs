//! The simulation loop: binds a scenario to a model, integrates, samples the dense output at
//! the output interval, integrates the input power, watches the events inside every step, and
//! keeps every row computed even when the run fails.

use std::time::{Duration, Instant};

use super::arm::{arm_frames, ArmFrames};
use super::events::{scan, Watch};
use super::expr::Compiled;
use super::prescribed::{prescription, System};
use super::scenario::{Location, Method, Scenario, ScenarioError};
use super::setup::{
    by_name, check_rows, column_names, column_units, input_laws, parameter_values, plot_columns,
    recorded, watches, Layout,
};
use super::slots::Slots;
use super::work::{powers, work_over, Work};
use crate::dynamics::DynamicsError;
use crate::dynamics::{Dynamics, InputLaw};
use crate::integrate::root::time_tolerance;
use crate::integrate::{Dopri5, Hht, Radau, Rk4, State, Stats, Stepper, VelocityErrors};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Model, StateError, Vector};
use crate::rheonomic::Rheonomic;

/// An event: a stop event that ended the run, or a `record_when` condition becoming true.
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    /// The condition as written (`u > l`).
    pub condition: String,
    /// When it first held (located by a root finder on the dense output).
    pub t: f64,
}

/// What a run produced; `error` is set when it stopped early, with the rows so far kept.
#[derive(Clone, Debug)]
pub struct Report {
    /// The model's name.
    pub model: String,
    /// The scenario file, as messages name it.
    pub scenario: String,
    /// Which evaluation ran (generated kernel, interpreter, hand-written).
    pub evaluator: String,
    /// Which of the loader's evaluators ran, when a loader chose it (the JSON key
    /// `evaluator`).
    pub evaluator_kind: Option<crate::Evaluator>,
    /// Why the evaluator asked for is not the one that ran, in one line.
    pub fallback: Option<String>,
    /// The integration method.
    pub method: Method,
    /// CSV column names.
    pub columns: Vec<String>,
    /// Sampled rows, one value per column.
    pub rows: Vec<Vec<f64>>,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Panels to plot, each a list of columns (`x:y` is `y` against `x`).
    pub plot: Vec<Vec<String>>,
    /// The unit of each column (`""` where none is known), as the model declares them.
    pub units: Vec<String>,
    /// The arm at chosen instants, for pictures; empty for a model without `shape` items.
    pub arm: ArmFrames,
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
    /// `record_when` events, in time order.
    pub recorded: Vec<Event>,
    /// Why the run ended early, if it did.
    pub error: Option<String>,
    /// Wall-clock time of the integration.
    pub wall_time: Duration,
}

/// Runs a scenario on a model of any dimension `D`. Errors in the scenario (unknown names,
/// missing parameters, malformed expressions) are returned as `Err`; failures during
/// integration end the run with `Report::error` set and the rows computed so far kept.
pub fn simulate<D: Dim, M: Model<D> + ?Sized>(
    model: &mut M,
    scenario: &Scenario,
    evaluator: &str,
    progress: &mut dyn FnMut(f64),
) -> Result<Report, ScenarioError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let dim = model.dimension();
    let n = dim.value();
    let coords: Vec<String> = model.coordinates().to_vec();
    let params: Vec<String> = model.parameters().to_vec();
    let input_names: Vec<String> = model.inputs().to_vec();
    let output_names: Vec<String> = model.outputs().to_vec();

    let param_values = parameter_values(model, scenario, &params)?;
    let q0 = by_name(&scenario.initial, &coords, "initial", "coordinate")?;
    let qd0 = by_name(
        &scenario.initial_velocity,
        &coords,
        "initial_velocity",
        "coordinate",
    )?;
    let q0 =
        Vector::from_iterator_generic(dim, Const::<1>, q0.into_iter().map(|v| v.unwrap_or(0.0)));
    let qd0 =
        Vector::from_iterator_generic(dim, Const::<1>, qd0.into_iter().map(|v| v.unwrap_or(0.0)));
    let motion = prescription(&*model, scenario, &params, &param_values, (&q0, &qd0))?;
    let prescribed = motion.names.clone();
    let layout = Layout::new(&coords, &params, &input_names, &prescribed, &output_names);
    let all = layout.names.len();

    let laws = input_laws(scenario, &input_names, &layout)?;
    let watches = watches(scenario, &layout)?;
    let records = recorded(scenario, &layout)?;
    let columns = column_names(&coords, &input_names, &prescribed, &output_names, &records);
    let plot = plot_columns(scenario, &columns, &coords)?;
    check_rows(scenario)?;

    // The input law reads a slot array owned by the closure: no allocation per call.
    let mut law_slots = vec![0.0; layout.input_visible];
    law_slots[1 + 2 * n..].copy_from_slice(&param_values);
    let law = move |t: f64, q: &Vector<D>, qd: &Vector<D>, out: &mut [f64]| {
        law_slots[0] = t;
        law_slots[1..1 + n].copy_from_slice(q.as_slice());
        law_slots[1 + n..1 + 2 * n].copy_from_slice(qd.as_slice());
        for (o, f) in out.iter_mut().zip(&laws) {
            *o = f.as_ref().map_or(0.0, |f| f(&law_slots));
        }
    };
    let model: &M = model;
    let spec = &scenario.integrator;
    let structure = model.mass_structure().filter(|_| !spec.dense_solve);
    let dynamics = Dynamics::new(model, law)
        .with_exact_jacobians(!spec.finite_differences)
        .with_mass_structure(structure.clone());
    let index = motion.index.clone();
    let mut sys = Rheonomic::new(dynamics, motion, index, dim, structure.clone());
    let mut start = State::new(0.0, q0, qd0);
    sys.impose(&mut start);
    let default_step = (scenario.output_interval / 10.0).min(scenario.t_end / 100.0);
    let ctx = Context {
        scenario,
        watches: &watches,
        records: &records,
        params: &param_values,
        sizes: (input_names.len(), prescribed.len(), output_names.len()),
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
        Method::Radau => {
            let st = Radau::new(
                start,
                spec.rtol.unwrap_or(1e-8),
                spec.atol.unwrap_or(1e-10),
                Some(spec.step.unwrap_or(default_step)),
            )
            .map_err(setup_error)?
            .with_max_step(spec.max_step.unwrap_or(f64::INFINITY))
            .with_structure(structure)
            .with_velocity_errors(if spec.velocity_error_per_step {
                VelocityErrors::PerStep
            } else {
                VelocityErrors::Full
            });
            drive(st, &mut sys, ctx)
        }
        Method::Hht => {
            let (newton_rtol, newton_atol) = newton_tolerances(spec);
            model.mesh_newton_tolerance(newton_atol, newton_rtol);
            let st = hht(start, spec, default_step)
                .map_err(setup_error)?
                .with_structure(structure);
            drive(st, &mut sys, ctx)
        }
    };
    out.wall_time = wall.elapsed();
    out.model = model.name().to_string();
    out.scenario = scenario.file.clone();
    out.evaluator = evaluator.to_string();
    out.method = spec.method;
    out.columns = columns;
    out.plot = plot;
    out.units = column_units(
        &model.units(),
        &out.columns,
        &coords,
        &input_names,
        &output_names,
    );
    out.arm = arm_frames(model, &out.rows, &scenario.arm);
    out.coordinates = coords;
    Ok(out)
}

/// HHT-alpha as the scenario asks for it: with `rtol` its step adapts to the local error
/// (Newton then defaults to a tenth of the tolerances), without it the step is fixed.
fn hht<D: Dim>(
    start: State<D>,
    spec: &super::scenario::IntegratorSpec,
    default_step: f64,
) -> Result<Hht<D>, crate::integrate::IntegrateError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let alpha = spec.alpha.unwrap_or(-0.05);
    let step = spec.step.unwrap_or(default_step);
    let (newton_rtol, newton_atol) = newton_tolerances(spec);
    let hht = Hht::new(start, step, alpha, newton_rtol, newton_atol)?;
    match spec.rtol {
        Some(rtol) => hht.with_error_control(
            rtol,
            spec.atol.unwrap_or(1e-2 * rtol),
            spec.max_step.unwrap_or(f64::INFINITY),
        ),
        None => Ok(hht),
    }
}

/// HHT-alpha's Newton tolerances `(rtol, atol)`: as given, else a tenth of the error
/// tolerances with error control, else `(1e-10, 1e-12)`.
fn newton_tolerances(spec: &super::scenario::IntegratorSpec) -> (f64, f64) {
    match spec.rtol {
        Some(rtol) => {
            let atol = spec.atol.unwrap_or(1e-2 * rtol);
            (
                spec.newton_rtol.unwrap_or(0.1 * rtol),
                spec.newton_atol.unwrap_or(0.1 * atol),
            )
        }
        None => (
            spec.newton_rtol.unwrap_or(1e-10),
            spec.newton_atol.unwrap_or(1e-12),
        ),
    }
}

struct Context<'a> {
    scenario: &'a Scenario,
    watches: &'a [Watch],
    records: &'a [(String, Compiled)],
    params: &'a [f64],
    /// Inputs, prescribed coordinates, outputs.
    sizes: (usize, usize, usize),
    all: usize,
    progress: &'a mut dyn FnMut(f64),
}

/// `t = ..: message`, with the likely cause added for a coordinate outside a mesh.
fn state_message(t: f64, error: &StateError) -> String {
    match error {
        StateError::OutsideMesh { .. } => {
            format!("t = {t}: {error} (has the particle left the beam?)")
        }
        StateError::Undetermined { .. } => format!("t = {t}: {error}"),
    }
}

/// What the loop carries from step to step.
struct Progress<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    rows: Vec<Vec<f64>>,
    events: Vec<Event>,
    recorded: Vec<Event>,
    error: Option<String>,
    work: Work,
    /// The last state inside the model's domain, when the run left it.
    last_valid: Option<State<D>>,
}

/// The state at `t` on the last step's dense output, with the prescribed coordinates exact.
fn sample<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    st: &I,
    sys: &mut System<'_, M, L, D>,
    t: f64,
    out: &mut State<D>,
) where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    st.interpolate_into(t, out);
    sys.impose(out);
}

/// Where the dense output of the step `(a, b)` leaves the model's domain: the last time found
/// inside and the first outside, bisected to a few units in the last place.
fn domain_exit<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    st: &I,
    sys: &mut System<'_, M, L, D>,
    (a, b): (f64, f64),
    probe: &mut State<D>,
) -> (f64, f64)
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let (mut lo, mut hi) = (a, b);
    for _ in 0..200 {
        if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1.0) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        sample(st, sys, mid, probe);
        if sys.inner().model().check_state(&probe.q).is_err() {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo, hi)
}

fn drive<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    mut st: I,
    sys: &mut System<'_, M, L, D>,
    ctx: Context<'_>,
) -> Report
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let Context {
        scenario,
        watches,
        records,
        params,
        sizes,
        all,
        progress,
    } = ctx;
    let state0 = st.state().clone();
    let n = state0.q.len();
    let mut slots = Slots::new(n, all, params, sizes, records);
    let mut run = Progress {
        rows: Vec::new(),
        events: Vec::new(),
        recorded: Vec::new(),
        error: None,
        work: Work::default(),
        last_valid: None,
    };
    if let Err(e) = drive_loop(
        &mut st, sys, scenario, watches, &mut slots, &mut run, progress,
    ) {
        run.error = Some(e.to_string());
    }
    progress(1.0);
    // The final state: the event point, the end time, or the last good state before a failure.
    let mut last = match (run.events.last(), run.last_valid.take()) {
        (Some(e), _) if e.t > state0.t => st.interpolate(e.t),
        (Some(_), _) => state0.clone(),
        (None, Some(s)) => s,
        (None, None) => st.state().clone(),
    };
    sys.impose(&mut last);
    let mut finish = || -> Result<f64, DynamicsError> {
        if run.rows.last().is_none_or(|r| r[0] < last.t) {
            let row = slots.row(sys, &last, run.work)?;
            run.rows.push(row);
        }
        slots.fill(sys, &last, true)?;
        Ok(slots.values[all - 1])
    };
    let e1 = match finish() {
        Ok(e1) => e1,
        Err(e) => {
            run.error.get_or_insert_with(|| e.to_string());
            f64::NAN
        }
    };
    let e0 = slots.e0;
    Report {
        model: String::new(),
        scenario: String::new(),
        evaluator: String::new(),
        evaluator_kind: None,
        fallback: None,
        method: Method::Dopri5,
        columns: Vec::new(),
        rows: run.rows,
        coordinates: Vec::new(),
        plot: Vec::new(),
        units: Vec::new(),
        arm: ArmFrames::default(),
        t_final: last.t,
        q: last.q.iter().copied().collect(),
        qd: last.qd.iter().copied().collect(),
        stats: st.stats(),
        energy_initial: e0,
        energy_final: e1,
        input_work: run.work.input,
        dissipated: run.work.dissipated,
        energy_balance_error: e1 - e0 - run.work.input + run.work.dissipated,
        events: run.events,
        recorded: run.recorded,
        error: run.error,
        wall_time: Duration::ZERO,
    }
}

/// The stepping loop of [`drive`]; an evaluation failure outside a step ends it as `Err`, a
/// failed step or a state outside the domain through `run.error`.
fn drive_loop<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    st: &mut I,
    sys: &mut System<'_, M, L, D>,
    scenario: &Scenario,
    watches: &[Watch],
    slots: &mut Slots<'_>,
    run: &mut Progress<D>,
    progress: &mut dyn FnMut(f64),
) -> Result<(), DynamicsError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let t_end = scenario.t_end;
    let dt = scenario.output_interval;
    let all = slots.all();
    let state0 = st.state().clone();
    slots.fill(sys, &state0, true)?;
    slots.e0 = slots.values[all - 1];
    let mut p_prev = powers(sys, &state0)?;
    let mut k: u64 = 0; // next sample index: t = k dt
                        // Scratch states for the dense output, allocated once.
    let mut end = state0.clone();
    let mut probe = state0.clone();
    // Each watch's value and truth at the start of the step; a stop event already true at the
    // start ends the run at once (a `record_when` one is logged when it next becomes true).
    let mut last = Vec::with_capacity(watches.len());
    for w in watches {
        slots.fill(sys, &state0, w.derived)?;
        let holds = w.condition.holds(&slots.values);
        last.push((w.condition.value(&slots.values), holds));
        if holds && w.stops {
            run.events.push(Event {
                condition: w.text.clone(),
                t: state0.t,
            });
        }
    }
    if !run.events.is_empty() {
        let row = slots.row(sys, &state0, Work::default())?;
        run.rows.push(row);
        return Ok(());
    }
    if let Err(e) = sys.inner().model().check_state(&state0.q) {
        run.error = Some(state_message(state0.t, &e));
        return Ok(());
    }
    let mut found = Vec::new();
    let mut last_report = 0u64;
    loop {
        if let Err(e) = st.step(sys, t_end) {
            run.error = Some(e.to_string());
            return Ok(());
        }
        let (a, b) = (st.previous_time(), st.state().t);
        end.copy_from(st.state());
        sys.impose(&mut end);
        // Crossings inside this step, from the dense output, sampled once for every watch
        // that reads no more than what was filled at the same time.
        let mut filled: Option<(f64, bool)> = None;
        scan(
            watches,
            &mut last,
            (a, b),
            &mut found,
            &mut |t, w: &Watch| {
                if filled.is_none_or(|(at, full)| at != t || (w.derived && !full)) {
                    sample(st, sys, t, &mut probe);
                    slots.fill(sys, &probe, w.derived)?;
                    filled = Some((t, w.derived));
                }
                Ok((
                    w.condition.value(&slots.values),
                    w.condition.holds(&slots.values),
                ))
            },
        )?;
        let mut stop_at = found
            .iter()
            .find(|(_, w)| watches[*w].stops)
            .map(|&(t, w)| (t, watches[w].text.clone()));
        // A state outside the model's domain (a particle past the end of the mesh) ends the run
        // unless an event fired first; the step is cut where the domain was left.
        if let Err(state_error) = sys.inner().model().check_state(&end.q) {
            let (lo, hi) = domain_exit(st, sys, (a, b), &mut probe);
            // An event on the domain's boundary itself (`u > l`) is located to the same few
            // units in the last place: it wins a tie.
            if stop_at
                .as_ref()
                .is_none_or(|(t, _)| *t > hi + time_tolerance(hi))
            {
                stop_at = None;
                run.error = Some(state_message(end.t, &state_error));
                let mut valid = st.interpolate(lo);
                sys.impose(&mut valid);
                run.last_valid = Some(valid);
            }
        }
        let until = match (&stop_at, &run.last_valid) {
            (Some((t, _)), _) => *t,
            (None, Some(s)) => s.t,
            (None, None) => b,
        };
        for &(t, w) in &found {
            if !watches[w].stops && t <= until {
                run.recorded.push(Event {
                    condition: watches[w].text.clone(),
                    t,
                });
            }
        }
        // Samples inside the step (those on or before the stop time).
        loop {
            let ts = k as f64 * dt;
            if ts > until || ts > t_end {
                break;
            }
            if k == 0 {
                probe.copy_from(&state0);
            } else {
                sample(st, sys, ts, &mut probe);
            }
            let (w, _) = work_over(st, sys, &mut end, a, p_prev, ts)?;
            let row = slots.row(sys, &probe, run.work + w)?;
            run.rows.push(row);
            k += 1;
        }
        let (w, p) = work_over(st, sys, &mut end, a, p_prev, until)?;
        run.work += w;
        p_prev = p;
        if let Some((t, condition)) = stop_at {
            sample(st, sys, t, &mut probe);
            if run.rows.last().is_none_or(|r| r[0] < t) {
                let row = slots.row(sys, &probe, run.work)?;
                run.rows.push(row);
            }
            run.events.push(Event { condition, t });
            return Ok(());
        } else if run.error.is_some() || b >= t_end {
            return Ok(());
        }
        let steps = st.stats().accepted;
        if steps - last_report >= 64 {
            last_report = steps;
            progress(b / t_end);
        }
    }
}
