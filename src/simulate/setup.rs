//! Setting up a run from a scenario: parameters, input laws, stop conditions, recorded
//! expressions and the CSV columns, each checked against the model with a location.

use flexlink_codegen::{language::Ast, language::Condition};

use super::events::Watch;
use super::expr::{compile, CompileError, Compiled, CompiledCondition};
use super::scenario::MAX_ROWS;
use super::scenario::{Location, Scenario, ScenarioError, Value};
use crate::model::{Allocator, DefaultAllocator, Dim, Model, Units};

pub(super) fn located(v: &Value<String>, e: CompileError, what: &str) -> ScenarioError {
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

pub(super) fn parse_error(
    v: &Value<String>,
    pos: flexlink_codegen::Pos,
    message: &str,
    what: &str,
) -> ScenarioError {
    let message = if v.value.trim().is_empty() {
        "the expression is empty: write one, e.g. `0`".to_string()
    } else {
        format!("malformed expression `{}`: {message}", v.value)
    };
    located(v, CompileError { pos, message }, what)
}

/// Slot layout of the expression environment:
/// `t, q.., q_dot.., params.., inputs.., <prescribed>_force.., outputs.., kinetic, potential,
/// energy`.
pub(super) struct Layout {
    /// The name of every slot.
    pub(super) names: Vec<String>,
    /// Slots that input expressions may read (t, state, parameters).
    pub(super) input_visible: usize,
}

impl Layout {
    pub(super) fn new(
        coords: &[String],
        params: &[String],
        inputs: &[String],
        prescribed: &[String],
        outputs: &[String],
    ) -> Self {
        let mut names = vec!["t".to_string()];
        names.extend(coords.iter().cloned());
        names.extend(coords.iter().map(|c| format!("{c}_dot")));
        names.extend(params.iter().cloned());
        let input_visible = names.len();
        names.extend(inputs.iter().cloned());
        names.extend(prescribed.iter().map(|c| format!("{c}_force")));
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
pub(super) fn with_known(mut e: ScenarioError, layout: &Layout, limit: usize) -> ScenarioError {
    if let Some(name) = unknown_name(&e.message) {
        let known: Vec<&str> = layout.names[..limit].iter().map(String::as_str).collect();
        let hint = crate::assign::did_you_mean(name, &known);
        e.message = format!("{}; {hint}known: {}", e.message, layout.known(limit));
    }
    e
}

/// The name of an "unknown name `x`" message.
fn unknown_name(message: &str) -> Option<&str> {
    message.strip_prefix("unknown name `")?.split('`').next()
}

/// The "did you mean" hint for `name` among `names` (empty when none is close).
fn hint(name: &str, names: &[String]) -> String {
    let known: Vec<&str> = names.iter().map(String::as_str).collect();
    crate::assign::did_you_mean(name, &known)
}

pub(super) fn names_list(names: &[String]) -> String {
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
pub(super) fn by_name(
    values: &[Value<f64>],
    names: &[String],
    table: &str,
    what: &str,
) -> Result<Vec<Option<f64>>, ScenarioError> {
    let mut out = vec![None; names.len()];
    // An index, not a search per value: a mesh's initial state names thousands of coordinates.
    let index: std::collections::HashMap<&str, usize> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), i))
        .rev()
        .collect();
    for v in values {
        match index.get(v.name.as_str()).copied() {
            Some(i) => out[i] = Some(v.value),
            None => {
                return Err(ScenarioError {
                    location: v.at.clone(),
                    message: format!(
                        "unknown {what} `{}` in [{table}]; {}the model's {what}s: {}",
                        v.name,
                        hint(&v.name, names),
                        names_list(names)
                    ),
                })
            }
        }
    }
    Ok(out)
}

/// The parameter values in the model's order; every one must be given.
pub(super) fn parameter_values<D: Dim, M: Model<D> + ?Sized>(
    model: &mut M,
    scenario: &Scenario,
    params: &[String],
) -> Result<Vec<f64>, ScenarioError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let given = by_name(&scenario.params, params, "params", "parameter")?;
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
                names_list(params)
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
    Ok(param_values)
}

/// The compiled law of every input (`None`: zero).
pub(super) fn input_laws(
    scenario: &Scenario,
    input_names: &[String],
    layout: &Layout,
) -> Result<Vec<Option<Compiled>>, ScenarioError> {
    let mut laws: Vec<Option<Compiled>> = (0..input_names.len()).map(|_| None).collect();
    for v in &scenario.inputs {
        let Some(i) = input_names.iter().position(|n| *n == v.name) else {
            return Err(ScenarioError {
                location: v.at.clone(),
                message: format!(
                    "unknown input `{}` in [inputs]; {}the model's inputs: {}",
                    v.name,
                    hint(&v.name, input_names),
                    names_list(input_names)
                ),
            });
        };
        let what = format!("[inputs] `{}`", v.name);
        let ast = Ast::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let f = compile(&ast, &layout.slot(layout.input_visible))
            .map_err(|e| with_known(located(v, e, &what), layout, layout.input_visible))?;
        laws[i] = Some(f);
    }
    Ok(laws)
}

/// The `stop_when` and `record_when` conditions, each compiled with whether it reads more
/// than `t`, the state and the parameters.
pub(super) fn watches(scenario: &Scenario, layout: &Layout) -> Result<Vec<Watch>, ScenarioError> {
    let mut out = Vec::new();
    for (list, stops) in [(&scenario.stop_when, true), (&scenario.record_when, false)] {
        for (text, condition, derived) in conditions(list, layout)? {
            out.push(Watch {
                text,
                condition,
                derived,
                stops,
            });
        }
    }
    Ok(out)
}

/// Conditions, each with its text and whether it reads model outputs.
fn conditions(
    list: &[Value<String>],
    layout: &Layout,
) -> Result<Vec<(String, CompiledCondition, bool)>, ScenarioError> {
    let all = layout.names.len();
    let mut conditions = Vec::new();
    for v in list {
        let what = format!("`{}`", v.name);
        let c =
            Condition::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let c = CompiledCondition::new(&c, &layout.slot(all))
            .map_err(|e| with_known(located(v, e, &what), layout, all))?;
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
    Ok(conditions)
}

/// The `[record]` expressions, compiled.
pub(super) fn recorded(
    scenario: &Scenario,
    layout: &Layout,
) -> Result<Vec<(String, Compiled)>, ScenarioError> {
    let all = layout.names.len();
    let mut records = Vec::new();
    for v in &scenario.record {
        let what = format!("[record] `{}`", v.name);
        let ast = Ast::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let f = compile(&ast, &layout.slot(all))
            .map_err(|e| with_known(located(v, e, &what), layout, all))?;
        records.push((v.name.clone(), f));
    }

    Ok(records)
}

/// The CSV columns: time, coordinates, velocities, energies, inputs, the forces of the
/// prescribed coordinates, outputs, records.
pub(super) fn column_names(
    coords: &[String],
    input_names: &[String],
    prescribed: &[String],
    output_names: &[String],
    records: &[(String, Compiled)],
) -> Vec<String> {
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
    columns.extend(prescribed.iter().map(|c| format!("{c}_force")));
    columns.extend(output_names.iter().cloned());
    columns.extend(records.iter().map(|(n, _)| n.clone()));
    columns
}

/// The unit of each CSV column: `s` for time, the model's units for coordinates, inputs and
/// outputs, theirs per second for velocities, `J` for energies and work; `""` where nothing is
/// known (a `[record]` column, a coordinate declared without a unit).
pub(super) fn column_units(
    units: &Units,
    columns: &[String],
    coords: &[String],
    input_names: &[String],
    output_names: &[String],
) -> Vec<String> {
    let of = |list: &[String], i: usize| list.get(i).cloned().unwrap_or_default();
    let per_second = |u: String| match u.as_str() {
        "" => "1/s".to_string(),
        u if u.contains(' ') || u.contains('/') => format!("({u})/s"),
        u => format!("{u}/s"),
    };
    let mut out = vec!["s".to_string()];
    out.extend((0..coords.len()).map(|i| of(&units.coordinates, i)));
    out.extend((0..coords.len()).map(|i| per_second(of(&units.coordinates, i))));
    out.extend(std::iter::repeat_n("J".to_string(), 6));
    out.extend((0..input_names.len()).map(|i| of(&units.inputs, i)));
    out.extend((0..output_names.len()).map(|i| of(&units.outputs, i)));
    out.resize(columns.len(), String::new());
    out
}

/// The plotted panels, each a list of columns (`x:y` is a path), checked against the columns;
/// the curves of one panel share their horizontal axis.
pub(super) fn plot_columns(
    scenario: &Scenario,
    columns: &[String],
    coords: &[String],
) -> Result<Vec<Vec<String>>, ScenarioError> {
    let mut plot = Vec::new();
    for panel in &scenario.plot {
        let mut names: Vec<String> = Vec::new();
        for v in panel {
            // `x:y` draws column y against column x (a path), any other entry against time.
            let mut parts = v.value.splitn(2, ':');
            if let Some(bad) = parts.find(|c| !columns.iter().any(|k| k == c)) {
                return Err(ScenarioError {
                    location: v.at.clone(),
                    message: format!(
                        "unknown column `{bad}` in `plot`; the columns: {}",
                        names_list(columns)
                    ),
                });
            }
            let x_of = |s: &str| s.split_once(':').map_or("t", |(x, _)| x).to_string();
            if let Some(first) = names.first() {
                if x_of(first) != x_of(&v.value) {
                    return Err(ScenarioError {
                        location: v.at.clone(),
                        message: format!(
                            "`{}` and `{first}` share a panel but not a horizontal axis (`{}` and `{}`); give each its own panel",
                            v.value,
                            x_of(&v.value),
                            x_of(first)
                        ),
                    });
                }
            }
            names.push(v.value.clone());
        }
        plot.push(names);
    }
    if plot.is_empty() {
        plot.extend(coords.iter().map(|c| vec![c.clone()]));
        plot.push(vec!["energy".into()]);
    }
    Ok(plot)
}

/// Refuses an output grid with more rows than [`MAX_ROWS`].
pub(super) fn check_rows(scenario: &Scenario) -> Result<(), ScenarioError> {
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

    Ok(())
}
