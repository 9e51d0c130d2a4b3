//! `flexlink eigen`: natural frequencies and mode shapes of any model about a configuration.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde_json::json;

use super::eval::{ordered, parse_assignments};
use super::{load, Failure};

/// Small-oscillation frequencies and mode shapes about a configuration.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// The model file.
    pub model: PathBuf,
    /// Parameter values, `NAME=V,...` (all of them).
    #[arg(long, default_value = "")]
    pub param: String,
    /// The configuration, `NAME=V,...`; coordinates not named are zero (and listed as
    /// defaulted).
    #[arg(long, default_value = "")]
    pub q: String,
    /// Velocities held during the motion by coordinate name, e.g. a steady hub rate `theta=5`;
    /// others are zero (and listed as defaulted).
    #[arg(long, default_value = "")]
    pub qd: String,
    /// Constant input values; unnamed inputs are zero.
    #[arg(long, default_value = "")]
    pub input: String,
    /// Coordinates held fixed, `NAME,...` (e.g. `u,theta` for the beam's own modes).
    #[arg(long, value_delimiter = ',')]
    pub freeze: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

fn subset(flag: &str, given: &BTreeMap<String, f64>, allowed: &[&str]) -> Result<(), Failure> {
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

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let eom = load::equations(&args.model)?;
    let coordinates = eom.coordinate_names();
    let params = ordered(
        "param",
        &parse_assignments("param", &args.param)?,
        &eom.parameter_names(),
    )?;
    let q = parse_assignments("q", &args.q)?;
    subset("q", &q, &coordinates)?;
    let qd = parse_assignments("qd", &args.qd)?;
    subset("qd", &qd, &coordinates)?;
    // Coordinates and velocities not given are zero; the output says which.
    let mut defaulted: Vec<String> = coordinates
        .iter()
        .filter(|c| !q.contains_key(**c))
        .map(|c| c.to_string())
        .collect();
    defaulted.extend(
        coordinates
            .iter()
            .filter(|c| !qd.contains_key(**c))
            .map(|c| format!("{c}_dot")),
    );
    let q: Vec<f64> = coordinates
        .iter()
        .map(|c| q.get(*c).copied().unwrap_or(0.0))
        .collect();
    let inputs = parse_assignments("input", &args.input)?;
    subset("input", &inputs, &eom.input_names())?;
    let mut env: BTreeMap<String, f64> = BTreeMap::new();
    for (name, value) in eom
        .parameter_names()
        .iter()
        .zip(params)
        .chain(coordinates.iter().zip(q.iter().copied()))
    {
        env.insert(name.to_string(), value);
    }
    for c in &coordinates {
        env.insert(format!("{c}_dot"), qd.get(*c).copied().unwrap_or(0.0));
    }
    for i in eom.input_names() {
        env.insert(i.to_string(), inputs.get(i).copied().unwrap_or(0.0));
    }
    let result = flexlink::eigen::small_oscillations(&eom, &|n| env.get(n).copied(), &args.freeze)
        .map_err(|e| Failure::runtime(e.to_string()))?;
    if args.json {
        let modes: Vec<_> = result
            .modes
            .iter()
            .map(|m| {
                let shape: serde_json::Map<String, serde_json::Value> = result
                    .free
                    .iter()
                    .cloned()
                    .zip(m.shape.iter().map(|x| json!(x)))
                    .collect();
                json!({
                    "eigenvalue": m.eigenvalue,
                    "omega": m.omega,
                    "frequency_hz": m.omega / std::f64::consts::TAU,
                    "stable": m.eigenvalue > 0.0,
                    "shape": shape,
                })
            })
            .collect();
        let out = json!({
            "model": eom.name,
            "free": result.free,
            "frozen": result.frozen,
            "modes": modes,
            "equilibrium_residual": result.equilibrium_residual,
            "asymmetry": result.asymmetry,
            "damping_norm": result.damping_norm,
            "defaulted": defaulted,
        });
        println!("{out}");
        return Ok(());
    }
    println!(
        "model {}: free {} (frozen: {})",
        eom.name,
        result.free.join(", "),
        if result.frozen.is_empty() {
            "none".into()
        } else {
            result.frozen.join(", ")
        }
    );
    if !defaulted.is_empty() {
        println!("zero by default: {}", defaulted.join(", "));
    }
    println!(
        "{:>4} {:>16} {:>14}  shape",
        "mode", "omega [rad/s]", "f [Hz]"
    );
    for (k, m) in result.modes.iter().enumerate() {
        let shape: Vec<String> = result
            .free
            .iter()
            .zip(&m.shape)
            .map(|(n, x)| format!("{n}={x:+.4}"))
            .collect();
        println!(
            "{:>4} {:>16.6} {:>14.6}  {}",
            k + 1,
            m.omega,
            m.omega / std::f64::consts::TAU,
            shape.join(" ")
        );
    }
    println!("equilibrium residual |r - K q| = {:.3e}, stiffness asymmetry {:.1e}, neglected damping |C| = {:.3e}", result.equilibrium_residual, result.asymmetry, result.damping_norm);
    Ok(())
}
