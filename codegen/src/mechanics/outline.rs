//! The equations of a model that does not check, reduced to its declarations: every entry
//! zero. Emitted like any other equations, they give stub items with the real names and sizes.

use crate::lang::sema::Model;
use crate::mechanics::EquationsOfMotion;

impl EquationsOfMotion {
    /// The declarations of a model's text as far as they can be read (same names, units and
    /// docs, the same coordinates, inputs, outputs and mesh) with M, K, r, the energies, forces
    /// and outputs all zero; `None` when the text is not even a sequence of tokens.
    ///
    /// Meant for text that fails [`EquationsOfMotion::from_source`]: items with syntax errors
    /// are left out, a second declaration of a name is dropped, and nothing is reported.
    pub fn declarations_of(text: &str) -> Option<EquationsOfMotion> {
        Model::outline_of_source(text).map(|model| EquationsOfMotion::derive(&model))
    }
}
