//! `flexlink linearize`: A, B, C, D of any model about any state, with its poles and how far
//! the state is from an equilibrium.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

use flexlink_codegen::EquationsOfMotion;
use nalgebra::{Complex, DMatrix};
use serde_json::{json, Value};

use super::eval::{ordered, parse_assignments};
use super::{load, Failure};
use flexlink::linearize::{linearize, Arithmetic, LinearizeError, Options, StateSpace};

/// The model and the state to linearize about (shared with `flexlink bode`).
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Point {
    /// The model file, e.g. model/beam_particle.flex.
    pub model: PathBuf,
    /// Parameter values, `NAME=V,...` (all of them).
    #[arg(long, default_value = "")]
    pub param: String,
    /// Coordinate values, `NAME=V,...`; coordinates not named are zero.
    #[arg(long, default_value = "")]
    pub q: String,
    /// Velocities by coordinate name, `NAME=V,...`; velocities not named are zero.
    #[arg(long, default_value = "")]
    pub qd: String,
    /// Input values at the operating point, `NAME=V,...`; inputs not named are zero.
    #[arg(long, default_value = "")]
    pub input: String,
    /// Coordinates held at their values (and velocities), `NAME,...`: their rows and columns
    /// leave the state.
    #[arg(long, value_delimiter = ',')]
    pub freeze: Vec<String>,
    /// Evaluate in f64 instead of exact arithmetic (faster on large meshes, less accurate
    /// where terms cancel).
    #[arg(long)]
    pub float: bool,
}

/// Linearize a model about a state.
#[derive(Debug, clap::Args)]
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
    /// Names left at zero, by flag.
    pub defaulted: Value,
}

fn known(flag: &str, given: &BTreeMap<String, f64>, allowed: &[&str]) -> Result<(), Failure> {
    match given.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => {
            let list = allowed
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ");
            Err(Failure::usage(format!(
                "--{flag}: unknown name `{k}`; expected: {list}"
            )))
        }
        None => Ok(()),
    }
}

impl Point {
    /// Reads the model and builds the state; unknown or missing names are usage errors.
    pub(super) fn load(&self) -> Result<Given, Failure> {
        let eom = load::equations(&self.model)?;
        let coordinates = eom.coordinate_names();
        let inputs = eom.input_names();
        let params = ordered(
            "param",
            &parse_assignments("param", &self.param)?,
            &eom.parameter_names(),
        )?;
        let q = parse_assignments("q", &self.q)?;
        known("q", &q, &coordinates)?;
        let qd = parse_assignments("qd", &self.qd)?;
        known("qd", &qd, &coordinates)?;
        let u = parse_assignments("input", &self.input)?;
        known("input", &u, &inputs)?;
        let mut env = BTreeMap::new();
        for (name, value) in eom.parameter_names().iter().zip(params) {
            env.insert(name.to_string(), value);
        }
        let missing = |given: &BTreeMap<String, f64>, names: &[&str]| -> Vec<String> {
            names
                .iter()
                .filter(|n| !given.contains_key(**n))
                .map(|n| n.to_string())
                .collect()
        };
        let defaulted = json!({
            "q": missing(&q, &coordinates),
            "qd": missing(&qd, &coordinates),
            "input": missing(&u, &inputs),
        });
        for c in &coordinates {
            env.insert(c.to_string(), q.get(*c).copied().unwrap_or(0.0));
            env.insert(format!("{c}_dot"), qd.get(*c).copied().unwrap_or(0.0));
        }
        for i in &inputs {
            env.insert(i.to_string(), u.get(*i).copied().unwrap_or(0.0));
        }
        if let Some((name, _)) = env.iter().find(|(_, v)| !v.is_finite()) {
            return Err(Failure::usage(format!(
                "value of `{name}` must be a finite number"
            )));
        }
        Ok(Given {
            eom,
            env,
            defaulted,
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
            arithmetic: if self.float {
                Arithmetic::Float
            } else {
                Arithmetic::Exact
            },
        };
        linearize(&given.eom, &|n| given.env.get(n).copied(), &options).map_err(|e| match e {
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

/// Complex numbers as `[re, im]` pairs.
pub(super) fn pairs(v: &[Complex<f64>]) -> Value {
    Value::from(v.iter().map(|c| vec![c.re, c.im]).collect::<Vec<_>>())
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
    let given = args.point.load()?;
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
            "poles": pairs(&poles),
            "defaulted": given.defaulted,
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
        if ss.equilibrium_residual == 0.0 {
            " (an equilibrium)"
        } else {
            ""
        }
    );
    let defaulted: Vec<String> = ["q", "qd", "input"]
        .iter()
        .filter_map(|k| {
            let names: Vec<&str> = given.defaulted[*k]
                .as_array()?
                .iter()
                .filter_map(Value::as_str)
                .collect();
            (!names.is_empty()).then(|| format!("--{k} {}", names.join(",")))
        })
        .collect();
    if !defaulted.is_empty() {
        let _ = writeln!(out, "zero by default: {}", defaulted.join("; "));
    }
    print!("{out}");
    Ok(())
}
