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

use crate::linalg::{ArrowLu, ArrowLuError, ArrowShape};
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
    /// The dense factors, made on first use (a mesh model's Newton matrix is built in arrow
    /// storage and never needs them).
    dense: Option<Lu<D>>,
    dim: D,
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
            dense: None,
            dim,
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
        let dim = self.dim;
        &mut self.dense.get_or_insert_with(|| Lu::new(dim)).lu
    }

    /// The arrow storage to build Newton's matrix in directly (entry by entry,
    /// [`ArrowLu::add`]), before [`NewtonSolver::factor_arrow`]; `None` without a structure.
    pub(crate) fn arrow(&mut self) -> Option<&mut ArrowLu> {
        self.arrow.as_mut()
    }

    /// Factors the matrix built in [`NewtonSolver::arrow`]; the error says why it could not
    /// be (an entry outside the pattern, a vanishing pivot), and the caller then forms it
    /// densely.
    pub(crate) fn factor_arrow(&mut self) -> Result<(), ArrowLuError> {
        let Some(arrow) = &mut self.arrow else {
            return Err(ArrowLuError::Singular {
                coordinate: 0,
                value: f64::NAN,
            });
        };
        let result = arrow.norm().and_then(|norm| arrow.factor(norm));
        self.structured = result.is_ok();
        self.refused = result.err();
        result
    }

    /// Factors the matrix formed in [`NewtonSolver::matrix`]: in the arrow pattern when there
    /// is one and it takes the matrix, else densely with partial pivoting (which overwrites
    /// the matrix); [`Singular`] when the dense factorisation finds it singular.
    pub(crate) fn factor(&mut self) -> Result<(), Singular> {
        let dim = self.dim;
        let dense = self.dense.get_or_insert_with(|| Lu::new(dim));
        if let Some(arrow) = &mut self.arrow {
            let m = &dense.lu;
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
        dense.factor()
    }

    /// Solves `A x = b` in place with the last successful factors.
    pub(crate) fn solve_in_place(&mut self, x: &mut Vector<D>) {
        match (&mut self.arrow, &self.dense) {
            (Some(arrow), _) if self.structured => arrow.solve_in_place(x.as_mut_slice()),
            (_, Some(dense)) => dense.solve_in_place(x),
            _ => {}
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

/// `L U` with partial pivoting of a complex matrix held as its real and imaginary parts, in
/// place in storage sized once: the complex Newton matrix of the Radau IIA step.
#[derive(Clone, Debug)]
pub(crate) struct ComplexLu<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The matrix to factor, then its factors: real part.
    pub(crate) re: Matrix<D>,
    /// Imaginary part.
    pub(crate) im: Matrix<D>,
    perm: Vec<usize>,
}

impl<D: Dim> ComplexLu<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    pub(crate) fn new(dim: D) -> Self {
        ComplexLu {
            re: Matrix::zeros_generic(dim, dim),
            im: Matrix::zeros_generic(dim, dim),
            perm: vec![0; dim.value()],
        }
    }

    /// Factors the matrix held in `re`, `im`; [`Singular`] when a pivot vanishes.
    pub(crate) fn factor(&mut self) -> Result<(), Singular> {
        let n = self.re.nrows();
        let (re, im) = (self.re.as_mut_slice(), self.im.as_mut_slice());
        let norm = re
            .iter()
            .zip(im.iter())
            .fold(0.0f64, |m, (a, b)| m.max(a.hypot(*b)));
        // Column-major: entry (i, j) at `j * n + i`.
        for k in 0..n {
            let mut p = k;
            let mut best = 0.0;
            for i in k..n {
                let v = re[k * n + i].abs() + im[k * n + i].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            let (pr, pi) = (re[k * n + p], im[k * n + p]);
            let modulus = pr.hypot(pi);
            if modulus <= norm * f64::EPSILON * n as f64 || !modulus.is_finite() {
                return Err(Singular {
                    coordinate: k,
                    value: modulus,
                });
            }
            self.perm[k] = p;
            if p != k {
                for j in 0..n {
                    re.swap(j * n + k, j * n + p);
                    im.swap(j * n + k, j * n + p);
                }
            }
            // 1 / pivot.
            let d = pr * pr + pi * pi;
            let (ir, ii) = (pr / d, -pi / d);
            for i in k + 1..n {
                let (ar, ai) = (re[k * n + i], im[k * n + i]);
                let (lr, li) = (ar * ir - ai * ii, ar * ii + ai * ir);
                re[k * n + i] = lr;
                im[k * n + i] = li;
            }
            for j in k + 1..n {
                let (ur, ui) = (re[j * n + k], im[j * n + k]);
                if ur == 0.0 && ui == 0.0 {
                    continue;
                }
                for i in k + 1..n {
                    let (lr, li) = (re[k * n + i], im[k * n + i]);
                    re[j * n + i] -= lr * ur - li * ui;
                    im[j * n + i] -= lr * ui + li * ur;
                }
            }
        }
        Ok(())
    }

    /// Solves `A (x + i y) = b + i c` in place (`x` in `b`, `y` in `c`).
    pub(crate) fn solve_in_place(&self, b: &mut Vector<D>, c: &mut Vector<D>) {
        let n = b.len();
        let (re, im) = (self.re.as_slice(), self.im.as_slice());
        for k in 0..n {
            b.swap_rows(k, self.perm[k]);
            c.swap_rows(k, self.perm[k]);
        }
        for j in 0..n {
            let (xr, xi) = (b[j], c[j]);
            if xr == 0.0 && xi == 0.0 {
                continue;
            }
            for i in j + 1..n {
                let (lr, li) = (re[j * n + i], im[j * n + i]);
                b[i] -= lr * xr - li * xi;
                c[i] -= lr * xi + li * xr;
            }
        }
        for j in (0..n).rev() {
            let (ur, ui) = (re[j * n + j], im[j * n + j]);
            let d = ur * ur + ui * ui;
            let (xr, xi) = (b[j], c[j]);
            let (yr, yi) = ((xr * ur + xi * ui) / d, (xi * ur - xr * ui) / d);
            b[j] = yr;
            c[j] = yi;
            for i in 0..j {
                let (ar, ai) = (re[j * n + i], im[j * n + i]);
                b[i] -= ar * yr - ai * yi;
                c[i] -= ar * yi + ai * yr;
            }
        }
    }
}
