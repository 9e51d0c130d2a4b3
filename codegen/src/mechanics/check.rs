//! Checks on derived equations that the model language cannot make: a coordinate without
//! inertia derives, but its acceleration is undefined at every state.

use crate::lang::diagnostic::Diagnostic;

use super::EquationsOfMotion;

impl EquationsOfMotion {
    /// The indices of coordinates whose row of the mass matrix is zero for every state (also
    /// in every element of a mesh): nothing in the kinetic energy moves them.
    pub fn massless_coordinates(&self) -> Vec<usize> {
        let zero_row = |m: &Vec<Vec<crate::algebra::poly::Expr>>, i: usize| {
            m.get(i).is_none_or(|row| row.iter().all(|e| e.is_zero()))
        };
        (0..self.coordinates.len())
            .filter(|&i| zero_row(&self.mass, i))
            .filter(|&i| {
                self.regions
                    .as_ref()
                    .is_none_or(|r| r.pieces.iter().all(|p| zero_row(&p.mass, i)))
            })
            .collect()
    }

    /// Warnings about equations that derive but cannot be integrated, each at the
    /// declaration it names; `simulate` refuses a model that has any.
    pub fn warnings(&self) -> Vec<Diagnostic> {
        self.massless_coordinates()
            .into_iter()
            .map(|i| {
                let c = &self.coordinates[i].name;
                Diagnostic::new(
                    c.span,
                    format!(
                        "coordinate `{}` has no inertia: its row of the mass matrix is zero for every state, so its acceleration is undefined (give it kinetic energy, or remove it)",
                        c.name
                    ),
                )
            })
            .collect()
    }
}
