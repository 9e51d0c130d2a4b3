//! `flexlink fmu`: writes a Functional Mock-up Unit of a model file (FMI 2.0 by default, Model
//! Exchange and Co-Simulation in one FMU; FMI 3.0 with `--fmi 3`).

use std::path::PathBuf;
use std::time::Instant;

use flexlink::assign::parse_assignments;
use flexlink::fmu::{export, ExportOptions, FmiVersion, FmuError};

use super::Failure;

/// Export a model as an FMU for Simulink, Modelica tools and FMPy.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// The model file, e.g. `model/beam_particle.flex`.
    #[arg(long)]
    pub model: PathBuf,
    /// The FMU to write, e.g. `beam_particle.fmu`; nothing is written on an error.
    #[arg(long)]
    pub out: PathBuf,
    /// The version of the FMI standard.
    #[arg(long, default_value = "2", value_parser = ["2", "3"])]
    pub fmi: String,
    /// Start values of parameters, `name=value,...` (the others start at 0).
    #[arg(long, default_value = "")]
    pub param: String,
    /// Ship the C sources only: compile no binary (the importer builds them).
    #[arg(long)]
    pub source_only: bool,
}

/// Exports the FMU and prints what it wrote.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let started = Instant::now();
    let params =
        parse_assignments(&args.param).map_err(|e| Failure::usage(format!("--param: {e}")))?;
    let version = if args.fmi == "3" {
        FmiVersion::Three
    } else {
        FmiVersion::Two
    };
    let options = ExportOptions {
        model: args.model,
        out: args.out.clone(),
        version,
        params,
        source_only: args.source_only,
    };
    match export(&options) {
        Ok(done) => {
            println!(
                "wrote {} (FMI {}, model `{}`, {} variables, {}, guid {}) in {:.2} s",
                args.out.display(),
                args.fmi,
                done.name,
                done.variables,
                done.binary.as_deref().unwrap_or("sources only"),
                done.guid,
                started.elapsed().as_secs_f64()
            );
            Ok(())
        }
        Err(FmuError::Model(rendered)) => Err(Failure::rendered(rendered)),
        Err(
            e @ (FmuError::UnknownParameter { .. }
            | FmuError::Read { .. }
            | FmuError::Emit(_)
            | FmuError::ReservedName { .. }),
        ) => Err(Failure::usage(e.to_string())),
        Err(e) => Err(Failure::runtime(e.to_string())),
    }
}
