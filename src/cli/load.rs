//! Reading a model file for a subcommand, with diagnostics rendered against the path as given.

use std::path::Path;

use flexlink_codegen::EquationsOfMotion;

use super::Failure;

/// Reads and derives the model at `path`; every model error is reported with its location,
/// and every warning printed on stderr.
pub(super) fn equations(path: &Path) -> Result<EquationsOfMotion, Failure> {
    equations_and_text(path).map(|(eom, _)| eom)
}

/// [`equations`] and the model file's text.
pub(super) fn equations_and_text(path: &Path) -> Result<(EquationsOfMotion, String), Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::usage(format!("cannot read model `{}`: {e}", path.display())))?;
    let file = path.display().to_string();
    let eom = EquationsOfMotion::from_source(&text)
        .map_err(|d| Failure::rendered(d.render(&file, &text)))?;
    let items = eom.warnings();
    if !items.is_empty() {
        eprintln!(
            "{}",
            flexlink_codegen::Diagnostics { items }.render_as("warning", &file, &text)
        );
    }
    Ok((eom, text))
}
