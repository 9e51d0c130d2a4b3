//! The `flexlink` command line: a thin binary over the library (`flexlink --help`).
use std::process::ExitCode;

fn main() -> ExitCode {
    flexlink::cli::main()
}
