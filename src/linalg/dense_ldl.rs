//! The dense square-root-free Cholesky factorisation `L D L^T` the runtime factors small mass
//! matrices with, in a workspace sized once.

use super::{
    Allocator, Const, DefaultAllocator, Dim, Factorization, Matrix, NotPositiveDefinite, Vector,
};

/// The square-root-free Cholesky factorisation `M = L D L^T` of a symmetric matrix (reading
/// its lower triangle), in a workspace sized once: factoring and solving allocate nothing.
///
/// No square roots on the critical path, since this runs in every stage of every step; the
/// loops run over contiguous columns (column `i` of the workspace holds row `i` of `L`), and
/// over a static size the compiler unrolls them.
#[derive(Clone, Debug)]
pub struct Ldl<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Column `i` holds row `i` of `L` (entries `0..i`).
    lt: Matrix<D>,
    /// Column `i` holds row `i` of `L D` (entries `0..i`).
    ldt: Matrix<D>,
    inv_d: Vector<D>,
}

impl<D: Dim> Ldl<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// A workspace for matrices of dimension `dim`.
    pub fn new(dim: D) -> Self {
        Ldl {
            lt: Matrix::zeros_generic(dim, dim),
            ldt: Matrix::zeros_generic(dim, dim),
            inv_d: Vector::zeros_generic(dim, Const::<1>),
        }
    }

    /// Factors `m`; the first pivot of `D` that is not positive (or not finite) when there is
    /// one, which is exactly when `m` is not positive definite.
    pub fn factor(&mut self, m: &Matrix<D>) -> Result<(), NotPositiveDefinite> {
        let n = m.nrows();
        let a = m.as_slice();
        let lt = self.lt.as_mut_slice();
        let ldt = self.ldt.as_mut_slice();
        let inv_d = self.inv_d.as_mut_slice();
        for j in 0..n {
            let mut d = a[j * n + j];
            for k in 0..j {
                d -= lt[j * n + k] * ldt[j * n + k];
            }
            // `d > 0` is false for NaN too.
            if !(d > 0.0 && d.is_finite()) {
                return Err(NotPositiveDefinite { pivot: j, value: d });
            }
            let inv = 1.0 / d;
            inv_d[j] = inv;
            for i in j + 1..n {
                // Lower triangle, column j: entry (i, j).
                let mut v = a[j * n + i];
                let (row_i, row_j) = (i * n, j * n);
                for k in 0..j {
                    v -= lt[row_i + k] * ldt[row_j + k];
                }
                ldt[row_i + j] = v;
                lt[row_i + j] = v * inv;
            }
        }
        Ok(())
    }

    /// Solves `M x = b` in place (`b` becomes `x`) with the factors of the last successful
    /// [`Ldl::factor`].
    pub fn solve_in_place(&self, b: &mut Vector<D>) {
        let n = b.len();
        let lt = self.lt.as_slice();
        let inv_d = self.inv_d.as_slice();
        let x = b.as_mut_slice();
        for i in 0..n {
            let mut v = x[i];
            for k in 0..i {
                v -= lt[i * n + k] * x[k];
            }
            x[i] = v;
        }
        for i in (0..n).rev() {
            let mut v = x[i] * inv_d[i];
            for k in i + 1..n {
                v -= lt[k * n + i] * x[k];
            }
            x[i] = v;
        }
    }
}

/// Solves `M x = b` for symmetric positive definite `M` by `L D L^T` (reading the lower
/// triangle); `None` when `M` is not positive definite. A convenience that builds its own
/// workspace (on the heap for `Dyn`); the integrators use [`Ldl`] directly.
pub fn cholesky_solve<D: Dim>(m: &Matrix<D>, b: &Vector<D>) -> Option<Vector<D>>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let (dim, _) = m.shape_generic();
    let mut ldl = Ldl::new(dim);
    ldl.factor(m).ok()?;
    let mut x = b.clone();
    ldl.solve_in_place(&mut x);
    Some(x)
}

impl<D: Dim> Factorization<D> for Ldl<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    type Error = NotPositiveDefinite;

    fn with_dimension(dim: D) -> Self {
        Ldl::new(dim)
    }

    fn factor(&mut self, m: &Matrix<D>) -> Result<(), NotPositiveDefinite> {
        Ldl::factor(self, m)
    }

    fn solve_in_place(&mut self, b: &mut Vector<D>) {
        Ldl::solve_in_place(self, b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Cholesky, Matrix4, Vector4};

    #[test]
    fn cholesky_solve_agrees_with_nalgebra_and_rejects_indefinite_matrices() {
        // Deterministic pseudo-random SPD matrices A^T A + 0.1 I.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..50 {
            let a = Matrix4::from_fn(|_, _| next());
            let m = a.transpose() * a + Matrix4::identity() * 0.1;
            let b = Vector4::from_fn(|_, _| next());
            let x = cholesky_solve(&m, &b).unwrap();
            let y = Cholesky::new(m).unwrap().solve(&b);
            assert!((x - y).amax() < 1e-12 * (1.0 + y.amax()), "{x} vs {y}");
            assert!((m * x - b).amax() < 1e-12);
        }
        let indefinite = Matrix4::from_diagonal(&Vector4::new(1.0, 2.0, -1e-9, 3.0));
        assert!(cholesky_solve(&indefinite, &Vector4::zeros()).is_none());
        assert!(cholesky_solve(&Matrix4::zeros(), &Vector4::zeros()).is_none());
        let nan = Matrix4::from_diagonal(&Vector4::new(1.0, f64::NAN, 1.0, 1.0));
        assert!(cholesky_solve(&nan, &Vector4::zeros()).is_none());
    }

    #[test]
    fn the_failing_pivot_is_reported_with_its_value() {
        // diag(1, 2, -1e-9, 3): the third pivot is the diagonal entry itself.
        let mut ldl = Ldl::new(Const::<4>);
        let indefinite = Matrix4::from_diagonal(&Vector4::new(1.0, 2.0, -1e-9, 3.0));
        assert_eq!(
            ldl.factor(&indefinite),
            Err(NotPositiveDefinite {
                pivot: 2,
                value: -1e-9
            })
        );
        // [[1, 2], [2, 1]] (in the leading block): the second pivot is 1 - 2 * 2 / 1 = -3.
        let mut m = Matrix4::identity();
        m[(0, 1)] = 2.0;
        m[(1, 0)] = 2.0;
        assert_eq!(
            ldl.factor(&m),
            Err(NotPositiveDefinite {
                pivot: 1,
                value: -3.0
            })
        );
        assert_eq!(ldl.factor(&Matrix4::identity()), Ok(()));
    }
}
