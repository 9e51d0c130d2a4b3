//! The state a command evaluates a model at (`eval`, `eigen`, `linearize`, `bode`): `--param`,
//! `--q`, `--qd` and `--input` checked against the model together, so that every malformed
//! entry, unknown name and missing parameter is reported at once; coordinates, velocities and
//! inputs not named are zero, and the output lists them.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use flexlink::evaluator::at_state::{at_state, AtState, Chosen};
use flexlink::Evaluator;
use flexlink_codegen::EquationsOfMotion;
use serde_json::{json, Value};

use super::Failure;

/// How a command evaluates the model at its state.
#[derive(Debug, clap::Args)]
pub(super) struct EvaluatorArgs {
    /// How the model runs, in f64: `jit` (compiled at run time), `interpreter` (the DAG
    /// interpreter) or `compiled` (the kernel built into the binary). By default a model
    /// file built into the binary runs on its kernel and any other is compiled at run time;
    /// when the run-time compiler refuses a model, the interpreter runs it and one line says
    /// why.
    #[arg(long, conflicts_with = "exact")]
    pub evaluator: Option<Evaluator>,
    /// Evaluate the derived expressions in exact rational arithmetic instead (only sin and
    /// cos rounded): the reference, slow on large meshes.
    #[arg(long)]
    pub exact: bool,
}

/// The model at the state, ready to evaluate: through an evaluator, or the exact expressions.
pub(super) enum Evaluated {
    /// The derived expressions in exact arithmetic.
    Exact,
    /// A model run by an evaluator, its parameters set.
    Model(Chosen),
}

impl Evaluated {
    /// `"exact"`, `"compiled"`, `"jit"` or `"interpreter"`, the JSON key `evaluator`.
    pub(super) fn name(&self) -> &'static str {
        match self {
            Evaluated::Exact => "exact",
            Evaluated::Model(c) => c.evaluator.as_str(),
        }
    }

    /// Why the evaluator is not the one asked for, the JSON key `fallback`.
    pub(super) fn fallback(&self) -> Option<&str> {
        match self {
            Evaluated::Exact => None,
            Evaluated::Model(c) => c.fallback.as_deref(),
        }
    }

    /// Prints the fallback note on stderr (the JSON carries it instead).
    pub(super) fn note(&self, json: bool) {
        if let (Some(note), false) = (self.fallback(), json) {
            eprintln!("note: {note}");
        }
    }

    /// The model, unless the exact expressions are evaluated.
    pub(super) fn model(&self) -> Option<&dyn AtState> {
        match self {
            Evaluated::Exact => None,
            Evaluated::Model(c) => Some(c.model.as_ref()),
        }
    }
}

impl EvaluatorArgs {
    /// The model of `eom` (read from `text`) for the chosen evaluator, with the state's
    /// parameters set.
    pub(super) fn evaluate(
        &self,
        eom: &EquationsOfMotion,
        text: &str,
        state: &State,
    ) -> Result<Evaluated, Failure> {
        if self.exact {
            return Ok(Evaluated::Exact);
        }
        let mut chosen =
            at_state(eom, text, self.evaluator).map_err(|e| Failure::usage(e.to_string()))?;
        let names = eom.parameter_names();
        let values: Vec<f64> = chosen
            .model
            .parameters()
            .iter()
            .map(|p| {
                names
                    .iter()
                    .position(|n| n == p)
                    .map(|i| state.params[i])
                    .ok_or_else(|| {
                        Failure::runtime(format!(
                            "the evaluator's parameter `{p}` is not the model's"
                        ))
                    })
            })
            .collect::<Result<_, _>>()?;
        chosen
            .model
            .set_parameters(&values)
            .map_err(|e| Failure::usage(e.to_string()))?;
        Ok(Evaluated::Model(chosen))
    }
}

/// The flags that give a state, shared by every command that evaluates a model at one.
#[derive(Debug, clap::Args)]
pub(super) struct StateArgs {
    /// Parameter values, `NAME=V,...` (every parameter of the model).
    #[arg(long, default_value = "")]
    pub param: String,
    /// Coordinate values, `NAME=V,...`; coordinates not named are zero (and listed).
    #[arg(long, default_value = "")]
    pub q: String,
    /// Velocities by coordinate name, `NAME=V,...`; velocities not named are zero (and listed).
    #[arg(long, default_value = "")]
    pub qd: String,
    /// Input values, `NAME=V,...`; inputs not named are zero (and listed).
    #[arg(long, default_value = "")]
    pub input: String,
}

/// The names a state left at zero, by flag, in model order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(super) struct Defaulted {
    /// Coordinates.
    pub q: Vec<String>,
    /// Velocities, by coordinate name.
    pub qd: Vec<String>,
    /// Inputs.
    pub input: Vec<String>,
}

impl Defaulted {
    /// `{"q": [..], "qd": [..], "input": [..]}`, the JSON key `defaulted` of every command.
    pub(super) fn json(&self) -> Value {
        json!({"q": self.q, "qd": self.qd, "input": self.input})
    }

    /// `zero by default: --q a,b; --qd c`, or `None` when every name was given.
    pub(super) fn line(&self) -> Option<String> {
        let parts: Vec<String> = [("q", &self.q), ("qd", &self.qd), ("input", &self.input)]
            .iter()
            .filter(|(_, names)| !names.is_empty())
            .map(|(flag, names)| format!("--{flag} {}", names.join(",")))
            .collect();
        (!parts.is_empty()).then(|| format!("zero by default: {}", parts.join("; ")))
    }
}

/// A state checked against a model: every value in the model's order.
#[derive(Clone, Debug)]
pub(super) struct State {
    /// One per parameter, in declaration order.
    pub params: Vec<f64>,
    /// One per coordinate.
    pub q: Vec<f64>,
    /// One per coordinate.
    pub qd: Vec<f64>,
    /// One per input.
    pub inputs: Vec<f64>,
    /// What was left at zero.
    pub defaulted: Defaulted,
}

impl State {
    /// Every symbol's value: parameters, coordinates, `<coord>_dot` velocities, inputs.
    pub(super) fn env(&self, eom: &EquationsOfMotion) -> BTreeMap<String, f64> {
        let mut env = BTreeMap::new();
        for (name, value) in eom.parameter_names().into_iter().zip(&self.params) {
            env.insert(name.to_string(), *value);
        }
        for (i, c) in eom.coordinate_names().into_iter().enumerate() {
            env.insert(c.to_string(), self.q[i]);
            env.insert(format!("{c}_dot"), self.qd[i]);
        }
        for (name, value) in eom.input_names().into_iter().zip(&self.inputs) {
            env.insert(name.to_string(), *value);
        }
        env
    }
}

/// `` `a`, `b` ``.
pub(super) fn listed(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A usage error of several problems, one `error: ` line each (the first one's prefix is
/// printed by the caller).
pub(super) fn usage_errors(problems: Vec<String>) -> Failure {
    let mut text = String::new();
    for (k, p) in problems.iter().enumerate() {
        if k > 0 {
            text.push_str("\nerror: ");
        }
        let _ = write!(text, "{p}");
    }
    if problems.len() > 1 {
        let _ = write!(
            text,
            "\nerror: found {} problems in the flags",
            problems.len()
        );
    }
    Failure::usage(text)
}

/// The values of one flag (`None` when the list is malformed), its problems pushed: a
/// malformed list, or each unknown name.
fn one_flag(
    flag: &str,
    text: &str,
    known: &[&str],
    problems: &mut Vec<String>,
) -> Option<BTreeMap<String, f64>> {
    let given = match flexlink::assign::parse_assignments(text) {
        Ok(given) => given,
        Err(e) => {
            problems.push(format!("--{flag}: {e}"));
            return None;
        }
    };
    for name in given.keys().filter(|k| !known.contains(&k.as_str())) {
        let hint = flexlink::assign::did_you_mean(name, known);
        let expected = if known.is_empty() {
            "the model has none".to_string()
        } else {
            format!("expected: {}", listed(known))
        };
        problems.push(format!("--{flag}: unknown name `{name}`; {hint}{expected}"));
    }
    Some(given)
}

impl StateArgs {
    /// Checks the flags against `eom`: every problem of every flag in one usage error.
    pub(super) fn state(&self, eom: &EquationsOfMotion) -> Result<State, Failure> {
        self.state_and(eom, &[])
    }

    /// [`StateArgs::state`], and the lists of names of other flags (`--freeze`, `--outputs`)
    /// checked with them: `(flag, given, known)`.
    pub(super) fn state_and(
        &self,
        eom: &EquationsOfMotion,
        lists: &[(&str, &[String], &[&str])],
    ) -> Result<State, Failure> {
        let (parameters, coordinates, inputs) = (
            eom.parameter_names(),
            eom.coordinate_names(),
            eom.input_names(),
        );
        let mut problems = Vec::new();
        let params = one_flag("param", &self.param, &parameters, &mut problems);
        let q = one_flag("q", &self.q, &coordinates, &mut problems).unwrap_or_default();
        let qd = one_flag("qd", &self.qd, &coordinates, &mut problems).unwrap_or_default();
        let u = one_flag("input", &self.input, &inputs, &mut problems).unwrap_or_default();
        // A list that did not parse has no names to miss.
        let params =
            params.unwrap_or_else(|| parameters.iter().map(|p| (p.to_string(), 0.0)).collect());
        let missing: Vec<&str> = parameters
            .iter()
            .copied()
            .filter(|p| !params.contains_key(*p))
            .collect();
        if !missing.is_empty() {
            problems.push(format!(
                "--param: missing {}; every parameter must be given: {}",
                listed(&missing),
                listed(&parameters)
            ));
        }
        for (flag, given, known) in lists {
            for name in given.iter().filter(|n| !known.contains(&n.as_str())) {
                let hint = flexlink::assign::did_you_mean(name, known);
                problems.push(format!(
                    "--{flag}: unknown name `{name}`; {hint}expected: {}",
                    listed(known)
                ));
            }
        }
        if !problems.is_empty() {
            return Err(usage_errors(problems));
        }
        let values = |given: &BTreeMap<String, f64>, names: &[&str]| -> (Vec<f64>, Vec<String>) {
            let values = names
                .iter()
                .map(|n| given.get(*n).copied().unwrap_or(0.0))
                .collect();
            let defaulted = names
                .iter()
                .filter(|n| !given.contains_key(**n))
                .map(|n| n.to_string())
                .collect();
            (values, defaulted)
        };
        let (q, q_default) = values(&q, &coordinates);
        let (qd, qd_default) = values(&qd, &coordinates);
        let (inputs, input_default) = values(&u, &inputs);
        Ok(State {
            params: parameters.iter().map(|p| params[*p]).collect(),
            q,
            qd,
            inputs,
            defaulted: Defaulted {
                q: q_default,
                qd: qd_default,
                input: input_default,
            },
        })
    }
}
