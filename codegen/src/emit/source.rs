//! From a model file, named by the path as the user wrote it, to its kernels: what `model!`,
//! `flexlink generate` and build scripts call, so that all of them report a broken model the
//! same way, `file:line:col: error: ...` with that path, the source line, carets and
//! `found N errors`, exactly as `flexlink derive` does.
//!
//! [`generate_file`] is the one writer of a single model's kernel file, [`generate_c_files`] of
//! its C kernels: `flexlink generate --model [--lang c]` and build scripts call them.

use std::path::Path;

use proc_macro2::TokenStream;

use crate::emit::c::{c_files, CFiles};
use crate::emit::error::{EmitError, GenerateError};
use crate::emit::items::kernel_items_split;
use crate::emit::stub::stub_items;
use crate::emit::workspace::kernel_file;
use crate::mechanics::EquationsOfMotion;

/// The derived equations of the model text read from `file`; the diagnostics of a broken model
/// are rendered against `file` as given ([`EmitError::Model`]).
fn equations(file: &str, text: &str) -> Result<EquationsOfMotion, EmitError> {
    match crate::lang::sema::Model::from_source(text) {
        Ok(model) => Ok(EquationsOfMotion::derive_for_kernels(&model)),
        Err(d) => Err(EmitError::Model {
            message: d.render(file, text),
        }),
    }
}

/// An error of emission named with its file, unless it already names it.
fn in_file(file: &str, error: EmitError) -> EmitError {
    match error {
        EmitError::Model { .. } | EmitError::InFile { .. } => error,
        other => EmitError::InFile {
            file: file.to_string(),
            error: Box::new(other),
        },
    }
}

/// The kernel items of the model text read from `file` (the path as the user wrote it, used
/// only in messages), functions split into parts of at most `max_operations` operations.
pub fn kernel_items_from_source(
    file: &str,
    text: &str,
    max_operations: usize,
) -> Result<TokenStream, EmitError> {
    let eom = equations(file, text)?;
    kernel_items_split(&eom, max_operations).map_err(|e| in_file(file, e))
}

/// The formatted kernel module of the model text read from `file`, its header naming `file`.
pub fn kernel_file_from_source(file: &str, text: &str) -> Result<String, EmitError> {
    let eom = equations(file, text)?;
    kernel_file(&eom, file).map_err(|e| in_file(file, e))
}

/// [`kernel_file_from_source`] of the file at `path`, which names it in every message and in
/// the header as given (relative paths stay relative).
pub fn kernel_file_from_path(path: &Path) -> Result<String, EmitError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| EmitError::Model {
        message: format!("cannot read model `{file}`: {e}"),
    })?;
    kernel_file_from_source(&file, &text)
}

/// What [`generate_file`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Written {
    /// The output file was created or its contents replaced.
    Changed,
    /// The output file already held exactly these bytes and was left alone (its modification
    /// time too, so nothing that depends on it rebuilds).
    Unchanged,
}

/// Writes the kernels of the model file `model` to `out`: the bytes `model!` expands to,
/// formatted by prettyplease under the `@generated` header that names `model` as given (so a
/// relative path stays relative), for build scripts and for crates that prefer checked-in code
/// to the proc macro.
///
/// The file has no inner attributes, so it works both as a module file (`mod arm;`) and under
/// `include!`. It needs `flexlink-kernel-api` among the using crate's dependencies, and `libm`
/// when that crate enables a `libm` feature for `no_std`.
///
/// On any error nothing is written and an existing `out` is left as it was; the error's
/// `Display` is the rendered diagnostic of a broken model. A build script (which runs in its
/// package's root, so relative paths work):
///
/// ```no_run
/// // The body of `fn main` in build.rs, with `flexlink-codegen` in [build-dependencies]:
/// println!("cargo::rerun-if-changed=model/arm.flex");
/// let out = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("arm.rs");
/// if let Err(e) = flexlink_codegen::generate_file("model/arm.flex", &out) {
///     eprintln!("{e}"); // the rendered diagnostic, `model/arm.flex:7:17: error: ...`
///     std::process::exit(1);
/// }
/// // And in src/lib.rs: `pub mod arm { include!(concat!(env!("OUT_DIR"), "/arm.rs")); }`
/// ```
pub fn generate_file(
    model: impl AsRef<Path>,
    out: impl AsRef<Path>,
) -> Result<Written, GenerateError> {
    let (model, out) = (model.as_ref(), out.as_ref());
    let text = std::fs::read_to_string(model).map_err(|source| GenerateError::Read {
        path: model.to_path_buf(),
        source,
    })?;
    let contents = kernel_file_from_source(&model.display().to_string(), &text)?;
    write_atomically(out, &contents)
}

/// Writes `contents` to `out` through a sibling file renamed over it, so a failed write leaves
/// `out` as it was; a file that already holds these bytes is left alone.
fn write_atomically(out: &Path, contents: &str) -> Result<Written, GenerateError> {
    if std::fs::read(out).ok().as_deref() == Some(contents.as_bytes()) {
        return Ok(Written::Unchanged);
    }
    let write_error = |source| GenerateError::Write {
        path: out.to_path_buf(),
        source,
    };
    let mut partial = out.as_os_str().to_owned();
    partial.push(".partial");
    let partial = std::path::PathBuf::from(partial);
    std::fs::write(&partial, contents).map_err(write_error)?;
    std::fs::rename(&partial, out).map_err(|e| {
        let _ = std::fs::remove_file(&partial);
        write_error(e)
    })?;
    Ok(Written::Changed)
}

/// The C kernels of the model text read from `file` (named as given in messages and in the
/// `@generated` line).
pub fn c_files_from_source(file: &str, text: &str) -> Result<CFiles, EmitError> {
    let eom = equations(file, text)?;
    c_files(&eom, file).map_err(|e| in_file(file, e))
}

/// Writes the C kernels of the model file `model` into the directory `dir`: `NAME.h` and
/// `NAME.c`, `NAME` the model's name; returns the two paths and whether either changed.
///
/// Nothing is written when the model has errors, and each file is replaced atomically, so an
/// existing file is either left as it was or holds the new text. A build script of a C or
/// mixed project (`cc` crate, CMake) calls it the way [`generate_file`] is called for Rust:
///
/// ```no_run
/// let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
/// match flexlink_codegen::generate_c_files("model/arm.flex", &out) {
///     Ok(files) => println!("cargo::rerun-if-changed=model/arm.flex ({})", files.source.display()),
///     Err(e) => {
///         eprintln!("{e}");
///         std::process::exit(1);
///     }
/// }
/// ```
pub fn generate_c_files(
    model: impl AsRef<Path>,
    dir: impl AsRef<Path>,
) -> Result<WrittenC, GenerateError> {
    let (model, dir) = (model.as_ref(), dir.as_ref());
    let text = std::fs::read_to_string(model).map_err(|source| GenerateError::Read {
        path: model.to_path_buf(),
        source,
    })?;
    let files = c_files_from_source(&model.display().to_string(), &text)?;
    let header = dir.join(format!("{}.h", files.name));
    let source = dir.join(format!("{}.c", files.name));
    let h = write_atomically(&header, &files.header)?;
    let c = write_atomically(&source, &files.source)?;
    let written = if h == Written::Unchanged && c == Written::Unchanged {
        Written::Unchanged
    } else {
        Written::Changed
    };
    Ok(WrittenC {
        header,
        source,
        written,
    })
}

/// What [`generate_c_files`] wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WrittenC {
    /// The path of `NAME.h`.
    pub header: std::path::PathBuf,
    /// The path of `NAME.c`.
    pub source: std::path::PathBuf,
    /// Whether either file changed.
    pub written: Written,
}

/// What `model!` expands to for a model's text: the kernel items, or stubs with the message.
#[derive(Clone, Debug)]
pub struct Expansion {
    /// The kernel items, or [`stub_items`] when the model has errors.
    pub items: TokenStream,
    /// The rendered diagnostics when the model has errors, one message for all of them.
    pub error: Option<String>,
    /// The rendered warnings of a model that derives (a coordinate without inertia), as
    /// `flexlink derive` prints them.
    pub warning: Option<String>,
}

/// The expansion of the model text read from `file` (the path as written in the macro):
/// [`kernel_items_from_source`], or on error its rendered message and the stub items that
/// keep code using the module from failing as well.
pub fn expand_model(file: &str, text: &str, max_operations: usize) -> Expansion {
    let expanded = equations(file, text).and_then(|eom| {
        let items = kernel_items_split(&eom, max_operations).map_err(|e| in_file(file, e))?;
        Ok((items, eom.warnings()))
    });
    match expanded {
        Ok((items, warnings)) => Expansion {
            items,
            error: None,
            warning: (!warnings.is_empty()).then(|| {
                crate::lang::diagnostic::Diagnostics { items: warnings }
                    .render_as("warning", file, text)
            }),
        },
        Err(e) => Expansion {
            items: stub_items(text),
            error: Some(e.to_string()),
            warning: None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
    use crate::mechanics::Form;

    /// A fresh directory under the system's temporary directory.
    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("flexlink-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch directory");
        dir
    }

    #[test]
    fn a_mesh_emits_the_same_files_without_the_particle_on_each_element() {
        let text = include_str!("../../../model/beam_particle_8.flex");
        for elements in ["1", "3", "8"] {
            let text = text.replace("elements 8", &format!("elements {elements}"));
            let model = crate::lang::sema::Model::from_source(&text).expect("checks");
            let full = EquationsOfMotion::derive(&model);
            let lean = EquationsOfMotion::derive_for_kernels(&model);
            // Not vacuous: the lean form holds the element alone, the whole one every piece.
            let Form::Elements {
                selection: Some(selection),
                ..
            } = &lean.form
            else {
                panic!("a mesh held as its element: {:?}", lean.form);
            };
            let full_regions = full.regions().expect("mesh");
            assert_eq!(
                full_regions.pieces.len(),
                elements.parse::<usize>().unwrap()
            );
            assert_eq!(selection.breaks, full_regions.breaks);
            let rust = |eom: &EquationsOfMotion| crate::emit::workspace::kernel_file(eom, "m.flex");
            assert_eq!(
                rust(&lean).unwrap(),
                rust(&full).unwrap(),
                "{elements} elements"
            );
            let c = |eom: &EquationsOfMotion| crate::emit::c::c_files(eom, "m.flex").unwrap();
            let (lean_c, full_c) = (c(&lean), c(&full));
            assert_eq!(lean_c.header, full_c.header);
            assert_eq!(lean_c.source, full_c.source);
        }
        // A model without a mesh derives the same either way.
        let text = include_str!("../../../model/beam_particle.flex");
        let model = crate::lang::sema::Model::from_source(text).expect("checks");
        assert_eq!(
            EquationsOfMotion::derive_for_kernels(&model),
            EquationsOfMotion::derive(&model)
        );
    }

    #[test]
    fn the_generated_file_is_the_macro_expansion_formatted_under_the_header() {
        let dir = scratch("generate-file");
        let model = dir.join("arm.flex");
        let text = include_str!("../../../tests/ui/mesh_model.flex");
        std::fs::write(&model, text).expect("model written");
        let out = dir.join("arm.rs");
        assert_eq!(generate_file(&model, &out).ok(), Some(Written::Changed));
        let first = std::fs::read(&out).expect("file written");
        assert_eq!(generate_file(&model, &out).ok(), Some(Written::Unchanged));
        assert_eq!(std::fs::read(&out).expect("file kept"), first);

        let file = String::from_utf8(first).expect("utf-8");
        let given = model.display().to_string();
        let header = format!("// @generated from {given} by flexlink generate; do not edit.\n");
        assert!(file.starts_with(&header), "{file}");
        let expansion = expand_model(&given, text, MAX_OPERATIONS_PER_FUNCTION);
        assert!(expansion.error.is_none());
        let items: syn::File = syn::parse2(expansion.items).expect("expansion parses");
        assert!(file.ends_with(&prettyplease::unparse(&items)));
        // Only comments before the items: the file works under `include!` too.
        let parsed: syn::File = syn::parse_str(&file).expect("file parses");
        assert!(parsed.attrs.is_empty(), "no inner attributes");
        assert_eq!(parsed.items.len(), items.items.len());
    }

    #[test]
    fn a_broken_model_writes_nothing_and_displays_the_rendered_diagnostic() {
        let dir = scratch("generate-file-broken");
        let model = dir.join("broken.flex");
        let text = include_str!("../../../tests/ui/broken_model.flex");
        std::fs::write(&model, text).expect("model written");
        let out = dir.join("broken.rs");
        std::fs::write(&out, "// kept\n").expect("existing output");
        let error = generate_file(&model, &out).expect_err("the model has an error");
        let given = model.display().to_string();
        let expected = EquationsOfMotion::from_source(text)
            .err()
            .map(|d| d.render(&given, text));
        assert_eq!(Some(error.to_string()), expected);
        assert!(matches!(
            error,
            GenerateError::Emit(EmitError::Model { .. })
        ));
        assert_eq!(
            std::fs::read_to_string(&out).ok().as_deref(),
            Some("// kept\n")
        );
        assert!(!dir.join("broken.rs.partial").exists());

        let missing = generate_file(dir.join("missing.flex"), dir.join("missing.rs"));
        assert!(
            matches!(missing, Err(GenerateError::Read { .. })),
            "{missing:?}"
        );
        assert!(!dir.join("missing.rs").exists());
        let good = dir.join("good.flex");
        std::fs::write(&good, include_str!("../../../tests/ui/mesh_model.flex")).expect("model");
        let unwritable = generate_file(&good, dir.join("no/such/dir/arm.rs"));
        assert!(
            matches!(unwritable, Err(GenerateError::Write { .. })),
            "{unwritable:?}"
        );
    }
}
