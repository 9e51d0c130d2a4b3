//! The simulation loop: binds a scenario to a model, integrates, samples the dense output at
//! the output interval, integrates the input power, watches the stop events, and keeps every
//! row computed even when the run fails.

use std::time::{Duration, Instant};

use flexlink_codegen::{Ast, Condition};

use super::expr::{compile, CompileError, Compiled, CompiledCondition};
use super::scenario::{Location, Method, Scenario, ScenarioError, Value};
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
    let q0 =
        Vector::from_iterator_generic(dim, Const::<1>, q0.into_iter().map(|v| v.unwrap_or(0.0)));
    let qd0 =
        Vector::from_iterator_generic(dim, Const::<1>, qd0.into_iter().map(|v| v.unwrap_or(0.0)));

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
        evaluator: String::new(),
        method: Method::Dopri5,
        columns: Vec::new(),
        rows: run.rows,
        coordinates: Vec::new(),
        plot: Vec::new(),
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
