//! `flexlink eval`: the equations of a model evaluated at one state, as JSON for other tools.

use std::collections::BTreeMap;
use std::path::PathBuf;

use flexlink_codegen::{equations::solve_positive_definite, Rational};
use serde_json::{json, Value};

use flexlink::evaluator::at_state::AtState;

use super::state::{EvaluatorArgs, State, StateArgs};
use super::{load, Failure};

/// Evaluate M, K, r, the accelerations and the energies of a model at one state.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    /// The model file, e.g. model/beam_particle.flex.
    pub model: PathBuf,
    #[command(flatten)]
    pub state: StateArgs,
    #[command(flatten)]
    pub evaluator: EvaluatorArgs,
    /// Print one JSON object (the default output is also JSON; the flag is accepted for scripts).
    #[arg(long)]
    pub json: bool,
}

/// The exact values of `NAME=V,...` (already checked by the state's parser): the decimal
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
    let (eom, text) = load::equations_and_text(&args.model)?;
    let coordinates = eom.coordinate_names();
    let state = args.state.state(&eom)?;
    let evaluated = args.evaluator.evaluate(&eom, &text, &state)?;
    let (numeric, qdd) = match evaluated.model() {
        None => exact(&args, &eom, &state)?,
        Some(model) => {
            let values = through(model, &state)?;
            // A value that is not finite (a parameter that zeroes a denominator): the exact
            // expressions name its cause.
            let (n, qdd) = &values;
            let all = n
                .mass
                .iter()
                .chain(&n.stiffness)
                .flatten()
                .chain(&n.rhs)
                .chain(qdd);
            if !all.chain([&n.kinetic, &n.potential]).all(|x| x.is_finite()) {
                exact(&args, &eom, &state)?;
            }
            values
        }
    };
    let out = json!({
        "model": eom.name,
        "coordinates": coordinates,
        "mass_matrix": matrix("mass_matrix", &numeric.mass)?,
        "stiffness": matrix("stiffness", &numeric.stiffness)?,
        "rhs": numeric.rhs.iter().map(|x| finite("rhs", *x)).collect::<Result<Vec<_>, _>>()?,
        "qdd": qdd.iter().map(|x| finite("qdd", *x)).collect::<Result<Vec<_>, _>>()?,
        "kinetic_energy": finite("kinetic_energy", numeric.kinetic)?,
        "potential_energy": finite("potential_energy", numeric.potential)?,
        "defaulted": state.defaulted.json(),
        "evaluator": evaluated.name(),
        "fallback": evaluated.fallback(),
    });
    let _ = args.json;
    println!("{out}");
    Ok(())
}

const NOT_POSITIVE_DEFINITE: &str =
    "the mass matrix is not positive definite at this state, so the accelerations are undefined";

/// M, K, r, the energies and the accelerations from a model's evaluator, in f64.
fn through(
    model: &dyn AtState,
    state: &State,
) -> Result<(flexlink_codegen::NumericEquations, Vec<f64>), Failure> {
    model
        .check_state(&state.q)
        .map_err(|e| Failure::runtime(e.to_string()))?;
    let v = model
        .values(&state.q, &state.qd, &state.inputs)
        .map_err(|e| Failure::runtime(e.to_string()))?;
    let force = &v.rhs - &v.stiffness * nalgebra::DVector::from_column_slice(&state.q);
    let qdd = v
        .mass
        .clone()
        .cholesky()
        .ok_or_else(|| Failure::runtime(NOT_POSITIVE_DEFINITE))?
        .solve(&force);
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        m.row_iter().map(|r| r.iter().copied().collect()).collect()
    };
    let numeric = flexlink_codegen::NumericEquations {
        mass: rows(&v.mass),
        stiffness: rows(&v.stiffness),
        rhs: v.rhs.iter().copied().collect(),
        kinetic: v.kinetic,
        potential: v.potential,
        outputs: Vec::new(),
    };
    Ok((numeric, qdd.iter().copied().collect()))
}

/// M, K, r, the energies and the accelerations in exact arithmetic.
fn exact(
    args: &Args,
    eom: &flexlink_codegen::EquationsOfMotion,
    state: &State,
) -> Result<(flexlink_codegen::NumericEquations, Vec<f64>), Failure> {
    let coordinates = eom.coordinate_names();
    let env = state.env(eom);
    // Exact arithmetic: each value is taken as the decimal the user wrote (or its exact binary
    // value), so entries whose expanded terms cancel, and the solve for the accelerations, lose
    // nothing; only sin and cos are rounded, once, and every printed number once at the end.
    // Names not given are exactly zero.
    let mut exact: BTreeMap<String, Rational> = env
        .keys()
        .map(|name| (name.clone(), Rational::ZERO))
        .collect();
    exact.extend(exact_assignments(&args.state.param));
    exact.extend(exact_assignments(&args.state.q));
    exact.extend(exact_assignments(&args.state.input));
    for (name, value) in exact_assignments(&args.state.qd) {
        exact.insert(format!("{name}_dot"), value);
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
    let qdd = solve_positive_definite(&equations.mass, &force)
        .ok_or_else(|| Failure::runtime(NOT_POSITIVE_DEFINITE))?;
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
    Ok((numeric, qdd))
}
