//! The form of a model's equations, decided once when they are derived: every consumer
//! matches on [`Form`] instead of testing which fields are filled.

use crate::algebra::poly::Expr;

use super::{ElementEquations, EquationsOfMotion, PieceEquations};

/// How a model's equations are held.
#[derive(Clone, Debug, PartialEq)]
pub enum Form {
    /// One set of equations: [`EquationsOfMotion::mass`], `stiffness` and `rhs` are the whole
    /// model's, and no coordinate selects a mesh element (no mesh, or a mesh with neither a
    /// coordinate on it nor a generic element).
    Lumped,
    /// A mesh held whole (what [`EquationsOfMotion::derive`] returns, the reference every
    /// element kernel is checked against): `mass`, `stiffness` and `rhs` over every
    /// coordinate are the terms every element shares.
    Whole {
        /// With a coordinate on the mesh (a particle), its extra terms on each element.
        regions: Option<RegionEquations>,
        /// The same equations as one generic element, when the model has that form.
        elements: Option<ElementEquations>,
    },
    /// A mesh held as its generic element alone, the form the kernels of a mesh read when
    /// every one of them is an element kernel (what
    /// [`EquationsOfMotion::from_source_for_kernels`] returns then). The whole model's `mass`, `stiffness` and `rhs` (N x N, 1.6 GB each at
    /// 4096 elements) and the particle's terms on each element (3.4 GB at 256) are not
    /// derived: those fields are empty.
    Elements {
        /// The generic element, the particle's terms on its element and the rest.
        elements: ElementEquations,
        /// The coordinate on the mesh, if any, and the mesh nodes it is located among.
        selection: Option<Selection>,
    },
}

/// A coordinate on a mesh and the nodes that say which element holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// Index of the selecting coordinate.
    pub coordinate: usize,
    /// The mesh nodes, increasing; element `e` is `breaks[e] <= q <= breaks[e + 1]`.
    pub breaks: Vec<Expr>,
}

/// The per-element parts of a model whose energy depends on the element holding a coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionEquations {
    /// Index of the selecting coordinate.
    pub coordinate: usize,
    /// The mesh nodes, increasing; element `e` is `breaks[e] <= q <= breaks[e + 1]`.
    pub breaks: Vec<Expr>,
    /// The terms added on each element, one per element.
    pub pieces: Vec<PieceEquations>,
}

impl EquationsOfMotion {
    /// With a coordinate on a mesh held whole, its extra terms on each element
    /// ([`Form::Whole`]); `None` in the other forms.
    pub fn regions(&self) -> Option<&RegionEquations> {
        match &self.form {
            Form::Whole { regions, .. } => regions.as_ref(),
            Form::Lumped | Form::Elements { .. } => None,
        }
    }

    /// The generic element of a mesh, in either mesh form.
    pub fn elements(&self) -> Option<&ElementEquations> {
        match &self.form {
            Form::Whole { elements, .. } => elements.as_ref(),
            Form::Elements { elements, .. } => Some(elements),
            Form::Lumped => None,
        }
    }

    /// The coordinate on a mesh and the mesh nodes, in either mesh form.
    pub fn selection(&self) -> Option<(usize, &[Expr])> {
        match &self.form {
            Form::Whole {
                regions: Some(r), ..
            } => Some((r.coordinate, &r.breaks)),
            Form::Elements {
                selection: Some(s), ..
            } => Some((s.coordinate, &s.breaks)),
            _ => None,
        }
    }
}
