//! The files `flexlink generate` writes: one formatted module per model with its `@generated`
//! header, and the `lib.rs` declaring them.

use std::fmt::Write as _;
use std::path::Path;

use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
use crate::emit::error::EmitError;
use crate::emit::items::items;
use crate::lower::dag::OpCount;
use crate::lower::kernel::Kernel;
use crate::lower::kernels::Kernels;
use crate::mechanics::EquationsOfMotion;

/// The formatted module file for `generated/src/<model>.rs`, with its `@generated` header;
/// `source` is the model's path relative to the workspace root, e.g. `model/beam_particle.flex`.
pub fn kernel_file(eom: &EquationsOfMotion, source: &str) -> Result<String, EmitError> {
    Kernels::new(eom)?.file(eom, source)
}

impl Kernels {
    /// [`kernel_file`] from kernels already built, so emission can be timed apart from CSE.
    pub fn file(&self, eom: &EquationsOfMotion, source: &str) -> Result<String, EmitError> {
        file_text(eom, self, source)
    }
}

impl Kernels {
    /// The header line with the figures: outputs, temporaries and operations of each function.
    pub fn figures(&self) -> String {
        let one = |name: &str, k: &Kernel| {
            let c: OpCount = k.dag.op_count();
            format!(
                "{name}: {} outputs, {} temporaries, {} adds, {} multiplies, {} divides, {} calls",
                k.slots.len(),
                k.dag.temporaries(),
                c.adds,
                c.muls,
                c.divs,
                c.calls
            )
        };
        let mut text = format!(
            "{}\n// {}\n// {}",
            one("eval", &self.fused),
            one("mass_and_rhs", &self.mass_rhs),
            one("mass_matrix", &self.mass)
        );
        for (name, k) in [
            ("eval", &self.fused),
            ("mass_and_rhs", &self.mass_rhs),
            ("mass_matrix", &self.mass),
        ] {
            if let Some(el) = &k.elements {
                let counts: Vec<String> = el
                    .pieces
                    .iter()
                    .map(|d| d.op_count().total().to_string())
                    .collect();
                let _ = write!(
                    text,
                    "\n// {name}_element0..{}: {} operations each",
                    el.pieces.len().saturating_sub(1),
                    counts.join(", ")
                );
            }
        }
        if let Some(mesh) = &self.mesh {
            let sets = [
                ("element", Some(&mesh.element)),
                ("particle", mesh.particle.as_ref()),
            ];
            for (what, set) in sets {
                let Some(set) = set else { continue };
                for (name, k) in [
                    ("eval", &set.fused),
                    ("mass_and_rhs", &set.mass_rhs),
                    ("mass_matrix", &set.mass),
                ] {
                    let _ = write!(text, "\n// {}", one(&format!("{name}_{what}"), k));
                }
            }
        }
        if let Some(el) = &self.mass.elements {
            let _ = write!(
                text,
                "\n// mesh_nodes: {} operations",
                el.nodes.op_count().total()
            );
        }
        text
    }
}

fn file_text(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    source: &str,
) -> Result<String, EmitError> {
    let tokens = items(eom, kernels, MAX_OPERATIONS_PER_FUNCTION)?;
    let file: syn::File = syn::parse2(tokens).map_err(|e| EmitError::Syntax {
        message: e.to_string(),
    })?;
    let mut out = preamble(eom, kernels, source);
    out.push('\n');
    out.push_str(&prettyplease::unparse(&file));
    Ok(out)
}

/// The `//` comment lines every emitted file of a model starts with, Rust or C: the
/// `@generated` line naming `source`, the figures and the model's documentation.
pub(crate) fn preamble(eom: &EquationsOfMotion, kernels: &Kernels, source: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "// @generated from {source} by flexlink generate; do not edit."
    );
    let _ = writeln!(out, "// {}", kernels.figures());
    // Plain comments, no inner `//!` docs: the file must also work under `include!` (a build
    // script's output in `OUT_DIR`), where inner attributes are not allowed.
    let _ = writeln!(out, "// Kernels of the model `{}`.", eom.name);
    if let Some(doc) = &eom.doc {
        let _ = writeln!(out, "//");
        for line in doc_lines(doc) {
            if line.is_empty() {
                let _ = writeln!(out, "//");
            } else {
                let _ = writeln!(out, "// {line}");
            }
        }
    }
    out
}

/// One emitted file, its path relative to the workspace root and its contents.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// E.g. `generated/src/beam_particle.rs`.
    pub path: String,
    /// The full text.
    pub contents: String,
}

/// Everything `flexlink generate` writes for the workspace at `root`: one module per
/// `model/*.flex` (sorted by name) and `generated/src/lib.rs` declaring them.
pub fn generate_workspace(root: &Path) -> Result<Vec<GeneratedFile>, EmitError> {
    let dir = root.join("model");
    let entries = std::fs::read_dir(&dir).map_err(|e| EmitError::Model {
        message: format!("cannot read `{}`: {e}", dir.display()),
    })?;
    let mut stems: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let path = e.path();
            let is_flex = path.extension().is_some_and(|x| x == "flex") && path.is_file();
            let stem = path.file_stem()?.to_str()?.to_string();
            is_flex.then_some(stem)
        })
        .collect();
    stems.sort();
    let mut files = Vec::with_capacity(stems.len() + 1);
    let mut modules = Vec::with_capacity(stems.len());
    for stem in &stems {
        let source = format!("model/{stem}.flex");
        let text = std::fs::read_to_string(root.join(&source)).map_err(|e| EmitError::Model {
            message: format!("cannot read `{source}`: {e}"),
        })?;
        let eom = EquationsOfMotion::from_source(&text).map_err(|d| EmitError::Model {
            message: d.render(&source, &text),
        })?;
        files.push(GeneratedFile {
            path: format!("generated/src/{stem}.rs"),
            contents: kernel_file(&eom, &source)?,
        });
        modules.push((stem.clone(), eom.doc.clone()));
    }
    files.push(GeneratedFile {
        path: "generated/src/lib.rs".into(),
        contents: lib_file(&modules),
    });
    Ok(files)
}

fn lib_file(modules: &[(String, Option<String>)]) -> String {
    let mut out = String::new();
    out.push_str("// @generated from model/*.flex by flexlink generate; do not edit.\n");
    out.push_str("//! Generated dynamics kernels of the models in `model/`.\n");
    out.push_str("//!\n");
    out.push_str("//! Every module is emitted by `flexlink generate` and must not be edited by hand; a test in\n");
    out.push_str(
        "//! the root package regenerates them in memory and fails when these files are stale.\n",
    );
    out.push_str("//! Build without `std` with `--no-default-features --features libm`.\n");
    out.push_str("#![cfg_attr(not(feature = \"std\"), no_std)]\n");
    out.push_str("#![forbid(unsafe_code)]\n\n");
    out.push_str("#[cfg(not(any(feature = \"std\", feature = \"libm\")))]\n");
    out.push_str("compile_error!(\"flexlink-kernels needs the `std` or the `libm` feature for sin and cos\");\n\n");
    for (stem, doc) in modules {
        // The model's documentation, as the module's.
        for line in doc_lines(doc.as_deref().unwrap_or("")) {
            if line.is_empty() {
                let _ = writeln!(out, "///");
            } else {
                let _ = writeln!(out, "/// {line}");
            }
        }
        // Formatted by prettyplease, not rustfmt; `cargo fmt --check` must not fight it.
        let _ = writeln!(out, "#[rustfmt::skip]");
        let _ = writeln!(out, "pub mod {stem};");
    }
    out
}

/// The lines of a model's documentation without the one space after `//!`.
fn doc_lines(doc: &str) -> impl Iterator<Item = &str> {
    doc.lines()
        .map(|line| line.strip_prefix(' ').unwrap_or(line))
}
