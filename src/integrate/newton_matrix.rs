//! Newton's matrix of an implicit step, formed from the exact derivatives a
//! [`Model`](crate::model::Model) fills into [`Jacobians`].
//!
//! With `M(q) q'' + K q = r(q, q', u)` and `F = r - K q`, the residual of an implicit step
//! `R(x) = M(q(x)) x - F(t, q(x), q'(x))`, where the step's formulas give `q` and `q'` as affine
//! functions of the trial acceleration `x` (`dq/dx = c_q I`, `dq'/dx = c_v I`), has the Jacobian
//!
//! ```text
//! dR/dx = M + c_q ((dM/dq) x - dr/dq + K) - c_v dr/dq'
//! ```
//!
//! which [`newton_matrix`] assembles from the blocks; an input law that reads the state adds
//! `-dr/du (c_q du/dq + c_v du/dq')`.

use crate::linalg::{Allocator, DefaultAllocator, Dim, Matrix};
use crate::model::Jacobians;

/// Newton's matrix `M + c_q ((dM/dq) x - dr/dq + K) - c_v dr/dq'` of an implicit step into
/// `out`, from the mass matrix, the stiffness and the blocks evaluated at the trial
/// acceleration `x`.
pub fn newton_matrix<D: Dim>(
    mass: &Matrix<D>,
    stiffness: &Matrix<D>,
    j: &Jacobians<D>,
    c_q: f64,
    c_v: f64,
    out: &mut Matrix<D>,
) where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    // Entry by entry in storage order, without an index check per operand.
    let columns = mass.as_slice().iter().zip(stiffness.as_slice());
    let derivatives = j
        .mass_position
        .as_slice()
        .iter()
        .zip(j.rhs_position.as_slice());
    let entries = columns.zip(derivatives).zip(j.rhs_velocity.as_slice());
    for (o, (((m, k), (dm, dr)), dv)) in out.as_mut_slice().iter_mut().zip(entries) {
        *o = m + c_q * (dm - dr + k) - c_v * dv;
    }
}
