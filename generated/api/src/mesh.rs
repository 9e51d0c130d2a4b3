//! The interface of a mesh model's element kernels, in the manner of a form compiler (FFCx,
//! TSFC): one kernel per element type in the element's own coordinates, with the element's
//! position and length as arguments, the particle's kernel on the element that holds it, and
//! the terms outside the elements. The runtime assembles them over a mesh of any number of
//! elements straight into its arrow storage (`flexlink::assembly::AssembledMesh`); nothing a
//! kernel computes depends on the number of elements.

use crate::{Jacobians, Kernel, KernelError};

/// One element's terms in its own coordinates (`NE` of them: deflection and slope of both
/// nodes, then the model's coordinates outside the field); matrices row-major, symmetric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementTerms<const NE: usize> {
    /// Element mass matrix.
    pub mass: [[f64; NE]; NE],
    /// Element stiffness.
    pub stiffness: [[f64; NE]; NE],
    /// Element right-hand side.
    pub rhs: [f64; NE],
    /// Element kinetic energy.
    pub kinetic: f64,
    /// Element potential energy.
    pub potential: f64,
}

impl<const NE: usize> ElementTerms<NE> {
    /// All zeros.
    pub const ZERO: ElementTerms<NE> = ElementTerms {
        mass: [[0.0; NE]; NE],
        stiffness: [[0.0; NE]; NE],
        rhs: [0.0; NE],
        kinetic: 0.0,
        potential: 0.0,
    };
}

/// One element's exact derivatives in its own coordinates, row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementJacobians<const NE: usize> {
    /// `dr_i/dq_j`.
    pub rhs_position: [[f64; NE]; NE],
    /// `dr_i/dq'_j`.
    pub rhs_velocity: [[f64; NE]; NE],
    /// `sum_k dM_ik/dq_j qdd_k`.
    pub mass_position: [[f64; NE]; NE],
}

impl<const NE: usize> ElementJacobians<NE> {
    /// All zeros.
    pub const ZERO: ElementJacobians<NE> = ElementJacobians {
        rhs_position: [[0.0; NE]; NE],
        rhs_velocity: [[0.0; NE]; NE],
        mass_position: [[0.0; NE]; NE],
    };
}

/// Where a mesh model's element coordinates lie among its `N` coordinates, as data.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshLayout {
    /// The number of elements the kernel was generated for (the runtime may assemble the
    /// element kernels over any other number).
    pub elements: usize,
    /// The model index of the field's first coordinate; node `k` (from 1) has its deflection
    /// at `field_start + 2 (k - 1)` and its slope next to it (node 0 is clamped).
    pub field_start: usize,
    /// The model indices of the element coordinates after the field's four.
    pub others: &'static [usize],
    /// The element coordinate that selects the particle's element, if the model has one.
    pub selecting: Option<usize>,
}

impl MeshLayout {
    /// The field coordinates of one element, the first of its `NE`: deflection and slope of
    /// its two nodes (cubic Hermite elements); [`MeshLayout::others`] follow them.
    pub const FIELD_PER_ELEMENT: usize = 4;
}

/// The element kernels of a mesh model with `N` coordinates and `NE` coordinates per element.
///
/// Element kernels overwrite their output; the particle's add to it (on the element that
/// holds the particle, after the element's). The terms outside the elements read and write
/// the model's coordinates in the kernel's own order; they read only the coordinates outside
/// the field where [`MeshKernel::REST_READS_FIELD`] is `false`, and then the runtime may
/// assemble the element kernels over a mesh of any size.
pub trait MeshKernel<const N: usize, const NE: usize>: Kernel<N> {
    /// The layout of the elements.
    const LAYOUT: MeshLayout;
    /// Whether the terms outside the elements read or write a field coordinate.
    const REST_READS_FIELD: bool;
    /// The entries `(i, j)`, `i <= j`, of a beam element's mass matrix that change with the
    /// state; the others are fixed, so a runtime may factor their sum over the mesh once and
    /// update only these ([`MeshKernel::rhs_and_changing_mass_element`]).
    const ELEMENT_MASS_CHANGING: &'static [(usize, usize)];
    /// The number of values [`MeshKernel::element_shared`] writes.
    const ELEMENT_SHARED: usize;

    /// The first node and the span of the mesh.
    fn mesh_span(p: &Self::Params) -> (f64, f64);

    /// One element's M, K, r, T and V on `x_e .. x_e + h_e`.
    fn eval_element(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ElementTerms<NE>,
    );

    /// One element's M and r alone (the rest of `out` untouched).
    fn mass_and_rhs_element(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ElementTerms<NE>,
    );

    /// What every element's [`MeshKernel::rhs_and_changing_mass_element`] reads that depends
    /// only on the parameters and the coordinates all elements share, into `out`
    /// ([`MeshKernel::ELEMENT_SHARED`] values), from any element's coordinates.
    fn element_shared(p: &Self::Params, qe: &[f64; NE], qde: &[f64; NE], out: &mut [f64]);

    /// One element's right-hand side and the entries of its mass matrix at
    /// [`MeshKernel::ELEMENT_MASS_CHANGING`] (written, not added), `shared` from
    /// [`MeshKernel::element_shared`] at the same state.
    #[allow(clippy::too_many_arguments)]
    fn rhs_and_changing_mass_element(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        state: (&[f64; NE], &[f64; NE]),
        shared: &[f64],
        rhs: &mut [f64; NE],
        mass: &mut [f64],
    );

    /// One element's exact derivatives at the accelerations `qdde`.
    fn jacobians_element(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        state: (&[f64; NE], &[f64; NE], &[f64; NE]),
        out: &mut ElementJacobians<NE>,
    );

    /// The particle's M, K, r, T and V on its element, added to `out`; nothing without one.
    fn eval_particle(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ElementTerms<NE>,
    ) {
        let _ = (p, x_e, h_e, qe, qde, out);
    }

    /// The particle's M and r on its element, added to `out`.
    fn mass_and_rhs_particle(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ElementTerms<NE>,
    ) {
        let _ = (p, x_e, h_e, qe, qde, out);
    }

    /// The particle's exact derivatives on its element, added to `out`.
    fn jacobians_particle(
        p: &Self::Params,
        x_e: f64,
        h_e: f64,
        state: (&[f64; NE], &[f64; NE], &[f64; NE]),
        out: &mut ElementJacobians<NE>,
    ) {
        let _ = (p, x_e, h_e, state, out);
    }

    /// The terms outside the elements: M, K, r, T and V (row-major `N` by `N` matrices,
    /// written whole).
    fn eval_rest(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut crate::Evaluation<N>,
    ) -> Result<(), KernelError>;

    /// The terms outside the elements: M and r alone (written whole).
    fn mass_and_rhs_rest(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        mass: &mut [[f64; N]; N],
        rhs: &mut [f64; N],
    ) -> Result<(), KernelError>;

    /// The exact derivatives of the terms outside the elements (written whole), and `dr/du`
    /// into `rhs_input` (`N * INPUTS.len()` entries, column-major).
    fn jacobians_rest(
        p: &Self::Params,
        state: (&[f64; N], &[f64; N], &[f64; N]),
        inputs: &[f64],
        out: &mut Jacobians<N>,
        rhs_input: &mut [f64],
    ) -> Result<(), KernelError>;
}
