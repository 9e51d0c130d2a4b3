//! The linear solve inside Newton's iterations of an implicit step: dense `L U` with partial
//! pivoting, or the O(N) arrow `L U` ([`ArrowLu`]) when the model reports the arrow structure
//! of its mass matrix, which Newton's matrix shares.
//!
//! Newton's matrix is formed densely (by the system's exact derivatives or by finite
//! differences) into [`NewtonSolver::matrix`]; [`NewtonSolver::factor`] then loads it into the
//! arrow pattern and factors it there. When that fails (an entry outside the pattern, say an
//! input law that reads a field coordinate, or a pivot the band's elimination without row
//! exchanges cannot take) the same matrix is factored densely, so the structure only ever
//! makes the solve faster, never different in what it accepts.

use crate::arrow::{ArrowLu, ArrowLuError, ArrowShape};
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix, Vector};

/// A pivot of Newton's matrix that vanished to working precision in the dense factorisation
/// with partial pivoting: the matrix is singular.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Singular {
    /// The column (coordinate index) whose pivot vanished.
    pub(crate) coordinate: usize,
    /// The pivot.
    pub(crate) value: f64,
}

/// Newton's matrix and its factors, sized once.
#[derive(Clone, Debug)]
pub(crate) struct NewtonSolver<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    dense: Lu<D>,
    /// The arrow factorisation, when the model reports its structure.
    arrow: Option<ArrowLu>,
    /// Whether the last successful factorisation was the arrow one.
    structured: bool,
    /// Why the arrow factorisation was last refused (kept for tests and diagnostics).
    pub(crate) refused: Option<ArrowLuError>,
}

impl<D: Dim> NewtonSolver<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// A workspace for dimension `dim`, structured when `shape` fits it (the only
    /// allocation).
    pub(crate) fn new(dim: D, shape: Option<&ArrowShape>) -> Self {
        NewtonSolver {
            dense: Lu::new(dim),
            arrow: shape
                .filter(|s| s.dimension == dim.value() && s.is_valid())
                .map(ArrowLu::new),
            structured: false,
            refused: None,
        }
    }

    /// Whether a structure is in use (the arrow factorisation is tried first).
    pub(crate) fn is_structured(&self) -> bool {
        self.arrow.is_some()
    }

    /// Whether the last successful factorisation was the arrow one.
    pub(crate) fn last_was_structured(&self) -> bool {
        self.structured
    }

    /// The dense matrix to form Newton's matrix in, before [`NewtonSolver::factor`].
    pub(crate) fn matrix(&mut self) -> &mut Matrix<D> {
        &mut self.dense.lu
    }

    /// Factors the matrix formed in [`NewtonSolver::matrix`]: in the arrow pattern when there
    /// is one and it takes the matrix, else densely with partial pivoting (which overwrites
    /// the matrix); [`Singular`] when the dense factorisation finds it singular.
    pub(crate) fn factor(&mut self) -> Result<(), Singular> {
        if let Some(arrow) = &mut self.arrow {
            let m = &self.dense.lu;
            match arrow.load(|i, j| m[(i, j)]).and_then(|n| arrow.factor(n)) {
                Ok(()) => {
                    self.structured = true;
                    self.refused = None;
                    return Ok(());
                }
                Err(e) => self.refused = Some(e),
            }
        }
        self.structured = false;
        self.dense.factor()
    }

    /// Solves `A x = b` in place with the last successful factors.
    pub(crate) fn solve_in_place(&mut self, x: &mut Vector<D>) {
        match &mut self.arrow {
            Some(arrow) if self.structured => arrow.solve_in_place(x.as_mut_slice()),
            _ => self.dense.solve_in_place(x),
        }
    }
}

/// LU factors with partial pivoting, in place in a matrix sized once.
#[derive(Clone, Debug)]
pub(crate) struct Lu<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    pub(crate) lu: Matrix<D>,
    perm: Vec<usize>,
}

impl<D: Dim> Lu<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    pub(crate) fn new(dim: D) -> Self {
        Lu {
            lu: Matrix::zeros_generic(dim, dim),
            perm: vec![0; dim.value()],
        }
    }

    /// Factors the matrix held in `lu`; [`Singular`] when a pivot vanishes (singular to
    /// working precision).
    pub(crate) fn factor(&mut self) -> Result<(), Singular> {
        let a = &mut self.lu;
        let n = a.nrows();
        let norm = a.amax();
        for k in 0..n {
            let mut p = k;
            for i in k + 1..n {
                if a[(i, k)].abs() > a[(p, k)].abs() {
                    p = i;
                }
            }
            let pivot = a[(p, k)];
            if pivot.abs() <= norm * f64::EPSILON * n as f64 || !pivot.is_finite() {
                return Err(Singular {
                    coordinate: k,
                    value: pivot,
                });
            }
            self.perm[k] = p;
            a.swap_rows(k, p);
            for i in k + 1..n {
                let l = a[(i, k)] / pivot;
                a[(i, k)] = l;
                for j in k + 1..n {
                    a[(i, j)] -= l * a[(k, j)];
                }
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place.
    pub(crate) fn solve_in_place(&self, x: &mut Vector<D>) {
        let n = x.len();
        for k in 0..n {
            x.swap_rows(k, self.perm[k]);
        }
        for i in 0..n {
            for j in 0..i {
                x[i] -= self.lu[(i, j)] * x[j];
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                x[i] -= self.lu[(i, j)] * x[j];
            }
            x[i] /= self.lu[(i, i)];
        }
    }
}
