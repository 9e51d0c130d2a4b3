//! Where an assembled mesh gets its terms: one element's, the particle's on the element that
//! holds it, and the terms outside the elements. Compiled kernels
//! ([`flexlink_kernel_api::MeshKernel`]) and the interpreter's element programs both implement
//! [`ElementSource`], so that [`super::AssembledMesh`] assembles, factors and solves them
//! with the same code.

use flexlink_codegen::ir::Slot;

use crate::model::EvalError;

/// Which terms an evaluation asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Terms {
    /// M, K, r, T and V.
    Full,
    /// M and r alone, what a time step needs besides the constant K.
    MassRhs,
    /// The exact derivatives `dr/dq`, `dr/dq'` and `(dM/dq) qdd`.
    Jacobians,
}

/// One element's position, length and state in its own coordinates.
#[derive(Clone, Copy, Debug)]
pub struct ElementState<'a> {
    /// The element's first node.
    pub x_e: f64,
    /// Its length.
    pub h_e: f64,
    /// Its coordinates (deflection and slope of both nodes, then the border's).
    pub q: &'a [f64],
    /// Their velocities.
    pub qd: &'a [f64],
    /// Their accelerations (read by [`Terms::Jacobians`] alone).
    pub qdd: &'a [f64],
}

/// One element's terms in its own coordinates, row-major `ne` by `ne` matrices.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalTerms {
    /// Mass matrix, symmetric (both triangles).
    pub mass: Vec<f64>,
    /// Stiffness, symmetric (both triangles).
    pub stiffness: Vec<f64>,
    /// Right-hand side.
    pub rhs: Vec<f64>,
    /// Kinetic energy.
    pub kinetic: f64,
    /// Potential energy.
    pub potential: f64,
    /// `dr_i/dq_j`.
    pub rhs_position: Vec<f64>,
    /// `dr_i/dq'_j`.
    pub rhs_velocity: Vec<f64>,
    /// `sum_k dM_ik/dq_j qdd_k`.
    pub mass_position: Vec<f64>,
}

impl LocalTerms {
    /// Zeros for an element of `ne` coordinates.
    pub fn new(ne: usize) -> LocalTerms {
        LocalTerms {
            mass: vec![0.0; ne * ne],
            stiffness: vec![0.0; ne * ne],
            rhs: vec![0.0; ne],
            kinetic: 0.0,
            potential: 0.0,
            rhs_position: vec![0.0; ne * ne],
            rhs_velocity: vec![0.0; ne * ne],
            mass_position: vec![0.0; ne * ne],
        }
    }

    /// Sets the terms of `what` to zero.
    pub fn clear(&mut self, what: Terms) {
        match what {
            Terms::Full => {
                self.mass.fill(0.0);
                self.stiffness.fill(0.0);
                self.rhs.fill(0.0);
                self.kinetic = 0.0;
                self.potential = 0.0;
            }
            Terms::MassRhs => {
                self.mass.fill(0.0);
                self.rhs.fill(0.0);
            }
            Terms::Jacobians => {
                self.rhs_position.fill(0.0);
                self.rhs_velocity.fill(0.0);
                self.mass_position.fill(0.0);
            }
        }
    }
}

/// The model's state, inputs and (for [`Terms::Jacobians`]) accelerations, what the terms
/// outside the elements read.
#[derive(Clone, Copy, Debug)]
pub struct RestState<'a> {
    /// Coordinates, model order.
    pub q: &'a [f64],
    /// Velocities.
    pub qd: &'a [f64],
    /// Inputs.
    pub inputs: &'a [f64],
    /// Accelerations.
    pub qdd: &'a [f64],
}

/// The element kernels of a mesh model, wherever they come from.
pub trait ElementSource {
    /// The coordinates of one element: the field's four, then the border's.
    fn local_len(&self) -> usize;

    /// The element coordinate (an index among [`ElementSource::local_len`]) that selects the
    /// element whose particle terms apply; `None` for a mesh without a particle.
    fn selecting(&self) -> Option<usize>;

    /// The first node and the span of the mesh at the current parameters.
    fn span(&self) -> Result<(f64, f64), EvalError>;

    /// Sets the parameters (in the model's order, checked by the caller).
    fn set_parameters(&mut self, values: &[f64]);

    /// One beam element's terms of `what` at `at` into `out`, overwriting them.
    fn element(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError>;

    /// The particle's terms of `what` on the element that holds it, added to `out`.
    fn particle(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError>;

    /// The terms of `what` outside the elements, handed to `add` by slot in model indices
    /// (M and K by one triangle; `dr/du` as [`flexlink_codegen::ir::Block::RhsInput`] with the
    /// input's index as the column).
    fn rest(
        &self,
        what: Terms,
        at: RestState<'_>,
        add: &mut dyn FnMut(Slot, f64),
    ) -> Result<(), EvalError>;

    /// The entries `(i, j)`, `i <= j`, of a beam element's mass matrix that change with the
    /// state, when the source has kernels of the changing part alone
    /// ([`ElementSource::changing`]); `None` (the default) otherwise.
    fn mass_changing(&self) -> Option<&[(usize, usize)]> {
        None
    }

    /// The number of values [`ElementSource::shared`] writes.
    fn shared_len(&self) -> usize {
        0
    }

    /// What every element's changing part reads that only the coordinates all elements
    /// share determine, from any element's state.
    fn shared(&self, at: &ElementState<'_>, out: &mut [f64]) {
        let _ = (at, out);
    }

    /// One element's right-hand side and the entries of its mass at
    /// [`ElementSource::mass_changing`], written into `rhs` and `mass`.
    fn changing(&self, at: &ElementState<'_>, shared: &[f64], rhs: &mut [f64], mass: &mut [f64]) {
        let _ = (at, shared, rhs, mass);
    }
}
