//! `flexlink eval`: the equations of a model evaluated at one state, as JSON for other tools.

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::{DMatrix, DVector};
use serde_json::{json, Value};

use super::{load, Failure};

/// Evaluate M, K, r, the accelerations and the energies of a model at one state.
#[derive(Debug, clap::Args)]
pub struct Args {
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
pub fn parse_assignments(flag: &str, text: &str) -> Result<BTreeMap<String, f64>, Failure> {
    let mut out = BTreeMap::new();
    for entry in text.split(',').map(str::trim).filter(|e| !e.is_empty()) {
        let (name, value) = entry
            .split_once('=')
            .ok_or_else(|| Failure::usage(format!("--{flag}: `{entry}` is not NAME=VALUE")))?;
        let value: f64 = value.trim().parse().map_err(|_| {
            Failure::usage(format!(
                "--{flag}: value of `{}` is not a number: `{value}`",
                name.trim()
            ))
        })?;
        if out.insert(name.trim().to_string(), value).is_some() {
            return Err(Failure::usage(format!(
                "--{flag}: `{}` is given twice",
                name.trim()
            )));
        }
    }
    Ok(out)
}

/// Checks that `given` names exactly `expected`, and returns the values in that order.
pub fn ordered(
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
        return Err(Failure::usage(format!(
            "--{flag}: unknown name `{unknown}`; expected: {}",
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
pub fn run(args: Args) -> Result<(), Failure> {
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
    let numeric = eom
        .evaluate(&|name| env.get(name).copied())
        .map_err(|e| Failure::runtime(e.to_string()))?;
    let n = coordinates.len();
    let mass = DMatrix::from_fn(n, n, |i, j| numeric.mass[i][j]);
    let stiffness = DMatrix::from_fn(n, n, |i, j| numeric.stiffness[i][j]);
    let force =
        DVector::from_column_slice(&numeric.rhs) - stiffness * DVector::from_column_slice(&q);
    let qdd = mass.clone().cholesky().map(|c| c.solve(&force)).ok_or_else(|| {
        Failure::runtime("the mass matrix is not positive definite at this state, so the accelerations are undefined")
    })?;
    let qdd: Vec<f64> = qdd.iter().copied().collect();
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
