//! The `flexlink` command line: one module per subcommand, each with its own arguments.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Exact equations of motion for flexible manipulators.
#[derive(Debug, Parser)]
#[command(name = "flexlink", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the symbolic engine's canonical form of an expression.
    Expand {
        /// The expression, in the model language's syntax (`x*(y+1) - x*y`).
        expression: String,
    },
}

/// Runs the command line; errors are printed to stderr and exit with code 1 (usage errors: 2).
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Expand { expression } => flexlink_codegen::Expr::parse(&expression)
            .map(|e| println!("{e}"))
            .map_err(|e| e.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
