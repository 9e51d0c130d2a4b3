//! The `flexlink` command line: a thin binary over the library (`flexlink --help`).
mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::main()
}
