//! Checks on derived equations that the model language cannot make: a coordinate without
//! inertia derives, but its acceleration is undefined at every state.

use crate::algebra::poly::Expr;
use crate::lang::diagnostic::Diagnostic;

use super::{EquationsOfMotion, Form};

impl EquationsOfMotion {
    /// The indices of coordinates whose row of the mass matrix is zero for every state (also
    /// in every element of a mesh): nothing in the kinetic energy moves them. A mesh held as
    /// its generic element has no whole matrices: the element's, the particle's and the rest's
    /// terms say which coordinates they move.
    pub fn massless_coordinates(&self) -> Vec<usize> {
        let zero_row = |m: &Vec<Vec<Expr>>, i: usize| {
            m.get(i).is_none_or(|row| row.iter().all(|e| e.is_zero()))
        };
        let all = 0..self.coordinates.len();
        match &self.form {
            Form::Lumped => all.filter(|&i| zero_row(&self.mass, i)).collect(),
            Form::Whole { regions, .. } => all
                .filter(|&i| zero_row(&self.mass, i))
                .filter(|&i| {
                    regions
                        .as_ref()
                        .is_none_or(|r| r.pieces.iter().all(|p| zero_row(&p.mass, i)))
                })
                .collect(),
            Form::Elements { elements: el, .. } => {
                let moved_by_elements = el.moved_coordinates();
                let moved_by_rest: Vec<usize> = el
                    .rest_coordinates
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| !zero_row(&el.rest.mass, i))
                    .map(|(_, &g)| g)
                    .collect();
                all.filter(|i| moved_by_elements.binary_search(i).is_err())
                    .filter(|i| moved_by_rest.binary_search(i).is_err())
                    .collect()
            }
        }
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

#[cfg(test)]
mod tests {
    use crate::mechanics::EquationsOfMotion;

    /// A beam of three elements with a bead that moves only with the beam's deflection: the
    /// bead's coordinate `u` has inertia only in the terms on each element; `z` has none.
    const BEAD: &str = "model bead; param rho_a; param m; param l; \
        space x in 0..l elements 3; field w = hermite(x, q); coord u; coord z; \
        let s = at(w, x, u); \
        kinetic = integral(1/2*rho_a*dt(w)^2) + 1/2*m*dt(s)^2; \
        potential = integral(1/2*d(w, x, 2)^2) + u^2 + z^2;";

    #[test]
    fn a_mesh_derived_for_its_kernels_finds_the_same_coordinates_without_inertia() {
        let full = EquationsOfMotion::from_source(BEAD).expect("derives");
        let lean = EquationsOfMotion::from_source_for_kernels(BEAD).expect("derives");
        let pieces = |eom: &EquationsOfMotion| eom.regions().map(|r| r.pieces.len());
        assert_eq!((pieces(&full), pieces(&lean)), (Some(3), None));
        assert!(matches!(lean.form, crate::mechanics::Form::Elements { .. }));
        let index = |name: &str| full.coordinates.iter().position(|c| c.name.name == name);
        let (u, z) = (index("u").expect("u"), index("z").expect("z"));
        // `u` moves only on the elements: the terms outside them leave its row zero.
        assert!(full.mass[u].iter().all(|e| e.is_zero()));
        assert_eq!(full.massless_coordinates(), vec![z]);
        assert_eq!(lean.massless_coordinates(), vec![z]);
    }
}
