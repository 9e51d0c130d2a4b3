//! `flexlink eigen`: natural frequencies and mode shapes of any model about a configuration.

use std::path::PathBuf;

use flexlink::eigen::EigenError;

use serde_json::json;

use super::state::{EvaluatorArgs, StateArgs};
use super::{load, Failure};

/// Small-oscillation frequencies and mode shapes about a configuration.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    /// The model file.
    pub model: PathBuf,
    /// The configuration (`--q`), the velocities held during the motion (`--qd`, e.g. a
    /// steady hub rate `theta=5`) and constant inputs.
    #[command(flatten)]
    pub state: StateArgs,
    #[command(flatten)]
    pub evaluator: EvaluatorArgs,
    /// Coordinates held fixed, `NAME,...` (e.g. `u,theta` for the beam's own modes).
    #[arg(long, value_delimiter = ',')]
    pub freeze: Vec<String>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let (eom, text) = load::equations_and_text(&args.model)?;
    let coordinates = eom.coordinate_names();
    let state = args
        .state
        .state_and(&eom, &[("freeze", &args.freeze, &coordinates)])?;
    let env = state.env(&eom);
    let evaluated = args.evaluator.evaluate(&eom, &text, &state)?;
    evaluated.note(args.json);
    let result = match evaluated.model() {
        None => flexlink::eigen::small_oscillations(&eom, &|n| env.get(n).copied(), &args.freeze),
        Some(model) => flexlink::eigen::small_oscillations_model(
            &eom,
            model,
            (&state.q, &state.qd, &state.inputs),
            &args.freeze,
        ),
    }
    .map_err(|e| match e {
        EigenError::UnknownCoordinate { .. } | EigenError::NothingFree => {
            Failure::usage(e.to_string())
        }
        other => Failure::runtime(other.to_string()),
    })?;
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
                    "omega": m.omega(),
                    "frequency_hz": m.frequency_hz(),
                    "growth_rate": m.growth_rate(),
                    "stable": m.is_stable(),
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
            "defaulted": state.defaulted.json(),
            "evaluator": evaluated.name(),
            "fallback": evaluated.fallback(),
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
    let defaulted = &state.defaulted;
    if let Some(line) = defaulted.line() {
        println!("{line}");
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
        // An unstable direction has no frequency: it grows as e^(sigma t).
        let (omega, hz) = match (m.omega(), m.frequency_hz(), m.growth_rate()) {
            (Some(w), Some(f), _) => (format!("{w:.6}"), format!("{f:.6}")),
            (_, _, sigma) => (
                format!("grows {:.6}/s", sigma.unwrap_or(f64::NAN)),
                "unstable".to_string(),
            ),
        };
        println!("{:>4} {omega:>16} {hz:>14}  {}", k + 1, shape.join(" "));
    }
    println!("equilibrium residual |r - K q| = {:.3e}, stiffness asymmetry {:.1e}, neglected damping |C| = {:.3e}", result.equilibrium_residual, result.asymmetry, result.damping_norm);
    Ok(())
}
