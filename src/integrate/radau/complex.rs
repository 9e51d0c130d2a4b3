//! The complex Newton matrix `M + mu^2 K_t - mu C` of the step, factored in the arrow pattern of
//! the mass matrix as a real matrix of 2 x 2 blocks, or densely in complex arithmetic.
//!
//! A complex entry `a + i b` acts on `(x, y)` as the real block `[[a, -b], [b, a]]`; with the
//! real and imaginary parts of each coordinate side by side, the matrix keeps the arrow pattern
//! of `M` with twice the dimension and a half-bandwidth of `2 bw + 1`, so the real arrow `L U`
//! factors it in O(N) ([`ArrowLu`]). That factorisation takes no row exchanges, which is safe
//! when the symmetric part of the real form is positive definite: it is `diag(Re Z, Re Z)` for
//! `Z` complex symmetric, so the matrix is first turned by the phase of `mu`,
//! `e^(-i arg mu) (M + mu^2 K_t - mu C) = e^(-i arg mu) M + |mu|^2 e^(i arg mu) K_t - |mu| C`,
//! whose real part `cos(arg mu) (M + |mu|^2 K_t) - |mu| C` is positive definite like HHT-alpha's
//! Newton matrix (`arg mu` is about -49 degrees). The right-hand side is turned alike.

use super::super::newton::{ComplexLu, Singular};
use crate::arrow::{ArrowLu, ArrowShape};
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix, Vector};

/// The complex Newton matrix's factors, sized once.
#[derive(Clone, Debug)]
pub(super) struct ComplexSolver<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    dense: ComplexLu<D>,
    /// The arrow factorisation of the real form, when the model reports its structure.
    arrow: Option<ArrowLu>,
    /// Whether the last successful factorisation was the arrow one.
    structured: bool,
    /// `e^(-i arg mu)`, by which the matrix and the right-hand side are turned.
    phase: (f64, f64),
    /// The right-hand side in the real form's order.
    work: Vec<f64>,
}

/// The real form's shape: each coordinate's real and imaginary parts side by side.
fn doubled(shape: &ArrowShape) -> ArrowShape {
    ArrowShape {
        dimension: 2 * shape.dimension,
        band_start: 2 * shape.band_start,
        band_len: 2 * shape.band_len,
        bandwidth: 2 * shape.bandwidth + 1,
    }
}

impl<D: Dim> ComplexSolver<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// A workspace for dimension `dim`, structured when `shape` fits it (the only allocation).
    pub(super) fn new(dim: D, shape: Option<&ArrowShape>) -> Self {
        ComplexSolver {
            dense: ComplexLu::new(dim),
            arrow: shape
                .filter(|s| s.dimension == dim.value() && s.is_valid())
                .map(|s| ArrowLu::new(&doubled(s))),
            structured: false,
            phase: (1.0, 0.0),
            work: vec![0.0; 2 * dim.value()],
        }
    }

    /// Whether the last successful factorisation was the arrow one.
    pub(super) fn last_was_structured(&self) -> bool {
        self.structured
    }

    /// Forms `M + mu^2 K - mu C` for `mu = (re, im)` from the blocks, turned by the phase of
    /// `mu`, and factors it: in the arrow pattern when there is one and it takes the matrix,
    /// else densely with partial pivoting; [`Singular`] when the dense factorisation finds it
    /// singular.
    pub(super) fn factor(
        &mut self,
        mass: &Matrix<D>,
        stiffness: &Matrix<D>,
        damping: &Matrix<D>,
        mu: (f64, f64),
    ) -> Result<(), Singular> {
        let modulus = mu.0.hypot(mu.1);
        self.phase = if modulus > 0.0 {
            (mu.0 / modulus, -mu.1 / modulus)
        } else {
            (1.0, 0.0)
        };
        let (pr, pi) = self.phase;
        // The turned coefficients of M, K and C: e^(-i arg mu), |mu|^2 e^(i arg mu), -|mu|.
        let cm = (pr, pi);
        let ck = (modulus * modulus * pr, -modulus * modulus * pi);
        let cc = -modulus;
        let entry = |i: usize, j: usize| {
            let (m, k, c) = (mass[(i, j)], stiffness[(i, j)], damping[(i, j)]);
            (cm.0 * m + ck.0 * k + cc * c, cm.1 * m + ck.1 * k)
        };
        if let Some(arrow) = &mut self.arrow {
            let real_form = |r: usize, s: usize| {
                let (a, b) = entry(r / 2, s / 2);
                match (r % 2, s % 2) {
                    (0, 0) | (1, 1) => a,
                    (0, _) => -b,
                    _ => b,
                }
            };
            if let Ok(()) = arrow.load(real_form).and_then(|n| arrow.factor(n)) {
                self.structured = true;
                return Ok(());
            }
        }
        self.structured = false;
        let n = mass.nrows();
        for j in 0..n {
            for i in 0..n {
                let (a, b) = entry(i, j);
                self.dense.re[(i, j)] = a;
                self.dense.im[(i, j)] = b;
            }
        }
        self.dense.factor()
    }

    /// Solves `(M + mu^2 K - mu C) (x + i y) = b + i c` in place (`x` in `b`, `y` in `c`) with
    /// the last successful factors.
    pub(super) fn solve_in_place(&mut self, b: &mut Vector<D>, c: &mut Vector<D>) {
        let (pr, pi) = self.phase;
        for k in 0..b.len() {
            let (x, y) = (b[k], c[k]);
            b[k] = pr * x - pi * y;
            c[k] = pr * y + pi * x;
        }
        match &mut self.arrow {
            Some(arrow) if self.structured => {
                for k in 0..b.len() {
                    self.work[2 * k] = b[k];
                    self.work[2 * k + 1] = c[k];
                }
                arrow.solve_in_place(&mut self.work);
                for k in 0..b.len() {
                    b[k] = self.work[2 * k];
                    c[k] = self.work[2 * k + 1];
                }
            }
            _ => self.dense.solve_in_place(b, c),
        }
    }
}
