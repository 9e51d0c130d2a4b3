use std::process::ExitCode;

fn main() -> ExitCode {
    flexlink::cli::main()
}
