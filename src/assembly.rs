//! A mesh-size-generic assembly of element kernels: any number of elements from one element
//! kernel, into the runtime's arrow storage ([`crate::arrow`]).
//!
//! The emitted element kernels (`mass_and_rhs_element`, `mass_and_rhs_particle`, ...) take the
//! element's position `x_e` and length `h_e` as arguments and do not depend on the number of
//! elements, so the kernel of the eight-element model assembles a beam of 64 or 256 elements
//! just as well: this module holds the part that depends on `N` (which model coordinate each
//! element coordinate is, where the nodes are, which element holds the particle).

use crate::arrow::{ArrowMatrix, ArrowShape};

/// A uniform mesh of cubic Hermite elements and where the element coordinates go.
#[derive(Clone, Debug, PartialEq)]
pub struct HermiteMesh {
    /// The number of elements.
    pub elements: usize,
    /// The mesh's first node.
    pub lower: f64,
    /// The element length.
    pub step: f64,
    /// The model index of the field's first coordinate.
    pub field_start: usize,
    /// The model indices of the element coordinates after the four of the field.
    pub others: Vec<usize>,
    /// The number of model coordinates.
    pub dimension: usize,
}

impl HermiteMesh {
    /// A mesh of `elements` elements over `lower..lower + span` whose field coordinates come
    /// first and whose other coordinates (`others` of them) follow: `2 elements + others`
    /// coordinates.
    pub fn field_first(elements: usize, lower: f64, span: f64, others: usize) -> HermiteMesh {
        HermiteMesh {
            elements,
            lower,
            step: span / elements as f64,
            field_start: 0,
            others: (2 * elements..2 * elements + others).collect(),
            dimension: 2 * elements + others,
        }
    }

    /// The arrow pattern of the assembled matrices.
    pub fn shape(&self) -> ArrowShape {
        ArrowShape::hermite(self.dimension, self.field_start, self.elements)
    }

    /// The model coordinate of element `e`'s coordinate `i`; `None` at the clamped node 0.
    #[inline]
    pub fn dof(&self, e: usize, i: usize) -> Option<usize> {
        if i < 4 {
            let node = e + i / 2;
            (node > 0).then(|| self.field_start + 2 * (node - 1) + i % 2)
        } else {
            self.others.get(i - 4).copied()
        }
    }

    /// The start `x_e` of element `e`.
    #[inline]
    pub fn node(&self, e: usize) -> f64 {
        self.lower + e as f64 * self.step
    }

    /// The element holding `x`: the lower one at a shared node, the end ones outside the mesh
    /// (the rule of the emitted `element_of`).
    pub fn locate(&self, x: f64) -> usize {
        (1..self.elements).take_while(|&k| x > self.node(k)).count()
    }

    /// Element `e`'s coordinates and velocities (zero at the clamped node).
    #[inline]
    pub fn gather<const NE: usize>(
        &self,
        q: &[f64],
        qd: &[f64],
        e: usize,
    ) -> ([f64; NE], [f64; NE]) {
        let (mut qe, mut qde) = ([0.0; NE], [0.0; NE]);
        for i in 0..NE {
            if let Some(g) = self.dof(e, i) {
                qe[i] = q[g];
                qde[i] = qd[g];
            }
        }
        (qe, qde)
    }

    /// Adds an element's symmetric matrix and vector to the model's.
    #[inline]
    #[allow(clippy::needless_range_loop)]
    pub fn scatter<const NE: usize>(
        &self,
        e: usize,
        mass: &[[f64; NE]; NE],
        rhs: &[f64; NE],
        out_mass: &mut ArrowMatrix,
        out_rhs: &mut [f64],
    ) {
        for i in 0..NE {
            let Some(gi) = self.dof(e, i) else { continue };
            out_rhs[gi] += rhs[i];
            for j in 0..=i {
                if let Some(gj) = self.dof(e, j) {
                    out_mass.add_symmetric(gi, gj, mass[i][j]);
                }
            }
        }
    }
}
