//! `flexlink estimate`: modal coordinates and tip deflection from strain gauges.

use serde_json::json;

use flexlink::link::{estimate_modes, strain_matrix, LinkError};

/// Least-squares modal coordinates from gauge strains.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    /// Link length l, m.
    #[arg(long)]
    pub length: f64,
    /// Number of clamped-free modes n to estimate.
    #[arg(long)]
    pub modes: usize,
    /// Gauge distances from the clamp, m, comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_hyphen_values = true
    )]
    pub gauges: Vec<f64>,
    /// Measured strains, one per gauge, comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_hyphen_values = true
    )]
    pub strains: Vec<f64>,
    /// Distance c from the neutral axis to the gauged surface, m.
    #[arg(long)]
    pub c: f64,
    /// Standard deviation of the gauge noise (strain), for the tip deflection's standard deviation.
    #[arg(long)]
    pub noise: Option<f64>,
    /// With fewer gauges than modes (or a rank-deficient layout), return the minimum-norm solution.
    #[arg(long = "min-norm")]
    pub min_norm: bool,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), String> {
    let hint = |e: LinkError| match e {
        LinkError::GaugesMissing { .. } | LinkError::RankDeficient { .. } => {
            format!("{e}; pass `--min-norm` for the minimum-norm solution")
        }
        other => other.to_string(),
    };
    let est = estimate_modes(
        args.length,
        args.modes,
        &args.gauges,
        &args.strains,
        args.c,
        args.noise,
        args.min_norm,
    )
    .map_err(hint)?;
    let phi = strain_matrix(args.length, args.modes, &args.gauges, args.c).map_err(hint)?;
    if args.json {
        let rows: Vec<Vec<f64>> = (0..phi.nrows())
            .map(|i| (0..phi.ncols()).map(|j| phi[(i, j)]).collect())
            .collect();
        let out = json!({
            "parameters": {
                "length": args.length, "modes": args.modes, "gauges": args.gauges,
                "strains": args.strains, "c": args.c, "noise": args.noise,
            },
            "q": est.q,
            "condition_number": est.condition_number,
            "rank": est.rank,
            "residual": est.residual,
            "tip_deflection": est.tip_deflection,
            "tip_std": est.tip_std,
            "min_norm": est.min_norm,
            "strain_matrix": rows,
        });
        println!("{out}");
        return Ok(());
    }
    println!(
        "{} gauge(s), {} mode(s){}",
        args.gauges.len(),
        args.modes,
        if est.min_norm {
            ", minimum-norm solution"
        } else {
            ""
        }
    );
    for (k, q) in est.q.iter().enumerate() {
        println!("  mode {}: q = {:.9e} m^(3/2)", k + 1, q);
    }
    println!(
        "condition number {:.6e}, rank {}, residual {:.6e}",
        est.condition_number, est.rank, est.residual
    );
    match est.tip_std {
        Some(s) => println!(
            "tip deflection w(l) = {:.9e} m +- {:.3e} m (1 sigma)",
            est.tip_deflection, s
        ),
        None => println!("tip deflection w(l) = {:.9e} m", est.tip_deflection),
    }
    Ok(())
}
