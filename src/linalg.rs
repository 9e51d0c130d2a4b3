//! The runtime's linear algebra below the models: the factorisations the dynamics and the
//! integrators solve with. (The arrow-structured matrices of a mesh live in [`crate::arrow`].)

mod dense_ldl;

pub use dense_ldl::{cholesky_solve, Ldl};
