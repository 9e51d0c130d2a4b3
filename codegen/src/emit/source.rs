//! From a model file, named by the path as the user wrote it, to its kernels: what `model!`,
//! `flexlink generate` and build scripts call, so that all of them report a broken model the
//! same way, `file:line:col: error: ...` with that path, the source line, carets and
//! `found N errors`, exactly as `flexlink derive` does.

use std::path::Path;

use proc_macro2::TokenStream;

use crate::emit::error::EmitError;
use crate::emit::items::kernel_items_split;
use crate::emit::stub::stub_items;
use crate::emit::workspace::kernel_file;
use crate::mechanics::EquationsOfMotion;

/// The derived equations of the model text read from `file`; the diagnostics of a broken model
/// are rendered against `file` as given ([`EmitError::Model`]).
fn equations(file: &str, text: &str) -> Result<EquationsOfMotion, EmitError> {
    EquationsOfMotion::from_source(text).map_err(|d| EmitError::Model {
        message: d.render(file, text),
    })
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

/// What `model!` expands to for a model's text: the kernel items, or stubs with the message.
#[derive(Clone, Debug)]
pub struct Expansion {
    /// The kernel items, or [`stub_items`] when the model has errors.
    pub items: TokenStream,
    /// The rendered diagnostics when the model has errors, one message for all of them.
    pub error: Option<String>,
}

/// The expansion of the model text read from `file` (the path as written in the macro):
/// [`kernel_items_from_source`], or on error its rendered message and the stub items that
/// keep code using the module from failing as well.
pub fn expand_model(file: &str, text: &str, max_operations: usize) -> Expansion {
    match kernel_items_from_source(file, text, max_operations) {
        Ok(items) => Expansion { items, error: None },
        Err(e) => Expansion {
            items: stub_items(text),
            error: Some(e.to_string()),
        },
    }
}
