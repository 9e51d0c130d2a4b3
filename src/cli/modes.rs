//! `flexlink modes`: Euler-Bernoulli modes of a uniform link, clamped-free or on a hub.

use serde_json::json;

use flexlink::link::{clamped_free_modes, hub_modes, Link};

/// Modal data per mode: beta l, omega, gamma, phi(l), phi''(0).
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(super) struct Args {
    /// Link length l, m.
    #[arg(long)]
    pub length: f64,
    /// Flexural rigidity EI, N m^2.
    #[arg(long)]
    pub ei: f64,
    /// Mass per unit length rho A, kg/m.
    #[arg(long = "rho-a")]
    pub rho_a: f64,
    /// Hub inertia I_h, kg m^2: modes of the link on a freely turning hub instead of clamped-free.
    #[arg(long = "hub-inertia")]
    pub hub_inertia: Option<f64>,
    /// Number of flexible modes.
    #[arg(long, default_value_t = 5)]
    pub count: usize,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

struct Row {
    index: usize,
    beta_l: f64,
    beta: f64,
    omega: f64,
    gamma: f64,
    phi_tip: f64,
    phi_dd_root: f64,
    /// Hub slope `phi'(0)`: zero by construction for clamped-free modes, so reported for hub modes only.
    phi_d_root: Option<f64>,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), String> {
    let link = Link::new(args.length, args.ei, args.rho_a).map_err(|e| e.to_string())?;
    let l = link.length;
    let rows: Vec<Row> = match args.hub_inertia {
        None => clamped_free_modes(l, args.count)
            .map_err(|e| e.to_string())?
            .iter()
            .map(|m| Row {
                index: m.index,
                beta_l: m.beta_l,
                beta: m.beta,
                omega: m.omega(&link),
                gamma: m.gamma(),
                phi_tip: m.phi(l),
                phi_dd_root: m.derivative(0.0, 2),
                phi_d_root: None,
            })
            .collect(),
        Some(ih) => hub_modes(&link, ih, args.count)
            .map_err(|e| e.to_string())?
            .iter()
            .map(|m| Row {
                index: m.index,
                beta_l: m.beta_l,
                beta: m.beta,
                omega: m.omega(&link),
                gamma: m.gamma(),
                phi_tip: m.phi(l),
                phi_dd_root: m.derivative(0.0, 2),
                phi_d_root: Some(m.derivative(0.0, 1)),
            })
            .collect(),
    };
    let boundary = if args.hub_inertia.is_some() {
        "hub_inertia"
    } else {
        "clamped_free"
    };
    if args.json {
        let modes: Vec<_> = rows
            .iter()
            .map(|r| {
                let mut row = json!({
                    "index": r.index,
                    "beta_l": r.beta_l,
                    "beta": r.beta,
                    "omega": r.omega,
                    "frequency_hz": r.omega / (2.0 * std::f64::consts::PI),
                    "gamma": r.gamma,
                    "phi_tip": r.phi_tip,
                    "phi_dd_root": r.phi_dd_root,
                });
                if let Some(d) = r.phi_d_root {
                    row["phi_d_root"] = json!(d);
                }
                row
            })
            .collect();
        let out = json!({
            "boundary": boundary,
            "length": link.length,
            "ei": link.ei,
            "rho_a": link.rho_a,
            "hub_inertia": args.hub_inertia,
            "beam_inertia": link.beam_inertia(),
            "modes": modes,
        });
        println!("{out}");
    } else {
        println!(
            "{boundary} modes of a {} m link, EI = {} N m^2, rho A = {} kg/m{}",
            link.length,
            link.ei,
            link.rho_a,
            args.hub_inertia
                .map(|ih| format!(", I_h = {ih} kg m^2"))
                .unwrap_or_default()
        );
        println!(
            "{:>4} {:>18} {:>14} {:>12} {:>14} {:>14} {:>14}",
            "k", "beta_l", "omega [rad/s]", "f [Hz]", "gamma", "phi(l)", "phi''(0)"
        );
        for r in &rows {
            println!(
                "{:>4} {:>18.12} {:>14.6} {:>12.6} {:>14.6e} {:>14.6e} {:>14.6e}",
                r.index,
                r.beta_l,
                r.omega,
                r.omega / (2.0 * std::f64::consts::PI),
                r.gamma,
                r.phi_tip,
                r.phi_dd_root
            );
        }
    }
    Ok(())
}
