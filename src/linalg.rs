//! The runtime's linear algebra below the models: the factorisations the dynamics and the
//! integrators solve with, dense and in the arrow pattern of a mesh's matrices.

mod arrow;
mod dense_ldl;
mod dense_lu;

pub use arrow::{
    ArrowLdl, ArrowLu, ArrowLuError, ArrowMatrix, ArrowShape, MassSolver, WindowError, WindowLdl,
};
pub use dense_ldl::{cholesky_solve, Ldl};
pub(crate) use dense_lu::{ComplexLu, NewtonSolver, Singular};
