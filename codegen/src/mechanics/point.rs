//! The equations with the values at a particle kept as symbols: M and r derived by the chain
//! rule through the values ([`PointValues`]), so that a kernel computes the shape functions at
//! the particle, the field there and its rates once and builds every entry from them, as an
//! engineer writes these equations by hand. They are used only after expanding the values
//! gives the ordinary derivation's M and r exactly. Their derivatives (what Newton's matrix and
//! the linearization read) follow from them by the chain rule through the same values, so they
//! are exact too; the ordinary derivatives say which entries are zero, and a test expands every
//! entry to its ordinary one.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::point::{PointValue, PointValues};
use crate::algebra::poly::{AlgebraError, Expr};
use crate::lang::sema::PointEnergy;

use super::jacobian::{block_over, JacobianBlock};
use super::PieceEquations;

/// M, K, r, T and V over the model's symbols and the values at its particle.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PointEquations {
    /// The values at the particle, each over the model's symbols and earlier values.
    pub(crate) values: Vec<PointValue>,
    /// The terms; K is the ordinary derivation's (constant, it reads no value).
    pub(crate) terms: PieceEquations,
    /// The exact derivatives of M and r through the values, when they were asked for; the
    /// ordinary derivatives gave which entries are zero.
    pub(crate) jacobian: Option<JacobianBlock>,
}

impl PointEquations {
    /// Derives the terms of `energy` (over `coords`, with the generalized forces `forces`)
    /// and checks them against `expanded`, the ordinary derivation of the same energy: `None`
    /// unless every entry of M and r expands to it exactly. An entry that is zero there is zero
    /// here too, so the structure of M is the same.
    ///
    /// With `jacobian`, the ordinary derivatives of `expanded` over `coords` and the inputs
    /// named beside them, the derivatives are derived through the values too (the ordinary
    /// ones give only which entries are zero).
    pub(crate) fn derive(
        coords: &[TimeCoordinate],
        energy: &PointEnergy,
        forces: &[Expr],
        expanded: &PieceEquations,
        jacobian: Option<(&JacobianBlock, &[&str])>,
    ) -> Option<PointEquations> {
        let mut values = energy.values.clone();
        let (mut mass, mut rhs) = lagrange_at_point(
            coords,
            &energy.kinetic,
            &energy.potential,
            forces,
            &expanded.stiffness,
            &mut values,
        );
        let agrees = |structured: &mut Expr, ordinary: &Expr| {
            if ordinary.is_zero() {
                *structured = Expr::zero();
                return true;
            }
            values.expand(structured).is_ok_and(|e| e == *ordinary)
        };
        for (row, ordinary) in mass.iter_mut().zip(&expanded.mass) {
            for (m, o) in row.iter_mut().zip(ordinary) {
                if !agrees(m, o) {
                    return None;
                }
            }
        }
        for (r, o) in rhs.iter_mut().zip(&expanded.rhs) {
            if !agrees(r, o) {
                return None;
            }
        }
        let jacobian = jacobian.and_then(|(ordinary, inputs)| {
            let structured = block_over(coords, inputs, &mass, &rhs, &mut |e, z| values.diff(e, z));
            with_zeros_of(structured, ordinary)
        });
        Some(PointEquations {
            jacobian,
            values: values.values().to_vec(),
            terms: PieceEquations {
                mass,
                stiffness: expanded.stiffness.clone(),
                rhs,
                kinetic: energy.kinetic.clone(),
                potential: energy.potential.clone(),
            },
        })
    }

    /// The values as definitions for a kernel, in order (each reads only earlier ones).
    pub(crate) fn definitions(&self) -> Vec<(String, Expr)> {
        self.values
            .iter()
            .map(|v| (v.name.clone(), v.structured.clone()))
            .collect()
    }

    /// `f` applied to every term and every value (a change of variables).
    pub(crate) fn map(
        &self,
        f: &dyn Fn(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<PointEquations, AlgebraError> {
        let values = self
            .values
            .iter()
            .map(|v| {
                Ok(PointValue {
                    name: v.name.clone(),
                    expanded: f(&v.expanded)?,
                    structured: f(&v.structured)?,
                })
            })
            .collect::<Result<Vec<_>, AlgebraError>>()?;
        let jacobian = match &self.jacobian {
            Some(j) => Some(j.try_map(f)?),
            None => None,
        };
        Ok(PointEquations {
            values,
            terms: self.terms.try_map(f)?,
            jacobian,
        })
    }

    /// Every value replaced by its expanded form: the ordinary terms.
    #[cfg(test)]
    pub(crate) fn expand(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        let mut out = e.clone();
        for v in self.values.iter().rev() {
            if out.depends_on(&v.name) {
                out = out.subs(&v.name, &v.expanded)?;
            }
        }
        Ok(out)
    }
}

/// `structured` with the entries that are zero in `ordinary` (same shape) set to zero: an
/// entry whose terms cancel only once the values are expanded is not written by a kernel.
fn with_zeros_of(mut structured: JacobianBlock, ordinary: &JacobianBlock) -> Option<JacobianBlock> {
    for (rows, expected) in structured.blocks_mut().into_iter().zip(ordinary.blocks()) {
        if rows.len() != expected.len() {
            return None;
        }
        for (row, expected) in rows.iter_mut().zip(expected.iter()) {
            if row.len() != expected.len() {
                return None;
            }
            for (entry, ordinary) in row.iter_mut().zip(expected) {
                if ordinary.is_zero() {
                    *entry = Expr::zero();
                }
            }
        }
    }
    Some(structured)
}

/// M and r of `T - V` with forces `Q` as [`super::lagrange::lagrange`] derives them, every
/// derivative taken by the chain rule through the values; `stiffness` is the ordinary K.
fn lagrange_at_point(
    coords: &[TimeCoordinate],
    kinetic: &Expr,
    potential: &Expr,
    forces: &[Expr],
    stiffness: &[Vec<Expr>],
    values: &mut PointValues,
) -> (Vec<Vec<Expr>>, Vec<Expr>) {
    let n = coords.len();
    let mut mentioned = kinetic.symbols();
    mentioned.extend(potential.symbols());
    for v in values.values() {
        if mentioned.contains(v.name.as_str()) {
            mentioned.extend(v.expanded.symbols());
        }
    }
    let active: Vec<usize> = (0..n)
        .filter(|&i| {
            mentioned.contains(&coords[i].position) || mentioned.contains(&coords[i].velocity)
        })
        .collect();
    let mut momenta = vec![Expr::zero(); n];
    for &i in &active {
        momenta[i] = values.diff(kinetic, &coords[i].velocity);
    }
    let mut mass = vec![vec![Expr::zero(); n]; n];
    for (a, &i) in active.iter().enumerate() {
        for &j in &active[a..] {
            let mij = values.diff(&momenta[i], &coords[j].velocity);
            mass[j][i] = mij.clone();
            mass[i][j] = mij;
        }
    }
    let mut rhs: Vec<Expr> = forces.to_vec();
    for &i in &active {
        // `sum_k dp_i/dq_k q_k'` at once, so that the field's rates are the values `w_t(u)`.
        let mut r = &rhs[i] - &values.rate(&momenta[i], coords);
        r += &values.diff(kinetic, &coords[i].position);
        r -= &values.diff(potential, &coords[i].position);
        for &j in &active {
            r += &(&stiffness[i][j] * &Expr::symbol(&coords[j].position));
        }
        rhs[i] = r;
    }
    (mass, rhs)
}

#[cfg(test)]
mod tests {
    use crate::algebra::poly::Expr;
    use crate::mechanics::EquationsOfMotion;

    fn derive(text: &str) -> EquationsOfMotion {
        EquationsOfMotion::from_source(text).expect("model derives")
    }

    #[test]
    fn the_particle_models_derive_through_the_values_at_the_particle() {
        for text in [
            include_str!("../../../model/beam_particle.flex"),
            include_str!("../../../model/beam_particle_seed.flex"),
        ] {
            let eom = derive(text);
            let point = eom.point().expect("equations over the values");
            // `derive` kept them only because they expand to the ordinary ones; check again.
            let n = eom.coordinates.len();
            for i in 0..n {
                for j in 0..n {
                    let m = point.expand(&point.terms.mass[i][j]).unwrap();
                    assert_eq!(m, eom.mass[i][j], "{} M[{i}][{j}]", eom.name);
                }
                let r = point.expand(&point.terms.rhs[i]).unwrap();
                assert_eq!(r, eom.rhs[i], "{} r[{i}]", eom.name);
            }
            assert!(point.values.len() >= 4, "{:?}", point.values);
            // The derivatives through the values are the ordinary ones, inputs too.
            let structured = point
                .jacobian
                .as_ref()
                .expect("derivatives through the values");
            let ordinary = eom.jacobian_block();
            for (block, expected) in structured.blocks().into_iter().zip(ordinary.blocks()) {
                for (row, expected) in block.iter().zip(expected) {
                    for (entry, expected) in row.iter().zip(expected) {
                        assert_eq!(&point.expand(entry).unwrap(), expected, "{}", eom.name);
                    }
                }
            }
            assert!(!structured.rhs_input.iter().flatten().all(Expr::is_zero));
        }
    }

    #[test]
    fn the_mesh_particle_derives_through_the_values_in_its_local_coordinate() {
        let eom = derive(include_str!("../../../model/beam_particle_8.flex"));
        let el = eom.elements().expect("element equations");
        let point = el
            .particle_point
            .as_ref()
            .expect("particle over the values");
        let (_, terms) = el.particle.as_ref().unwrap();
        let n = el.coordinates.len();
        for i in 0..n {
            for j in 0..n {
                let m = point.expand(&point.terms.mass[i][j]).unwrap();
                assert_eq!(m, terms.mass[i][j], "M[{i}][{j}]");
            }
            assert_eq!(point.expand(&point.terms.rhs[i]).unwrap(), terms.rhs[i]);
        }
        // In `s_e` the values no longer read the element's position.
        for v in &point.values {
            assert!(!v.expanded.depends_on("x_e"), "{}: {}", v.name, v.expanded);
        }
    }

    #[test]
    fn the_mesh_particle_derivatives_through_the_values_expand_to_the_ordinary_ones() {
        let text = include_str!("../../../model/beam_particle_8.flex");
        for elements in ["1", "3", "8"] {
            let text = text.replace("elements 8", &format!("elements {elements}"));
            let eom = derive(&text);
            let el = eom.elements().expect("element equations");
            let point = el.particle_point.as_ref().expect("values at the particle");
            let structured = point
                .jacobian
                .as_ref()
                .expect("derivatives through the values");
            // The ordinary derivatives, in `s_e` with `d/du = ∂/∂u + (1/h_e) ∂/∂s_e`.
            let ordinary = el.particle_jacobian().expect("a particle");
            let mut through_values = 0;
            for (k, (block, expected)) in structured
                .blocks()
                .into_iter()
                .zip(ordinary.blocks())
                .enumerate()
            {
                assert_eq!(block.len(), expected.len());
                for (i, (row, expected)) in block.iter().zip(expected).enumerate() {
                    for (j, (entry, expected)) in row.iter().zip(expected).enumerate() {
                        let expanded = point.expand(entry).unwrap();
                        assert_eq!(
                            &expanded, expected,
                            "{elements} elements: block {k} ({i}, {j})"
                        );
                        through_values +=
                            usize::from(entry.symbols().iter().any(|s| s.starts_with("__at")));
                    }
                }
            }
            // The derivatives read the values; they are not the expansions again.
            assert!(through_values > 20, "{through_values} entries read a value");
        }
    }

    #[test]
    fn models_without_a_particle_have_no_values() {
        let eom = derive(include_str!("../../../model/flexible_link.flex"));
        assert!(eom.point().is_none());
    }
}
