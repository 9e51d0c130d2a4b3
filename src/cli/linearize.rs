//! `flexlink linearize`: A, B, C, D of any model about any state, with its poles and how far
//! the state is from an equilibrium.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

use flexlink_codegen::EquationsOfMotion;
use nalgebra::{Complex, DMatrix};
use serde_json::{json, Value};

use super::state::{Defaulted, Evaluated, EvaluatorArgs, State, StateArgs};
use super::{load, Failure};
use flexlink::linearize::{
    linearize, linearize_model, Arithmetic, LinearizeError, Options, StateSpace,
};

/// The model and the state to linearize about (shared with `flexlink bode`).
#[derive(Debug, clap::Args)]
pub(super) struct Point {
    /// The model file, e.g. model/beam_particle.flex.
    pub model: PathBuf,
    #[command(flatten)]
    pub state: StateArgs,
    /// Coordinates held at their values (and velocities), `NAME,...`: their rows and columns
    /// leave the state.
    #[arg(long, value_delimiter = ',')]
    pub freeze: Vec<String>,
    #[command(flatten)]
    pub evaluator: EvaluatorArgs,
}

/// Linearize a model about a state.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    #[command(flatten)]
    pub point: Point,
    /// Outputs, `NAME,...`: named outputs or coordinates (default: every named output, then
    /// every free coordinate).
    #[arg(long, value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// The state given on the command line, checked against the model.
pub(super) struct Given {
    /// The derived model.
    pub eom: EquationsOfMotion,
    /// Every symbol's value: parameters, coordinates, `<coord>_dot` velocities, inputs.
    pub env: BTreeMap<String, f64>,
    /// Names left at zero.
    pub defaulted: Defaulted,
    /// The values in model order.
    pub state: State,
    /// How the model is evaluated.
    pub evaluated: Evaluated,
}

impl Point {
    /// Reads the model and builds the state; unknown or missing names are usage errors.
    /// `outputs` are the names of the outputs flag (`--outputs`, or bode's `--to-output`).
    pub(super) fn load(&self, (flag, outputs): (&str, &[String])) -> Result<Given, Failure> {
        let (eom, text) = load::equations_and_text(&self.model)?;
        let coordinates = eom.coordinate_names();
        let mut known_outputs: Vec<&str> = eom
            .outputs
            .iter()
            .map(|(d, _)| d.name.name.as_str())
            .collect();
        known_outputs.extend(&coordinates);
        let state = self.state.state_and(
            &eom,
            &[
                ("freeze", &self.freeze, &coordinates),
                (flag, outputs, &known_outputs),
            ],
        )?;
        let evaluated = self.evaluator.evaluate(&eom, &text, &state)?;
        Ok(Given {
            env: state.env(&eom),
            defaulted: state.defaulted.clone(),
            state,
            evaluated,
            eom,
        })
    }

    /// Linearizes the model about the state with the chosen outputs.
    pub(super) fn linearize(
        &self,
        given: &Given,
        outputs: Option<Vec<String>>,
    ) -> Result<StateSpace, Failure> {
        let options = Options {
            freeze: self.freeze.clone(),
            outputs,
            arithmetic: Arithmetic::Exact,
        };
        let env = |n: &str| given.env.get(n).copied();
        let s = &given.state;
        match given.evaluated.model() {
            None => linearize(&given.eom, &env, &options),
            Some(model) => {
                linearize_model(&given.eom, model, (&s.q, &s.qd, &s.inputs), &env, &options)
            }
        }
        .map_err(|e| match e {
            LinearizeError::UnknownCoordinate { .. }
            | LinearizeError::UnknownOutput { .. }
            | LinearizeError::FrozenOutput { .. }
            | LinearizeError::NothingFree
            | LinearizeError::NotFinite { .. } => Failure::usage(e.to_string()),
            other => Failure::runtime(other.to_string()),
        })
    }
}

/// A matrix as a list of rows.
pub(super) fn rows(m: &DMatrix<f64>) -> Value {
    Value::from(
        (0..m.nrows())
            .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
    )
}

/// Complex numbers as `{"re": .., "im": ..}` objects, the one JSON form of every command.
pub(super) fn complex_list(v: &[Complex<f64>]) -> Value {
    Value::from(
        v.iter()
            .map(|c| json!({"re": c.re, "im": c.im}))
            .collect::<Vec<_>>(),
    )
}

/// A complex number for people: `-1.5`, `+2i`, `-0.1+3i`.
pub(super) fn fmt_complex(c: &Complex<f64>) -> String {
    if c.im == 0.0 {
        format!("{:.6e}", c.re)
    } else {
        format!("{:.6e}{:+.6e}i", c.re, c.im)
    }
}

fn print_matrix(out: &mut String, name: &str, m: &DMatrix<f64>, rows: &[String], cols: &[String]) {
    let _ = writeln!(out, "{name} ({} x {}):", m.nrows(), m.ncols());
    if m.ncols() == 0 || m.nrows() == 0 {
        return;
    }
    let width = rows.iter().map(String::len).max().unwrap_or(0);
    let _ = write!(out, "  {:>width$}", "");
    for c in cols {
        let _ = write!(out, " {c:>13}");
    }
    let _ = writeln!(out);
    for (i, r) in rows.iter().enumerate() {
        let _ = write!(out, "  {r:>width$}");
        for j in 0..m.ncols() {
            let _ = write!(out, " {:>13.6e}", m[(i, j)]);
        }
        let _ = writeln!(out);
    }
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let given = args.point.load(("outputs", &args.outputs))?;
    given.evaluated.note(args.json);
    let outputs = (!args.outputs.is_empty()).then(|| args.outputs.clone());
    let ss = args.point.linearize(&given, outputs)?;
    let poles = ss.poles();
    if args.json {
        let out = json!({
            "model": given.eom.name,
            "state": ss.state,
            "inputs": ss.inputs,
            "outputs": ss.outputs,
            "a": rows(&ss.a),
            "b": rows(&ss.b),
            "c": rows(&ss.c),
            "d": rows(&ss.d),
            "equilibrium_residual": ss.equilibrium_residual,
            "equilibrium_tolerance": ss.equilibrium_tolerance,
            "equilibrium": ss.equilibrium_residual <= ss.equilibrium_tolerance,
            "poles": complex_list(&poles),
            "defaulted": given.defaulted.json(),
            "evaluator": given.evaluated.name(),
            "fallback": given.evaluated.fallback(),
        });
        println!("{out}");
        return Ok(());
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "model {}: state x = [{}], inputs [{}], outputs y = [{}]{}",
        given.eom.name,
        ss.state.join(", "),
        ss.inputs.join(", "),
        ss.outputs.join(", "),
        if ss.frozen.is_empty() {
            String::new()
        } else {
            format!(" (frozen: {})", ss.frozen.join(", "))
        }
    );
    let derivatives: Vec<String> = ss.state.iter().map(|s| format!("d/dt {s}")).collect();
    print_matrix(&mut out, "A = df/dx", &ss.a, &derivatives, &ss.state);
    print_matrix(&mut out, "B = df/du", &ss.b, &derivatives, &ss.inputs);
    print_matrix(&mut out, "C = dy/dx", &ss.c, &ss.outputs, &ss.state);
    print_matrix(&mut out, "D = dy/du", &ss.d, &ss.outputs, &ss.inputs);
    let _ = writeln!(out, "poles:");
    for p in &poles {
        let _ = writeln!(out, "  {}", fmt_complex(p));
    }
    let _ = writeln!(
        out,
        "equilibrium residual |q''| = {:.3e}{}",
        ss.equilibrium_residual,
        if ss.equilibrium_residual <= ss.equilibrium_tolerance {
            " (an equilibrium)"
        } else {
            ""
        }
    );
    if let Some(line) = given.defaulted.line() {
        let _ = writeln!(out, "{line}");
    }
    print!("{out}");
    Ok(())
}
