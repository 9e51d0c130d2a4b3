//! `flexlink generate`: emits the kernels of every `model/*.flex` into `generated/src/`.
//!
//! Runs from the workspace root so that every path in the emitted headers is relative.

use std::path::Path;

use flexlink_codegen::generate_workspace;

use super::Failure;

/// Regenerate `generated/src/` from `model/*.flex`, or check that it is up to date.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// Write nothing; fail naming the files that differ from a fresh generation.
    #[arg(long)]
    pub check: bool,
}

/// Generates (or checks) every kernel file relative to the current directory.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    let root = Path::new(".");
    if !root.join("model").is_dir() || !root.join("generated").is_dir() {
        return Err(Failure::runtime(
            "no `model/` and `generated/` here: run `flexlink generate` from the workspace root",
        ));
    }
    let files = generate_workspace(root).map_err(|e| Failure::runtime(e.to_string()))?;
    let mut stale = Vec::new();
    for file in &files {
        let path = root.join(&file.path);
        let current = std::fs::read_to_string(&path).ok();
        if current.as_deref() == Some(file.contents.as_str()) {
            continue;
        }
        stale.push(file.path.clone());
        if !args.check {
            std::fs::write(&path, &file.contents)
                .map_err(|e| Failure::runtime(format!("cannot write `{}`: {e}", file.path)))?;
        }
    }
    if args.check && !stale.is_empty() {
        return Err(Failure::runtime(format!(
            "generated/ is stale ({}): run `cargo run -- generate`",
            stale.join(", ")
        )));
    }
    if args.check {
        println!("{} file(s) up to date", files.len());
    } else {
        println!(
            "wrote {} of {} file(s), {} unchanged",
            stale.len(),
            files.len(),
            files.len() - stale.len()
        );
    }
    Ok(())
}
