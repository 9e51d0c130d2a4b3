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

use crate::linalg::{ArrowLu, ArrowShape};
use crate::linalg::{ComplexLu, Singular};
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix, Vector};

/// The complex Newton matrix's factors, sized once.
#[derive(Clone, Debug)]
pub(super) struct ComplexSolver<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The dense factors, made on first use (a mesh model's complex matrix is factored in the
    /// arrow pattern).
    dense: Option<ComplexLu<D>>,
    dim: D,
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
            dense: None,
            dim,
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

    /// The turned coefficients of `M`, `K` and `C` for `mu`: `e^(-i arg mu)`,
    /// `|mu|^2 e^(i arg mu)` and `-|mu|` (the phase kept for the right-hand side).
    fn coefficients(&mut self, mu: (f64, f64)) -> [(f64, f64); 3] {
        let modulus = mu.0.hypot(mu.1);
        self.phase = if modulus > 0.0 {
            (mu.0 / modulus, -mu.1 / modulus)
        } else {
            (1.0, 0.0)
        };
        let (pr, pi) = self.phase;
        let m2 = modulus * modulus;
        [(pr, pi), (m2 * pr, -m2 * pi), (-modulus, 0.0)]
    }

    /// Forms `M + mu^2 K - mu C` for `mu = (re, im)` from dense blocks, turned by the phase of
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
        let [cm, ck, cc] = self.coefficients(mu);
        let entry = |i: usize, j: usize| {
            let (m, k, c) = (mass[(i, j)], stiffness[(i, j)], damping[(i, j)]);
            (
                cm.0 * m + ck.0 * k + cc.0 * c,
                cm.1 * m + ck.1 * k + cc.1 * c,
            )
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
        let dense = self.dense.get_or_insert_with(|| ComplexLu::new(self.dim));
        let n = mass.nrows();
        for j in 0..n {
            for i in 0..n {
                let (a, b) = entry(i, j);
                dense.re[(i, j)] = a;
                dense.im[(i, j)] = b;
            }
        }
        dense.factor()
    }

    /// The same from blocks in the arrow pattern, entry by entry into the real form's pattern
    /// (O(N)); densely, built from the same entries, when the pattern's elimination refuses it.
    pub(super) fn factor_arrow(
        &mut self,
        mass: &ArrowLu,
        stiffness: &ArrowLu,
        damping: &ArrowLu,
        mu: (f64, f64),
    ) -> Result<(), Singular> {
        let coefficients = self.coefficients(mu);
        let blocks = [mass, stiffness, damping];
        if let Some(arrow) = &mut self.arrow {
            arrow.clear();
            for (block, (cr, ci)) in blocks.iter().zip(coefficients) {
                block.for_each_entry(|i, j, v| {
                    let (a, b) = (cr * v, ci * v);
                    arrow.add(2 * i, 2 * j, a);
                    arrow.add(2 * i + 1, 2 * j + 1, a);
                    arrow.add(2 * i, 2 * j + 1, -b);
                    arrow.add(2 * i + 1, 2 * j, b);
                });
            }
            if let Ok(()) = arrow.norm().and_then(|n| arrow.factor(n)) {
                self.structured = true;
                return Ok(());
            }
        }
        self.structured = false;
        let dense = self.dense.get_or_insert_with(|| ComplexLu::new(self.dim));
        dense.re.fill(0.0);
        dense.im.fill(0.0);
        for (block, (cr, ci)) in blocks.iter().zip(coefficients) {
            block.for_each_entry(|i, j, v| {
                dense.re[(i, j)] += cr * v;
                dense.im[(i, j)] += ci * v;
            });
        }
        dense.factor()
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
            _ => {
                if let Some(dense) = &self.dense {
                    dense.solve_in_place(b, c);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Dyn;
    use nalgebra::{DMatrix, DVector};

    /// A random positive semidefinite arrow matrix of `elements` beam elements (two field
    /// coordinates per node, the first node clamped) and two border coordinates.
    fn arrow_psd(elements: usize, seed: &mut u64) -> DMatrix<f64> {
        let n = 2 * elements + 2;
        let mut m = DMatrix::zeros(n, n);
        for e in 0..elements {
            let mut dofs: Vec<usize> = (2 * e.saturating_sub(1)..2 * e + 2).collect();
            dofs.extend([n - 2, n - 1]);
            let k = dofs.len();
            let a = DMatrix::from_fn(k, k, |_, _| {
                *seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            });
            let p = &a * a.transpose();
            for (i, &di) in dofs.iter().enumerate() {
                for (j, &dj) in dofs.iter().enumerate() {
                    m[(di, dj)] += p[(i, j)];
                }
            }
        }
        m
    }

    #[test]
    fn the_arrow_factors_of_the_turned_real_form_solve_the_complex_matrix() {
        // M + mu^2 K - mu C with Radau's complex eigenvalue at steps from quasi-static to far
        // beyond the stiffest mode: the 2 x 2 block arrow solve agrees with the dense complex
        // L U and with the residual computed in complex arithmetic.
        let elements = 6;
        let n = 2 * elements + 2;
        let shape = ArrowShape::hermite(n, 0, elements);
        let mut seed = 7;
        let mass = arrow_psd(elements, &mut seed) + DMatrix::identity(n, n);
        let stiffness = arrow_psd(elements, &mut seed) * 1e4;
        let damping = -arrow_psd(elements, &mut seed) * 0.1;
        let (lr, li) = super::super::tableau::Tableau::new().l_complex;
        let b0 = DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin());
        let c0 = DVector::from_fn(n, |i, _| (i as f64 * 0.3).cos());
        for h in [1e-4, 1e-2, 1.0] {
            let mu = (h * lr, h * li);
            let mut arrow = ComplexSolver::<Dyn>::new(Dyn(n), Some(&shape));
            let mut dense = ComplexSolver::<Dyn>::new(Dyn(n), None);
            arrow.factor(&mass, &stiffness, &damping, mu).unwrap();
            dense.factor(&mass, &stiffness, &damping, mu).unwrap();
            assert!(arrow.last_was_structured() && !dense.last_was_structured());
            let (mut xa, mut ya) = (b0.clone(), c0.clone());
            let (mut xd, mut yd) = (b0.clone(), c0.clone());
            arrow.solve_in_place(&mut xa, &mut ya);
            dense.solve_in_place(&mut xd, &mut yd);
            // (A + i B)(x + i y) = b + i c with A = M + Re(mu^2) K - Re(mu) C, B its imaginary.
            let (m2r, m2i) = (mu.0 * mu.0 - mu.1 * mu.1, 2.0 * mu.0 * mu.1);
            let a = &mass + &stiffness * m2r - &damping * mu.0;
            let b = &stiffness * m2i - &damping * mu.1;
            let rr = &a * &xa - &b * &ya - &b0;
            let ri = &a * &ya + &b * &xa - &c0;
            let scale = a.amax().max(b.amax()) * xa.amax().max(ya.amax());
            assert!(
                rr.amax().max(ri.amax()) < 1e-12 * scale,
                "h {h}: residual {:e}, {:e}",
                rr.amax(),
                ri.amax()
            );
            let diff = (&xa - &xd).amax().max((&ya - &yd).amax());
            assert!(diff < 1e-10 * xd.amax().max(yd.amax()), "h {h}: {diff:e}");
        }
    }
}
