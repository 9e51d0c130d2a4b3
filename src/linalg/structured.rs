//! One "structured, else dense" factorisation for the mass solve and Newton's solve.
//!
//! A mesh model's matrices have the arrow pattern, whose factorisations are O(N); but a matrix
//! may leave the pattern (a term outside the elements that couples distant nodes, an input
//! law that reads a field coordinate) or need what the pattern's elimination does not do (row
//! exchanges). [`StructuredElseDense`] tries the structured factorisation and, when it refuses
//! the matrix, factors the same matrix densely, so the structure only ever makes a solve
//! faster, never different in what it accepts. A structured factorisation that takes the
//! matrix but finds it cannot be factored (a pivot of `M` that is not positive) gives the
//! answer the dense one would, without the O(N^3) work.

use super::arrow::outside_band;
use super::{
    Allocator, ArrowLdl, ArrowLu, ArrowLuError, ArrowMatrix, ArrowShape, DefaultAllocator, Dim,
    Factorization, Ldl, Lu, Matrix, NotPositiveDefinite, OutsidePattern, Singular, Vector,
};

/// Why a [`StructuredFactorization`] did not factor a matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NotFactored<R, E> {
    /// The matrix does not fit the structure: the dense factorisation takes it.
    Refused(R),
    /// The matrix fits but cannot be factored, as the dense factorisation would find too.
    Failed(E),
}

/// What a structured factorisation made of one matrix.
type Attempt<R, E> = Result<(), NotFactored<R, E>>;

/// A factorisation in a sparsity structure (the arrow pattern), given the matrix densely.
pub trait StructuredFactorization<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Why a matrix does not fit the structure (kept for diagnostics).
    type Refusal;
    /// Why a matrix that fits cannot be factored: the dense factorisation's error.
    type Error;

    /// A workspace for matrices of `shape` (the only allocation).
    fn new(shape: &ArrowShape) -> Self;

    /// Factors `m` in the structure.
    fn factor(&mut self, m: &Matrix<D>) -> Result<(), NotFactored<Self::Refusal, Self::Error>>;

    /// Solves `A x = b` in place with the factors of the last successful
    /// [`StructuredFactorization::factor`].
    fn solve_in_place(&mut self, b: &mut [f64]);
}

/// A structured factorisation `S` where a structure is given and takes the matrix, else the
/// dense `F`, in workspaces sized once (the dense one made on first use: a mesh model whose
/// matrices always fit never allocates it).
#[derive(Clone, Debug)]
pub struct StructuredElseDense<S, F, D: Dim>
where
    S: StructuredFactorization<D>,
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    structured: Option<S>,
    dense: Option<F>,
    dim: D,
    /// Whether the structure took the last matrix.
    structured_used: bool,
    /// Why the structure last refused a matrix.
    refusal: Option<S::Refusal>,
}

impl<S, F, D: Dim> StructuredElseDense<S, F, D>
where
    S: StructuredFactorization<D>,
    F: Factorization<D>,
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// A workspace for dimension `dim`, structured when `shape` fits it.
    pub fn new(dim: D, shape: Option<&ArrowShape>) -> Self {
        StructuredElseDense {
            structured: shape
                .filter(|s| s.dimension == dim.value() && s.is_valid())
                .map(S::new),
            dense: None,
            dim,
            structured_used: false,
            refusal: None,
        }
    }

    /// Whether a structure is in use (tried first).
    pub fn is_structured(&self) -> bool {
        self.structured.is_some()
    }

    /// Whether the structure took the last matrix.
    pub fn last_was_structured(&self) -> bool {
        self.structured_used
    }

    /// Whether the last matrix went to the dense factorisation although a structure is in use.
    pub fn fell_back_to_dense(&self) -> bool {
        self.is_structured() && !self.structured_used
    }

    /// Why the structure last refused a matrix; `None` after one it took.
    pub fn refusal(&self) -> Option<&S::Refusal> {
        self.refusal.as_ref()
    }

    /// The structured workspace, to build a matrix in directly; `None` without a structure.
    pub fn structured_mut(&mut self) -> Option<&mut S> {
        self.structured.as_mut()
    }

    /// Records the structure's answer: `Some` when it is final, `None` when the dense
    /// factorisation is to take the matrix.
    fn settle(
        &mut self,
        attempt: Option<Attempt<S::Refusal, S::Error>>,
    ) -> Option<Result<(), S::Error>> {
        self.structured_used = false;
        let result = match attempt? {
            Err(NotFactored::Refused(r)) => {
                self.refusal = Some(r);
                return None;
            }
            Ok(()) => Ok(()),
            Err(NotFactored::Failed(e)) => Err(e),
        };
        self.structured_used = true;
        self.refusal = None;
        Some(result)
    }
}

impl<S, F, D: Dim> Factorization<D> for StructuredElseDense<S, F, D>
where
    S: StructuredFactorization<D, Error = F::Error>,
    F: Factorization<D>,
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    type Error = F::Error;

    fn with_dimension(dim: D) -> Self {
        StructuredElseDense::new(dim, None)
    }

    fn factor(&mut self, m: &Matrix<D>) -> Result<(), F::Error> {
        let attempt = self.structured.as_mut().map(|s| s.factor(m));
        if let Some(done) = self.settle(attempt) {
            return done;
        }
        let dim = self.dim;
        self.dense
            .get_or_insert_with(|| F::with_dimension(dim))
            .factor(m)
    }

    fn solve_in_place(&mut self, b: &mut Vector<D>) {
        match (&mut self.structured, &mut self.dense) {
            (Some(s), _) if self.structured_used => s.solve_in_place(b.as_mut_slice()),
            (_, Some(dense)) => dense.solve_in_place(b),
            _ => {}
        }
    }
}

/// The arrow pattern of a symmetric matrix loaded from its dense form, and its `L D L^T`.
#[derive(Clone, Debug)]
pub struct ArrowLdlWorkspace {
    matrix: ArrowMatrix,
    ldl: ArrowLdl,
}

impl<D: Dim> StructuredFactorization<D> for ArrowLdlWorkspace
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    type Refusal = OutsidePattern;
    type Error = NotPositiveDefinite;

    fn new(shape: &ArrowShape) -> Self {
        ArrowLdlWorkspace {
            matrix: ArrowMatrix::new(shape),
            ldl: ArrowLdl::new(shape),
        }
    }

    fn factor(
        &mut self,
        m: &Matrix<D>,
    ) -> Result<(), NotFactored<OutsidePattern, NotPositiveDefinite>> {
        if let Some(outside) = outside_band(self.matrix.shape(), |i, j| m[(i, j)]) {
            return Err(NotFactored::Refused(outside));
        }
        self.matrix.load(|i, j| m[(i, j)]);
        self.ldl.factor(&self.matrix).map_err(NotFactored::Failed)
    }

    fn solve_in_place(&mut self, b: &mut [f64]) {
        self.ldl.solve_in_place(b);
    }
}

/// The arrow `L U` of Newton's matrix given densely: any refusal (an entry outside the
/// pattern, a pivot the band's elimination without row exchanges cannot take) goes to the
/// dense `L U` with partial pivoting, which alone decides that the matrix is singular.
impl<D: Dim> StructuredFactorization<D> for ArrowLu
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    type Refusal = ArrowLuError;
    type Error = Singular;

    fn new(shape: &ArrowShape) -> Self {
        ArrowLu::new(shape)
    }

    fn factor(&mut self, m: &Matrix<D>) -> Result<(), NotFactored<ArrowLuError, Singular>> {
        self.load(|i, j| m[(i, j)])
            .and_then(|norm| ArrowLu::factor(self, norm))
            .map_err(NotFactored::Refused)
    }

    fn solve_in_place(&mut self, b: &mut [f64]) {
        ArrowLu::solve_in_place(self, b);
    }
}

/// The factorisation of `M` the dynamics and the integrators solve with: the arrow
/// `L D L^T` when the model reports the structure of its mass matrix
/// ([`crate::model::Model::mass_structure`]), else (or for an `M` outside the pattern) the
/// dense one.
pub type MassSolver<D> = StructuredElseDense<ArrowLdlWorkspace, Ldl<D>, D>;

/// Newton's matrix of an implicit step and its factors: the arrow `L U` when the model reports
/// the arrow structure of its mass matrix, which Newton's matrix shares, else dense `L U`.
///
/// Newton's matrix is formed densely (by the system's exact derivatives or by finite
/// differences) into [`NewtonSolver::matrix`], or built straight into the arrow storage
/// ([`StructuredElseDense::structured_mut`]) on a mesh.
pub(crate) type NewtonSolver<D> = StructuredElseDense<ArrowLu, Lu<D>, D>;

impl<D: Dim> StructuredElseDense<ArrowLu, Lu<D>, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The dense matrix to form Newton's matrix in, before [`NewtonSolver::factor_formed`].
    pub(crate) fn matrix(&mut self) -> &mut Matrix<D> {
        let dim = self.dim;
        &mut self.dense.get_or_insert_with(|| Lu::new(dim)).lu
    }

    /// Factors the matrix formed in [`NewtonSolver::matrix`], as [`Factorization::factor`]
    /// does but without a copy (the dense factors overwrite it).
    pub(crate) fn factor_formed(&mut self) -> Result<(), Singular> {
        let dim = self.dim;
        let dense = self.dense.get_or_insert_with(|| Lu::new(dim));
        let attempt = self
            .structured
            .as_mut()
            .map(|s| StructuredFactorization::<D>::factor(s, &dense.lu));
        if let Some(done) = self.settle(attempt) {
            return done;
        }
        self.dense
            .get_or_insert_with(|| Lu::new(dim))
            .factor_in_place()
    }

    /// Factors the matrix built in [`StructuredElseDense::structured_mut`]; the error says why
    /// it could not be (an entry outside the pattern, a vanishing pivot), and the caller then
    /// forms it densely.
    pub(crate) fn factor_arrow(&mut self) -> Result<(), ArrowLuError> {
        let Some(arrow) = &mut self.structured else {
            return Err(ArrowLuError::Singular {
                coordinate: 0,
                value: f64::NAN,
            });
        };
        let result = arrow.norm().and_then(|norm| arrow.factor(norm));
        self.structured_used = result.is_ok();
        self.refusal = result.err();
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::arrow::tests::{arrow_spd, random};
    use nalgebra::{DVector, Dyn};

    #[test]
    fn a_mass_matrix_outside_the_pattern_is_solved_densely_not_truncated() {
        let shape = ArrowShape::hermite(18, 0, 8);
        let mut seed = 11u64;
        let mut m = arrow_spd(&shape, &mut seed);
        let b = DVector::from_fn(18, |_, _| random(&mut seed));
        let mut solver = MassSolver::new(Dyn(18), Some(&shape));
        assert_eq!(solver.factor(&m), Ok(()));
        assert!(!solver.fell_back_to_dense());
        let mut x = b.clone();
        solver.solve_in_place(&mut x);
        assert!((&m * &x - &b).amax() < 1e-10);
        // A spring between the first and the last node couples entries far outside the band.
        m[(14, 0)] += 0.3;
        m[(0, 14)] += 0.3;
        assert_eq!(solver.factor(&m), Ok(()));
        assert!(solver.fell_back_to_dense());
        assert_eq!(
            solver.refusal(),
            Some(&OutsidePattern {
                row: 14,
                column: 0,
                value: m[(14, 0)]
            })
        );
        let mut x = b.clone();
        solver.solve_in_place(&mut x);
        assert!((&m * &x - &b).amax() < 1e-10, "the coupling is kept");
    }

    #[test]
    fn a_mass_matrix_in_the_pattern_that_is_not_positive_definite_fails_without_the_dense_work() {
        let shape = ArrowShape::hermite(18, 1, 8);
        let mut seed = 5u64;
        let mut m = arrow_spd(&shape, &mut seed);
        m[(0, 0)] = -2.0;
        let mut solver = MassSolver::new(Dyn(18), Some(&shape));
        let err = solver.factor(&m).unwrap_err();
        // Coordinate 0 is the border's first, eliminated after the band.
        assert_eq!(err.pivot, 0);
        assert!(err.value < 0.0);
        assert!(solver.last_was_structured() && !solver.fell_back_to_dense());
        // The dense factorisation agrees that it is not positive definite.
        let mut dense = Ldl::new(Dyn(18));
        assert!(Factorization::factor(&mut dense, &m).is_err());
    }
}
