//! `flexlink derive`: the derived equations of a model, readable as text, LaTeX or JSON.

use std::path::PathBuf;

use flexlink_codegen::{
    equations::PieceEquations, language::latex_symbol, EquationsOfMotion, Expr,
};
use serde_json::json;

use super::{load, Failure};

/// How to print the equations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(super) enum Format {
    /// The math-like text form the model language reads.
    Text,
    /// LaTeX `align*` blocks to paste into a paper.
    Latex,
    /// One JSON object with every expression as text.
    Json,
}

/// Derive M, K, r, T and V of a model file and print them.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// The model file, e.g. model/beam_particle.flex.
    pub model: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: Format,
}

/// Runs the subcommand.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let eom = load::equations(&args.model)?;
    let text = match args.format {
        Format::Text => text(&eom),
        Format::Latex => latex(&eom),
        Format::Json => json(&eom).to_string(),
    };
    println!("{text}");
    Ok(())
}

/// The base equations as one set of entries.
fn base(eom: &EquationsOfMotion) -> PieceEquations {
    PieceEquations {
        mass: eom.mass.clone(),
        stiffness: eom.stiffness.clone(),
        rhs: eom.rhs.clone(),
        kinetic: eom.kinetic.clone(),
        potential: eom.potential.clone(),
    }
}

/// Where each element's extra terms hold, e.g. `0 <= u <= 1/8*l`.
fn element_ranges(eom: &EquationsOfMotion) -> Vec<(String, &PieceEquations)> {
    let Some(regions) = eom.regions() else {
        return Vec::new();
    };
    let var = &eom.coordinates[regions.coordinate].name.name;
    regions
        .pieces
        .iter()
        .enumerate()
        .map(|(e, p)| {
            (
                format!(
                    "{} <= {var} <= {}",
                    regions.breaks[e],
                    regions.breaks[e + 1]
                ),
                p,
            )
        })
        .collect()
}

/// Named entries of one set of equations; `sparse` leaves out zero mass and rhs entries.
fn piece_entries(p: &PieceEquations, sparse: bool) -> Vec<(String, String, Expr)> {
    let n = p.rhs.len();
    let sep = if n > 9 { "," } else { "" };
    let mut out = Vec::new();
    for i in 0..n {
        for j in i..n {
            if !sparse || !p.mass[i][j].is_zero() {
                out.push((
                    format!("m{}{}", i + 1, j + 1),
                    format!("m_{{{}{sep}{}}}", i + 1, j + 1),
                    p.mass[i][j].clone(),
                ));
            }
        }
    }
    for i in 0..n {
        for j in i..n {
            if !p.stiffness[i][j].is_zero() {
                out.push((
                    format!("k{}{}", i + 1, j + 1),
                    format!("k_{{{}{sep}{}}}", i + 1, j + 1),
                    p.stiffness[i][j].clone(),
                ));
            }
        }
    }
    for i in 0..n {
        if !sparse || !p.rhs[i].is_zero() {
            out.push((
                format!("r{}", i + 1),
                format!("r_{{{}}}", i + 1),
                p.rhs[i].clone(),
            ));
        }
    }
    out.push(("T".into(), "T".into(), p.kinetic.clone()));
    out.push(("V".into(), "V".into(), p.potential.clone()));
    out
}

fn text(eom: &EquationsOfMotion) -> String {
    let coords = eom.coordinate_names().join(", ");
    let mut out = format!(
        "model {}: M(q) q'' + K q = r(q, q', inputs), q = [{coords}]\n",
        eom.name
    );
    out.push_str("(M symmetric: the upper triangle is listed; K entries not listed are zero)\n");
    for (name, _, e) in piece_entries(&base(eom), false) {
        out.push_str(&format!("{name} = {e}\n"));
    }
    for (range, piece) in element_ranges(eom) {
        out.push_str(&format!("while {range}, add:\n"));
        for (name, _, e) in piece_entries(piece, true) {
            out.push_str(&format!("  {name} += {e}\n"));
        }
    }
    for ((d, _), e) in eom.outputs.iter().map(|(d, e)| ((d, ()), e)) {
        out.push_str(&format!("output {} = {e}\n", d.name.name));
    }
    out.trim_end().to_string()
}

fn latex(eom: &EquationsOfMotion) -> String {
    let q: Vec<String> = eom
        .coordinate_names()
        .iter()
        .map(|c| latex_symbol(c))
        .collect();
    let mut out = format!(
        "% {}: M(q) \\ddot q + K q = r(q, \\dot q, u), q = ({})\n\\begin{{align*}}\n",
        eom.name,
        q.join(", ")
    );
    let rows: Vec<String> = piece_entries(&base(eom), false)
        .into_iter()
        .map(|(_, tex, e)| format!("{tex} &= {}", e.to_latex()))
        .collect();
    out.push_str(&rows.join(" \\\\\n"));
    out.push_str("\n\\end{align*}");
    for (range, piece) in element_ranges(eom) {
        let range = range.replace("<=", "\\le").replace('*', " ");
        out.push_str(&format!("\n% while {range}, add:\n\\begin{{align*}}\n"));
        let rows: Vec<String> = piece_entries(piece, true)
            .into_iter()
            .map(|(_, tex, e)| format!("{tex} &\\mathrel{{+}}= {}", e.to_latex()))
            .collect();
        out.push_str(&rows.join(" \\\\\n"));
        out.push_str("\n\\end{align*}");
    }
    out
}

fn json(eom: &EquationsOfMotion) -> serde_json::Value {
    let matrix = |m: &Vec<Vec<Expr>>| -> Vec<Vec<String>> {
        m.iter()
            .map(|row| row.iter().map(|e| e.to_string()).collect())
            .collect()
    };
    json!({
        "model": eom.name,
        "parameters": eom.parameter_names(),
        "coordinates": eom.coordinate_names(),
        "inputs": eom.input_names(),
        "mass_matrix": matrix(&eom.mass),
        "stiffness": matrix(&eom.stiffness),
        "rhs": eom.rhs.iter().map(|e| e.to_string()).collect::<Vec<_>>(),
        "kinetic_energy": eom.kinetic.to_string(),
        "potential_energy": eom.potential.to_string(),
        "outputs": eom.outputs.iter().map(|(d, e)| json!({"name": d.name.name, "expression": e.to_string()})).collect::<Vec<_>>(),
        "regions": eom.regions().map(|r| json!({
            "coordinate": eom.coordinates[r.coordinate].name.name,
            "breaks": r.breaks.iter().map(|b| b.to_string()).collect::<Vec<_>>(),
            "pieces": r.pieces.iter().map(|p| json!({
                "mass_matrix": matrix(&p.mass),
                "stiffness": matrix(&p.stiffness),
                "rhs": p.rhs.iter().map(|e| e.to_string()).collect::<Vec<_>>(),
                "kinetic_energy": p.kinetic.to_string(),
                "potential_energy": p.potential.to_string(),
            })).collect::<Vec<_>>(),
        })),
    })
}
