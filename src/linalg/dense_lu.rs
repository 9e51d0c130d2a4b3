//! Dense `L U` with partial pivoting, real ([`Lu`]) and complex ([`ComplexLu`]), in place in
//! storage sized once: the factorisations of Newton's matrices (HHT-alpha's real one, Radau
//! IIA's complex one) when no structure applies or the structure refuses the matrix.

use super::{Allocator, DefaultAllocator, Dim, Factorization, Matrix, Vector};

/// A pivot that vanished to working precision in a dense factorisation with partial
/// pivoting: the matrix (Newton's, in the integrators) is singular.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("pivot of coordinate {coordinate} is {value}: singular to working precision")]
pub struct Singular {
    /// The column (coordinate index) whose pivot vanished.
    pub coordinate: usize,
    /// The pivot.
    pub value: f64,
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

    /// Factors the matrix held in `lu` (formed there, so nothing is copied); [`Singular`] when
    /// a pivot vanishes (singular to working precision).
    pub(crate) fn factor_in_place(&mut self) -> Result<(), Singular> {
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

impl<D: Dim> Factorization<D> for Lu<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    type Error = Singular;

    fn with_dimension(dim: D) -> Self {
        Lu::new(dim)
    }

    fn factor(&mut self, m: &Matrix<D>) -> Result<(), Singular> {
        super::copy_matrix(&mut self.lu, m);
        self.factor_in_place()
    }

    fn solve_in_place(&mut self, b: &mut Vector<D>) {
        Lu::solve_in_place(self, b);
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
