//! `flexlink bode`: frequency response of one input/output pair of a linearized model, its
//! transmission zeros and poles, and an SVG Bode plot.

use std::fmt::Write as _;
use std::path::PathBuf;

use serde_json::json;

use super::linearize::{complex_list, fmt_complex, Point};
use super::Failure;
use flexlink::linearize::frequency::{bode, log_grid, write_svg, FrequencyError};

/// Frequency response of one channel about a state.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    #[command(flatten)]
    pub point: Point,
    /// The input of the channel (may be left out when the model has one input).
    #[arg(long = "from-input")]
    pub from_input: Option<String>,
    /// The output of the channel: a named output or a coordinate.
    #[arg(long = "to-output")]
    pub to_output: String,
    /// Lowest angular frequency, rad/s.
    #[arg(long)]
    pub from: f64,
    /// Highest angular frequency, rad/s.
    #[arg(long)]
    pub to: f64,
    /// Number of frequencies, spaced evenly on a log scale.
    #[arg(long, default_value_t = 400)]
    pub points: usize,
    /// Write the Bode plot (magnitude and phase over log frequency) to this SVG file.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let usage = |e: FrequencyError| match e {
        FrequencyError::Range { .. } | FrequencyError::Points { .. } => {
            Failure::usage(e.to_string())
        }
        other => Failure::runtime(other.to_string()),
    };
    let omega = log_grid(args.from, args.to, args.points).map_err(usage)?;
    let given = args
        .point
        .load(("to-output", std::slice::from_ref(&args.to_output)))?;
    given.evaluated.note(args.json);
    let inputs = given.eom.input_names();
    let input = match (&args.from_input, inputs.as_slice()) {
        (Some(name), _) => name.clone(),
        (None, [only]) => only.to_string(),
        (None, _) => {
            return Err(Failure::usage(format!(
                "--from-input: the model has {} inputs; name one of: {}",
                inputs.len(),
                inputs
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )))
        }
    };
    let ss = args
        .point
        .linearize(&given, Some(vec![args.to_output.clone()]))?;
    let i = ss.input_index(&input).ok_or_else(|| {
        Failure::usage(format!(
            "--from-input: unknown input `{input}`; expected: {}",
            inputs
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ))
    })?;
    let result = bode(&ss, i, 0, omega).map_err(usage)?;
    if let Some(path) = &args.svg {
        write_svg(&result, &given.eom.name, path).map_err(usage)?;
    }
    if args.json {
        let out = json!({
            "model": given.eom.name,
            "input": result.input,
            "output": result.output,
            "state": ss.state,
            "omega": result.omega,
            "magnitude_db": result.magnitude_db,
            "phase_deg": result.phase_deg,
            "zeros": complex_list(&result.zeros),
            "poles": complex_list(&result.poles),
            "equilibrium_residual": ss.equilibrium_residual,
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
        "model {}: {} -> {}, state x = [{}]",
        given.eom.name,
        result.input,
        result.output,
        ss.state.join(", ")
    );
    let list = |v: &[nalgebra::Complex<f64>]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.iter().map(fmt_complex).collect::<Vec<_>>().join(", ")
        }
    };
    let _ = writeln!(out, "zeros: {}", list(&result.zeros));
    let _ = writeln!(out, "poles: {}", list(&result.poles));
    let _ = writeln!(
        out,
        "{:>14} {:>14} {:>12}",
        "omega [rad/s]", "|G| [dB]", "phase [deg]"
    );
    for ((w, m), p) in result
        .omega
        .iter()
        .zip(&result.magnitude_db)
        .zip(&result.phase_deg)
    {
        let _ = writeln!(out, "{w:>14.6e} {m:>14.6} {p:>12.4}");
    }
    if let Some(path) = &args.svg {
        let _ = writeln!(out, "wrote {}", path.display());
    }
    if let Some(line) = given.defaulted.line() {
        let _ = writeln!(out, "{line}");
    }
    print!("{out}");
    Ok(())
}
