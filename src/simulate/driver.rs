//! The simulation loop: binds a scenario to a model, integrates, samples the dense output at
//! the output interval, integrates the input power, watches the stop events, and keeps every
//! row computed even when the run fails.

use std::time::{Duration, Instant};

use super::arm::{arm_frames, ArmFrames};
use super::expr::{Compiled, CompiledCondition};
use super::scenario::{Location, Method, Scenario, ScenarioError};
use super::setup::{
    by_name, check_rows, column_names, column_units, input_laws, parameter_values, plot_columns,
    recorded, stop_conditions, Layout,
};
use super::work::{powers, work_over, Work};
use crate::dynamics::DynamicsError;
use crate::dynamics::{Dynamics, InputLaw};
use crate::integrate::{Dopri5, Hht, Rk4, State, Stats, Stepper};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Model, StateError, Vector};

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
    /// The scenario file, as messages name it.
    pub scenario: String,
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
    let layout = Layout::new(&coords, &params, &input_names, &output_names);
    let all = layout.names.len();

    let param_values = parameter_values(model, scenario, &params)?;
    let q0 = by_name(&scenario.initial, &coords, "initial", "coordinate")?;
    let vel_names: Vec<String> = coords.clone();
    let qd0 = by_name(
        &scenario.initial_velocity,
        &vel_names,
        "initial_velocity",
        "coordinate",
    )?;
    let q0 =
        Vector::from_iterator_generic(dim, Const::<1>, q0.into_iter().map(|v| v.unwrap_or(0.0)));
    let qd0 =
        Vector::from_iterator_generic(dim, Const::<1>, qd0.into_iter().map(|v| v.unwrap_or(0.0)));

    let laws = input_laws(scenario, &input_names, &layout)?;
    let conditions = stop_conditions(scenario, &layout)?;
    let records = recorded(scenario, &layout)?;
    let columns = column_names(&coords, &input_names, &output_names, &records);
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
    let mut sys = Dynamics::new(model, law).with_exact_jacobians(!spec.finite_differences);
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
fn state_message(t: f64, error: &StateError) -> String {
    match error {
        StateError::OutsideMesh { .. } => {
            format!("t = {t}: {error} (has the particle left the beam?)")
        }
        StateError::Undetermined { .. } => format!("t = {t}: {error}"),
    }
}

/// The slot array of the expression environment at one state, and the row builder.
struct Slots<'a> {
    values: Vec<f64>,
    outputs: Vec<f64>,
    n: usize,
    params: &'a [f64],
    n_inputs: usize,
    n_outputs: usize,
    records: &'a [(String, Compiled)],
    e0: f64,
}

impl Slots<'_> {
    fn all(&self) -> usize {
        self.values.len()
    }

    /// Fills the slots at a state; `full` also evaluates the model for the derived slots.
    fn fill<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
        &mut self,
        sys: &mut Dynamics<'_, M, L, D>,
        s: &State<D>,
        full: bool,
    ) -> Result<(), DynamicsError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let (n, all) = (self.n, self.all());
        let slots = &mut self.values;
        slots[0] = s.t;
        slots[1..1 + n].copy_from_slice(s.q.as_slice());
        slots[1 + n..1 + 2 * n].copy_from_slice(s.qd.as_slice());
        if full {
            let base = 1 + 2 * n + self.params.len();
            let (ev, inputs) = sys.evaluate(s.t, &s.q, &s.qd)?;
            let (kin, pot) = (ev.kinetic, ev.potential);
            slots[base..base + self.n_inputs].copy_from_slice(inputs);
            sys.model()
                .eval_outputs(&s.q, &s.qd, &mut self.outputs)
                .map_err(|source| DynamicsError::Eval { t: s.t, source })?;
            slots[base + self.n_inputs..base + self.n_inputs + self.n_outputs]
                .copy_from_slice(&self.outputs);
            slots[all - 3] = kin;
            slots[all - 2] = pot;
            slots[all - 1] = kin + pot;
        }
        Ok(())
    }

    /// One CSV row at a state with the input and dissipated work done so far.
    fn row<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
        &mut self,
        sys: &mut Dynamics<'_, M, L, D>,
        s: &State<D>,
        work: Work,
    ) -> Result<Vec<f64>, DynamicsError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        self.fill(sys, s, true)?;
        let (n, all) = (self.n, self.all());
        let slots = &self.values;
        let base = 1 + 2 * n + self.params.len();
        let mut row =
            Vec::with_capacity(2 * n + 7 + self.n_inputs + self.n_outputs + self.records.len());
        row.extend_from_slice(&slots[..1 + 2 * n]);
        let energy = slots[all - 1];
        row.extend_from_slice(&[
            slots[all - 3],
            slots[all - 2],
            energy,
            work.input,
            work.dissipated,
            energy - self.e0 - work.input + work.dissipated,
        ]);
        row.extend_from_slice(&slots[base..base + self.n_inputs + self.n_outputs]);
        row.extend(self.records.iter().map(|(_, f)| f(slots)));
        Ok(row)
    }

    /// Whether a stop condition holds at a state.
    fn holds<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
        &mut self,
        sys: &mut Dynamics<'_, M, L, D>,
        s: &State<D>,
        c: &(String, CompiledCondition, bool),
    ) -> Result<bool, DynamicsError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        self.fill(sys, s, c.2)?;
        Ok(c.1.holds(&self.values))
    }
}

/// What the loop carries from step to step.
struct Progress<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    rows: Vec<Vec<f64>>,
    events: Vec<Event>,
    error: Option<String>,
    work: Work,
    /// The last state inside the model's domain, when the run left it.
    last_valid: Option<State<D>>,
}

fn drive<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    mut st: I,
    sys: &mut Dynamics<'_, M, L, D>,
    ctx: Context<'_>,
) -> Report
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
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
    let state0 = st.state().clone();
    let n = state0.q.len();
    let mut slots = Slots {
        values: vec![0.0; all],
        outputs: vec![0.0; n_outputs],
        n,
        params,
        n_inputs,
        n_outputs,
        records,
        e0: 0.0,
    };
    slots.values[1 + 2 * n..1 + 2 * n + params.len()].copy_from_slice(params);
    let mut run = Progress {
        rows: Vec::new(),
        events: Vec::new(),
        error: None,
        work: Work::default(),
        last_valid: None,
    };
    if let Err(e) = drive_loop(
        &mut st, sys, scenario, conditions, &mut slots, &mut run, progress,
    ) {
        run.error = Some(e.to_string());
    }
    progress(1.0);
    // The final state: the event point, the end time, or the last good state before a failure.
    let last = match (run.events.last(), run.last_valid.take()) {
        (Some(e), _) if e.t > state0.t => st.interpolate(e.t),
        (Some(_), _) => state0.clone(),
        (None, Some(s)) => s,
        (None, None) => st.state().clone(),
    };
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
        error: run.error,
        wall_time: Duration::ZERO,
    }
}

/// The stepping loop of [`drive`]; an evaluation failure outside a step ends it as `Err`, a
/// failed step or a state outside the domain through `run.error`.
fn drive_loop<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    st: &mut I,
    sys: &mut Dynamics<'_, M, L, D>,
    scenario: &Scenario,
    conditions: &Conditions,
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
    // An event already true at the start ends the run at once.
    for c in conditions {
        if slots.holds(sys, &state0, c)? {
            run.events.push(Event {
                condition: c.0.clone(),
                t: state0.t,
            });
        }
    }
    if !run.events.is_empty() {
        let row = slots.row(sys, &state0, Work::default())?;
        run.rows.push(row);
        return Ok(());
    }
    if let Err(e) = sys.model().check_state(&state0.q) {
        run.error = Some(state_message(state0.t, &e));
        return Ok(());
    }
    let mut last_report = 0u64;
    loop {
        if let Err(e) = st.step(sys, t_end) {
            run.error = Some(e.to_string());
            return Ok(());
        }
        let (a, b) = (st.previous_time(), st.state().t);
        end.copy_from(st.state());
        // Earliest event in this step, located by bisection on the dense output.
        let mut stop_at = None;
        for c in conditions {
            if slots.holds(sys, &end, c)? {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..200 {
                    if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1.0) {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    st.interpolate_into(mid, &mut probe);
                    if slots.holds(sys, &probe, c)? {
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
        if let Err(state_error) = sys.model().check_state(&end.q) {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                if hi - lo <= 4.0 * f64::EPSILON * hi.abs().max(1.0) {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                st.interpolate_into(mid, &mut probe);
                if sys.model().check_state(&probe.q).is_err() {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            if stop_at.as_ref().is_none_or(|(t, _)| *t > hi) {
                stop_at = None;
                run.error = Some(state_message(end.t, &state_error));
                run.last_valid = Some(st.interpolate(lo));
            }
        }
        let until = match (&stop_at, &run.last_valid) {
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
            if k == 0 {
                probe.copy_from(&state0);
            } else {
                st.interpolate_into(ts, &mut probe);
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
            st.interpolate_into(t, &mut probe);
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
