//! Reading a model file for a subcommand, with diagnostics rendered against the path as given.

use std::path::Path;

use flexlink_codegen::EquationsOfMotion;

use super::Failure;

/// Reads and derives the model at `path`; every model error is reported with its location.
pub(super) fn equations(path: &Path) -> Result<EquationsOfMotion, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::runtime(format!("cannot read model `{}`: {e}", path.display())))?;
    EquationsOfMotion::from_source(&text)
        .map_err(|d| Failure::rendered(d.render(&path.display().to_string(), &text)))
}
