//! `flexlink generate`: emits the kernels of every `model/*.flex` into `generated/src/`, or
//! those of one model file to any path (`--model FILE.flex --out FILE.rs`), or as C99 into a
//! directory (`--model FILE.flex --lang c --out DIR`: `NAME.h` and `NAME.c`).
//!
//! The workspace form runs from the workspace root so that every path in the emitted headers
//! is relative; the single-model form names the model in its header as given.

use std::path::{Path, PathBuf};

use flexlink_codegen::{
    c_files_from_source, generate_c_files, generate_file, kernel_file_from_source,
    printers::generate_workspace, GenerateError, Written,
};

use super::Failure;

/// Regenerate `generated/src/` from `model/*.flex`, or write the kernels of one model file.
#[derive(Debug, clap::Args)]
pub(super) struct Args {
    /// Write nothing; fail naming the files that differ from a fresh generation.
    #[arg(long)]
    pub check: bool,
    /// One model file to generate instead of the workspace's `model/*.flex`, e.g.
    /// `model/arm.flex`; its header names it as given.
    #[arg(long, requires = "out")]
    pub model: Option<PathBuf>,
    /// Where to write the kernels of `--model`, e.g. `src/arm.rs` (the same bytes `model!`
    /// expands to, formatted), or with `--lang c` the directory for `NAME.h` and `NAME.c`;
    /// nothing is written when the model has errors.
    #[arg(long, requires = "model")]
    pub out: Option<PathBuf>,
    /// The language of the kernels of `--model`.
    #[arg(long, value_enum, default_value_t = Lang::Rust, requires = "model")]
    pub lang: Lang,
}

/// The languages `generate --model` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(super) enum Lang {
    /// One Rust module file.
    Rust,
    /// A C99 header and source file in a directory.
    C,
}

/// Generates (or checks) one model's file, or every kernel file relative to the current
/// directory.
pub(super) fn run(args: Args) -> Result<(), Failure> {
    match (&args.model, &args.out) {
        (Some(model), Some(out)) if args.lang == Lang::C => c_model(model, out, args.check),
        (Some(model), Some(out)) => one_model(model, out, args.check),
        _ => workspace(args.check),
    }
}

/// `generate --model FILE --out FILE [--check]`.
fn one_model(model: &Path, out: &Path, check: bool) -> Result<(), Failure> {
    if check {
        let text = std::fs::read_to_string(model)
            .map_err(|e| Failure::usage(format!("cannot read model `{}`: {e}", model.display())))?;
        let contents = kernel_file_from_source(&model.display().to_string(), &text)
            .map_err(|e| Failure::rendered(e.to_string()))?;
        if std::fs::read_to_string(out).ok().as_deref() != Some(contents.as_str()) {
            return Err(Failure::runtime(format!(
                "`{}` is stale: run `flexlink generate --model {} --out {}`",
                out.display(),
                model.display(),
                out.display()
            )));
        }
        println!("{} is up to date", out.display());
        return Ok(());
    }
    match generate_file(model, out) {
        Ok(written) => {
            let what = match written {
                Written::Changed => "wrote",
                Written::Unchanged => "unchanged:",
            };
            println!("{what} {}", out.display());
            Ok(())
        }
        Err(e @ GenerateError::Emit(_)) => Err(Failure::rendered(e.to_string())),
        Err(e @ GenerateError::Read { .. }) => Err(Failure::usage(e.to_string())),
        Err(e) => Err(Failure::runtime(e.to_string())),
    }
}

/// `generate --model FILE --lang c --out DIR [--check]`.
fn c_model(model: &Path, dir: &Path, check: bool) -> Result<(), Failure> {
    if !dir.is_dir() {
        return Err(Failure::usage(format!(
            "`{}` is not a directory: `--lang c --out` names the directory for the header and \
             the source file",
            dir.display()
        )));
    }
    if check {
        let text = std::fs::read_to_string(model)
            .map_err(|e| Failure::usage(format!("cannot read model `{}`: {e}", model.display())))?;
        let files = c_files_from_source(&model.display().to_string(), &text)
            .map_err(|e| Failure::rendered(e.to_string()))?;
        for (ext, contents) in [("h", &files.header), ("c", &files.source)] {
            let path = dir.join(format!("{}.{ext}", files.name));
            if std::fs::read_to_string(&path).ok().as_deref() != Some(contents.as_str()) {
                return Err(Failure::runtime(format!(
                    "`{}` is stale: run `flexlink generate --model {} --lang c --out {}`",
                    path.display(),
                    model.display(),
                    dir.display()
                )));
            }
        }
        println!(
            "{} and {}.c are up to date",
            dir.join(format!("{}.h", files.name)).display(),
            files.name
        );
        return Ok(());
    }
    match generate_c_files(model, dir) {
        Ok(w) => {
            let what = match w.written {
                Written::Changed => "wrote",
                Written::Unchanged => "unchanged:",
            };
            println!("{what} {} {}", w.header.display(), w.source.display());
            Ok(())
        }
        Err(e @ GenerateError::Emit(_)) => Err(Failure::rendered(e.to_string())),
        Err(e @ GenerateError::Read { .. }) => Err(Failure::usage(e.to_string())),
        Err(e) => Err(Failure::runtime(e.to_string())),
    }
}

/// `generate [--check]` in the workspace root.
fn workspace(check: bool) -> Result<(), Failure> {
    let root = Path::new(".");
    if !root.join("model").is_dir() || !root.join("generated").is_dir() {
        return Err(Failure::runtime(
            "no `model/` and `generated/` here: run `flexlink generate` from the workspace root, \
             or give one model with `--model FILE.flex --out FILE.rs`",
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
        if !check {
            std::fs::write(&path, &file.contents)
                .map_err(|e| Failure::runtime(format!("cannot write `{}`: {e}", file.path)))?;
        }
    }
    if check && !stale.is_empty() {
        return Err(Failure::runtime(format!(
            "generated/ is stale ({}): run `cargo run -- generate`",
            stale.join(", ")
        )));
    }
    if check {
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
