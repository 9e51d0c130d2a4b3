//! The runtime's linear algebra below the models: the matrix types, the dense factorisations
//! (`L D L^T`, `L U`), the arrow matrix of a mesh and its O(N) factorisations, and the
//! "structured, else dense" factorisation the mass solve and Newton's solve share
//! ([`StructuredElseDense`], over [`Factorization`]).
//!
//! Everything is generic over the dimension the nalgebra way: `D: Dim`, with `Const<N>`
//! (stack storage, loops the compiler unrolls) for kernels compiled into the binary and `Dyn`
//! (heap storage, sized once) for models derived at start-up. Workspaces are sized once;
//! factoring and solving allocate nothing.

mod arrow;
mod compensated;
mod dense_ldl;
mod dense_lu;
mod structured;

pub use flexlink_kernel_api::NotPositiveDefinite;
pub use nalgebra::allocator::Allocator;
pub use nalgebra::{Const, DefaultAllocator, Dim, Dyn};
use nalgebra::{OMatrix, OVector};

pub use arrow::{
    ArrowLdl, ArrowLu, ArrowLuError, ArrowMatrix, ArrowShape, OutsidePattern, WindowError,
    WindowLdl,
};
pub(crate) use compensated::CompensatedSum;
pub use dense_ldl::{cholesky_solve, Ldl};
pub use dense_lu::Singular;
pub(crate) use dense_lu::{ComplexLu, Lu};
pub(crate) use structured::NewtonSolver;
pub use structured::{
    ArrowLdlWorkspace, MassSolver, NotFactored, StructuredElseDense, StructuredFactorization,
};

/// A vector of `D` coordinates (or velocities, accelerations, forces).
pub type Vector<D> = OVector<f64, D>;

/// A `D` by `D` matrix (mass, stiffness, Jacobian).
pub type Matrix<D> = OMatrix<f64, D, D>;

/// Every entry of `m` set to zero in one pass over its storage: nalgebra's `fill` walks a
/// matrix sized at run time entry by entry, several times slower on the large matrices of a
/// mesh.
pub(crate) fn zero_matrix<D: Dim>(m: &mut Matrix<D>)
where
    DefaultAllocator: Allocator<D, D>,
{
    m.as_mut_slice().fill(0.0);
}

/// `to = from` in one pass over the storage (see [`zero_matrix`]).
pub(crate) fn copy_matrix<D: Dim>(to: &mut Matrix<D>, from: &Matrix<D>)
where
    DefaultAllocator: Allocator<D, D>,
{
    to.as_mut_slice().copy_from_slice(from.as_slice());
}

/// A factorisation of `D` by `D` matrices in a workspace sized once, which solves with its
/// last successful factors: what the dynamics and the integrators solve through, whether the
/// factors are dense or structured.
pub trait Factorization<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Why a matrix could not be factored.
    type Error;

    /// A workspace for matrices of dimension `dim` (the only allocation).
    fn with_dimension(dim: D) -> Self
    where
        Self: Sized;

    /// Factors `m`.
    fn factor(&mut self, m: &Matrix<D>) -> Result<(), Self::Error>;

    /// Solves `A x = b` in place (`b` becomes `x`) with the factors of the last successful
    /// [`Factorization::factor`].
    fn solve_in_place(&mut self, b: &mut Vector<D>);
}
