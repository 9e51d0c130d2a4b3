//! The `flexlink` command line: one module per subcommand, each with its own arguments.
//!
//! Every subcommand's `run` returns `Result<(), Failure>`. Exit codes, the same for every
//! command: 0 when the work is done, 1 when it failed (a simulation that stopped early keeps
//! the rows it wrote), 2 for bad input (a model file that does not read or derive, a scenario,
//! flags); a `String` error converts to a failure of the work (1).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod bode;
mod derive;
mod eigen;
mod estimate;
mod eval;
mod fmu;
mod generate;
mod linearize;
mod load;
mod modes;
mod simulate;
mod state;
mod statespace;

/// Exact equations of motion for flexible manipulators.
#[derive(Debug, Parser)]
#[command(name = "flexlink", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Derive M, K, r, T and V of a model file and print them.
    Derive(derive::Args),
    /// Strain gauges -> modal coordinates and tip deflection (least squares by SVD).
    Estimate(estimate::Args),
    /// Natural frequencies and mode shapes about a configuration, with coordinates frozen.
    Eigen(eigen::Args),
    /// Evaluate M, K, r, the accelerations and the energies at one state, as JSON.
    Eval(eval::Args),
    /// A, B, C, D of any model about any state, with poles and the equilibrium residual.
    Linearize(linearize::Args),
    /// Frequency response, zeros and Bode plot of one input/output pair about a state.
    Bode(bode::Args),
    /// Emit the kernels of every model/*.flex into generated/src/, or of one --model to --out.
    Generate(generate::Args),
    /// Simulate a scenario and write CSV, SVG and a summary (or JSON).
    Simulate(simulate::Args),
    /// Export a model as a Functional Mock-up Unit (FMI 2.0 or 3.0, ME and CS).
    Fmu(fmu::Args),
    /// Euler-Bernoulli modes of a uniform link (clamped-free, or on a hub with inertia).
    Modes(modes::Args),
    /// State space, poles and zeros of the motor-driven flexible link.
    Statespace(statespace::Args),
    /// Print the symbolic engine's canonical form of an expression.
    Expand {
        /// The expression, in the model language's syntax (`x*(y+1) - x*y`).
        expression: String,
    },
}

/// Why a subcommand stopped, and with which exit code.
#[derive(Debug)]
pub(crate) struct Failure {
    /// 1 for failures of the work itself, 2 for bad input.
    pub code: u8,
    /// What went wrong, for stderr.
    pub message: String,
    /// Whether `message` is complete as it stands (rendered model diagnostics, each line
    /// already `file:line:col: error: ...`), printed without the `error: ` prefix.
    pub rendered: bool,
}

impl Failure {
    /// A failure of the work itself (exit code 1).
    pub(crate) fn runtime(message: impl Into<String>) -> Failure {
        Failure {
            code: 1,
            message: message.into(),
            rendered: false,
        }
    }

    /// Rendered diagnostics of a model (bad input, exit code 2), printed exactly as rendered:
    /// the text `model!` reports for the same file.
    pub(crate) fn rendered(message: impl Into<String>) -> Failure {
        Failure {
            rendered: true,
            ..Failure::usage(message)
        }
    }

    /// Bad input: a usage error, a model or scenario that cannot be used (exit code 2).
    pub(crate) fn usage(message: impl Into<String>) -> Failure {
        Failure {
            code: 2,
            message: message.into(),
            rendered: false,
        }
    }
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure::runtime(message)
    }
}

/// Runs the command line and returns the process exit code.
pub(crate) fn main() -> ExitCode {
    let cli = Cli::parse();
    // `flexlink derive m.flex | head` closes stdout early; `println!` then panics. That is the
    // reader's choice, not an error: end quietly, as other command-line tools do.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !is_broken_pipe(info.payload()) {
            default_hook(info);
        }
    }));
    let result = match std::panic::catch_unwind(move || run(cli)) {
        Ok(result) => result,
        Err(payload) if is_broken_pipe(payload.as_ref()) => return ExitCode::SUCCESS,
        Err(payload) => std::panic::resume_unwind(payload),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) if failure.rendered => {
            eprintln!("{}", failure.message);
            ExitCode::from(failure.code)
        }
        Err(failure) => {
            eprintln!("error: {}", failure.message);
            ExitCode::from(failure.code)
        }
    }
}

fn is_broken_pipe(payload: &(dyn std::any::Any + Send)) -> bool {
    let text = payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or("");
    text.contains("Broken pipe")
}

fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Derive(args) => derive::run(args),
        Command::Eigen(args) => eigen::run(args),
        Command::Eval(args) => eval::run(args),
        Command::Generate(args) => generate::run(args),
        Command::Linearize(args) => linearize::run(args),
        Command::Bode(args) => bode::run(args),
        // The closed-form analyses of the single link fail only on the values given (a
        // length that is not positive, gauges too few for the modes, an output that does not
        // respond): bad input.
        Command::Estimate(args) => estimate::run(args).map_err(Failure::usage),
        Command::Modes(args) => modes::run(args).map_err(Failure::usage),
        Command::Statespace(args) => statespace::run(args).map_err(Failure::usage),
        Command::Simulate(args) => simulate::run(args),
        Command::Fmu(args) => fmu::run(args),
        Command::Expand { expression } => flexlink_codegen::Expr::parse(&expression)
            .map(|e| println!("{e}"))
            .map_err(|e| Failure::usage(e.to_string())),
    }
}
