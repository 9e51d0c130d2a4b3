//! `flexlink eval`: the equations of a model evaluated at one state, as JSON for other tools.

use std::collections::BTreeMap;
use std::path::PathBuf;

use flexlink_codegen::{equations::solve_positive_definite, Rational};
use serde_json::{json, Value};

use super::{load, Failure};

/// Evaluate M, K, r, the accelerations and the energies of a model at one state.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// The model file, e.g. model/beam_particle.flex.
    pub model: PathBuf,
    /// Parameter values, `NAME=V,...`.
    #[arg(long, default_value = "")]
    pub param: String,
    /// Coordinate values, `NAME=V,...`.
    #[arg(long, default_value = "")]
    pub q: String,
    /// Velocities by coordinate name, `NAME=V,...`.
    #[arg(long, default_value = "")]
    pub qd: String,
    /// Input values, `NAME=V,...`.
    #[arg(long, default_value = "")]
    pub input: String,
    /// Print one JSON object (the default output is also JSON; the flag is accepted for scripts).
    #[arg(long)]
    pub json: bool,
}

/// Parses `a=1,b=2.5` into ordered pairs; a malformed entry is a usage error.
pub(super) fn parse_assignments(flag: &str, text: &str) -> Result<BTreeMap<String, f64>, Failure> {
    flexlink::assign::parse_assignments(text).map_err(|e| Failure::usage(format!("--{flag}: {e}")))
}

/// The exact values of `NAME=V,...` (already checked by [`parse_assignments`]): the decimal
/// as written, or the parsed double's exact binary value for other spellings (`1e-3` is a
/// decimal too; `inf` is rejected earlier).
fn exact_assignments(text: &str) -> BTreeMap<String, Rational> {
    let mut out = BTreeMap::new();
    for (name, value) in text.split(',').filter_map(|e| e.split_once('=')) {
        let value = value.trim();
        let parsed: f64 = value.parse().unwrap_or(f64::NAN);
        let unsigned = value.trim_start_matches(['+', '-']);
        let decimal = Rational::from_decimal(unsigned)
            .map(|q| if value.starts_with('-') { -q } else { q })
            .filter(|q| q.to_f64() == parsed);
        if let Some(q) = decimal.or_else(|| Rational::from_f64(parsed)) {
            out.insert(name.trim().to_string(), q);
        }
    }
    out
}

/// Checks that `given` names exactly `expected`, and returns the values in that order.
pub(super) fn ordered(
    flag: &str,
    given: &BTreeMap<String, f64>,
    expected: &[&str],
) -> Result<Vec<f64>, Failure> {
    let list = || {
        expected
            .iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let Some(unknown) = given.keys().find(|k| !expected.contains(&k.as_str())) {
        let hint = flexlink::assign::did_you_mean(unknown, expected);
        return Err(Failure::usage(format!(
            "--{flag}: unknown name `{unknown}`; {hint}expected: {}",
            list()
        )));
    }
    let missing: Vec<String> = expected
        .iter()
        .filter(|n| !given.contains_key(**n))
        .map(|n| format!("`{n}`"))
        .collect();
    if !missing.is_empty() {
        return Err(Failure::usage(format!(
            "--{flag}: missing {}; expected: {}",
            missing.join(", "),
            list()
        )));
    }
    Ok(expected.iter().map(|n| given[*n]).collect())
}

fn finite(name: &str, x: f64) -> Result<Value, Failure> {
    if x.is_finite() {
        Ok(json!(x))
    } else {
        Err(Failure::runtime(format!(
            "`{name}` evaluates to {x} at this state"
        )))
    }
}

fn matrix(name: &str, m: &[Vec<f64>]) -> Result<Value, Failure> {
    m.iter()
        .map(|row| {
            row.iter()
                .map(|x| finite(name, *x))
                .collect::<Result<Vec<_>, _>>()
                .map(Value::Array)
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Value::Array)
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let eom = load::equations(&args.model)?;
    let coordinates = eom.coordinate_names();
    let params = ordered(
        "param",
        &parse_assignments("param", &args.param)?,
        &eom.parameter_names(),
    )?;
    let q = ordered("q", &parse_assignments("q", &args.q)?, &coordinates)?;
    let qd = ordered("qd", &parse_assignments("qd", &args.qd)?, &coordinates)?;
    let inputs = ordered(
        "input",
        &parse_assignments("input", &args.input)?,
        &eom.input_names(),
    )?;
    let mut env: BTreeMap<String, f64> = BTreeMap::new();
    let names = eom.parameter_names().into_iter().zip(params);
    let names = names.chain(coordinates.iter().copied().zip(q.iter().copied()));
    let velocities: Vec<String> = coordinates.iter().map(|c| format!("{c}_dot")).collect();
    for (name, value) in names
        .map(|(n, v)| (n.to_string(), v))
        .chain(velocities.into_iter().zip(qd))
    {
        env.insert(name, value);
    }
    for (name, value) in eom.input_names().into_iter().zip(inputs) {
        env.insert(name.to_string(), value);
    }
    // Exact arithmetic: each value is taken as the decimal the user wrote (or its exact binary
    // value), so entries whose expanded terms cancel, and the solve for the accelerations, lose
    // nothing; only sin and cos are rounded, once, and every printed number once at the end.
    let mut exact: BTreeMap<String, Rational> = BTreeMap::new();
    exact.extend(exact_assignments(&args.param));
    exact.extend(exact_assignments(&args.q));
    exact.extend(exact_assignments(&args.input));
    for (name, value) in exact_assignments(&args.qd) {
        exact.insert(format!("{name}_dot"), value);
    }
    if let Some(missing) = env.keys().find(|k| !exact.contains_key(*k)) {
        return Err(Failure::usage(format!(
            "value of `{missing}` must be a finite number"
        )));
    }
    let equations = eom
        .evaluate_exact(&|name| exact.get(name).cloned())
        .map_err(|e| Failure::runtime(e.to_string()))?;
    let force: Vec<Rational> = (0..coordinates.len())
        .map(|i| {
            let kq = coordinates
                .iter()
                .enumerate()
                .fold(Rational::ZERO, |acc, (j, c)| {
                    &acc + &(&equations.stiffness[i][j] * &exact[*c])
                });
            &equations.rhs[i] - &kq
        })
        .collect();
    let qdd = solve_positive_definite(&equations.mass, &force).ok_or_else(|| {
        Failure::runtime("the mass matrix is not positive definite at this state, so the accelerations are undefined")
    })?;
    let to_f64 = |m: &Vec<Vec<Rational>>| -> Vec<Vec<f64>> {
        m.iter()
            .map(|row| row.iter().map(Rational::to_f64).collect())
            .collect()
    };
    let numeric = flexlink_codegen::NumericEquations {
        mass: to_f64(&equations.mass),
        stiffness: to_f64(&equations.stiffness),
        rhs: equations.rhs.iter().map(Rational::to_f64).collect(),
        kinetic: equations.kinetic.to_f64(),
        potential: equations.potential.to_f64(),
        outputs: Vec::new(),
    };
    let qdd: Vec<f64> = qdd.iter().map(Rational::to_f64).collect();
    let out = json!({
        "model": eom.name,
        "coordinates": coordinates,
        "mass_matrix": matrix("mass_matrix", &numeric.mass)?,
        "stiffness": matrix("stiffness", &numeric.stiffness)?,
        "rhs": numeric.rhs.iter().map(|x| finite("rhs", *x)).collect::<Result<Vec<_>, _>>()?,
        "qdd": qdd.iter().map(|x| finite("qdd", *x)).collect::<Result<Vec<_>, _>>()?,
        "kinetic_energy": finite("kinetic_energy", numeric.kinetic)?,
        "potential_energy": finite("potential_energy", numeric.potential)?,
    });
    let _ = args.json;
    println!("{out}");
    Ok(())
}
