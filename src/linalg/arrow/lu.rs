//! `L U` of a general (not necessarily symmetric) arrow matrix in O(N): Newton's matrix of an
//! implicit step on a mesh model.
//!
//! Newton's matrix `M + c_q ((dM/dq) x - dr/dq + K) - c_v dr/dq'` has the pattern of `M`
//! (every term is a sum of element terms over one element's field coordinates and the border)
//! but is not symmetric: the Coriolis and centrifugal terms of `r` and `(dM/dq) x` are not. With
//! the band first and the border last,
//!
//! ```text
//!     [ B   C ]   [ L_B   0   ] [ U_B   L_B^-1 C ]
//!     [ R   E ] = [ R U_B^-1  I ] [ 0     S        ],   S = E - R B^-1 C,
//! ```
//!
//! Gaussian elimination over the band's pivots fills in nothing outside the pattern: `L_B`
//! and `U_B` keep the band's half-bandwidth, the border rows and columns stay rows and
//! columns, and the Schur complement `S` (border by border) is factored densely with partial
//! pivoting. The band is eliminated without pivoting (a row exchange would widen it): Newton's
//! matrix is `M` plus terms of order `h`, and `M` is positive definite, so its pivots are
//! those of a positive definite matrix slightly perturbed. A pivot below working precision
//! (relative to its own diagonal entry as loaded; the Schur complement's to the border's) is reported as [`ArrowLuError::Singular`]; the
//! caller then factors densely with pivoting. Storage is sized once; loading, factoring and
//! solving allocate nothing.

use super::ArrowShape;

/// Why an arrow `L U` could not be formed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum ArrowLuError {
    /// The matrix has a nonzero entry outside the arrow pattern: a term that couples field
    /// coordinates of elements that are not neighbours, usually an input law reading a field
    /// coordinate, or a term outside the elements that touches the field.
    #[error("entry ({row}, {column}) = {value} lies outside the arrow pattern")]
    Outside {
        /// Its row (model index).
        row: usize,
        /// Its column (model index).
        column: usize,
        /// Its value.
        value: f64,
    },
    /// A pivot vanished to working precision (or is not finite): the matrix is singular, or
    /// it needs the row exchanges the band's elimination does not make.
    #[error("pivot of coordinate {coordinate} is {value}: singular to working precision")]
    Singular {
        /// The coordinate (model index) whose pivot failed.
        coordinate: usize,
        /// The pivot.
        value: f64,
    },
}

/// The scale a band pivot is measured against: its diagonal entry as loaded, or the matrix's
/// norm where that is zero.
fn diagonal_scale(diagonal: f64, norm: f64) -> f64 {
    match diagonal.abs() {
        d if d > 0.0 => d,
        _ => norm,
    }
}

/// A general arrow matrix and its `L U` factors, in place in storage sized once.
#[derive(Clone, Debug)]
pub struct ArrowLu {
    shape: ArrowShape,
    /// Model index of each border position.
    border: Vec<usize>,
    /// `band[i * (2 bw + 1) + bw + j - i] = B[i][j]` for `|i - j| <= bw`; after factoring, `L`
    /// (strictly below the diagonal) and `U`.
    band: Vec<f64>,
    /// `rows[r * nb + j] = R[r][j]`, the border's rows against the band; after factoring,
    /// `R U_B^-1`.
    rows: Vec<f64>,
    /// `cols[r * nb + i] = C[i][r]`, the border's columns against the band (stored by border
    /// coordinate); after factoring, `L_B^-1 C`.
    cols: Vec<f64>,
    /// `corner[r * nr + c] = E[r][c]`; after factoring, the Schur complement's `L U`.
    corner: Vec<f64>,
    /// The corner's row exchanges: at step `k`, row `k` was swapped with `perm[k]`.
    perm: Vec<usize>,
    /// The right-hand side in arrow order.
    work: Vec<f64>,
    /// The border position of each model coordinate (unused for the band's).
    position: Vec<usize>,
    /// The first entry [`ArrowLu::add`] met outside the pattern since the last clear.
    outside: Option<ArrowLuError>,
}

impl ArrowLu {
    /// A workspace for matrices of `shape`; the only allocation.
    pub fn new(shape: &ArrowShape) -> ArrowLu {
        let border = shape.border();
        let (nb, nr, bw) = (shape.band_len, border.len(), shape.bandwidth);
        ArrowLu {
            shape: shape.clone(),
            band: vec![0.0; nb * (2 * bw + 1)],
            rows: vec![0.0; nr * nb],
            cols: vec![0.0; nr * nb],
            corner: vec![0.0; nr * nr],
            perm: vec![0; nr],
            work: vec![0.0; shape.dimension],
            position: {
                let mut position = vec![0; shape.dimension];
                for (r, &g) in border.iter().enumerate() {
                    position[g] = r;
                }
                position
            },
            outside: None,
            border,
        }
    }

    /// The shape.
    pub fn shape(&self) -> &ArrowShape {
        &self.shape
    }

    /// Sets every entry to zero, before a matrix is added entry by entry
    /// ([`ArrowLu::add`]).
    pub fn clear(&mut self) {
        for part in [
            &mut self.band,
            &mut self.rows,
            &mut self.cols,
            &mut self.corner,
        ] {
            part.fill(0.0);
        }
        self.outside = None;
    }

    /// Adds `v` to entry `(i, j)` (model indices) of the matrix being built (not symmetric:
    /// `(j, i)` is another entry). A nonzero of the field block outside the band is dropped
    /// and reported by [`ArrowLu::norm`], the first one kept.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        let band = |k: usize| (start..start + nb).contains(&k).then(|| k - start);
        match (band(i), band(j)) {
            (Some(a), Some(b)) => {
                if a.abs_diff(b) <= bw {
                    self.band[a * (2 * bw + 1) + bw + b - a] += v;
                } else if v != 0.0 && self.outside.is_none() {
                    self.outside = Some(ArrowLuError::Outside {
                        row: i,
                        column: j,
                        value: v,
                    });
                }
            }
            (None, Some(b)) => {
                let r = self.position[i];
                self.rows[r * nb + b] += v;
            }
            (Some(a), None) => {
                let r = self.position[j];
                self.cols[r * nb + a] += v;
            }
            (None, None) => {
                let nr = self.border.len();
                let (r, c) = (self.position[i], self.position[j]);
                self.corner[r * nr + c] += v;
            }
        }
    }

    /// The largest magnitude of the matrix built by [`ArrowLu::add`], what
    /// [`ArrowLu::factor`] takes; the first entry added outside the pattern, if any.
    pub fn norm(&self) -> Result<f64, ArrowLuError> {
        if let Some(e) = self.outside {
            return Err(e);
        }
        Ok([&self.band, &self.rows, &self.cols, &self.corner]
            .into_iter()
            .flat_map(|p| p.iter())
            .fold(0.0f64, |m, v| m.max(v.abs())))
    }

    /// Loads the pattern from a matrix given entry by entry (model indices) and checks that
    /// every entry of the field block outside the band is zero; the first that is not is
    /// [`ArrowLuError::Outside`]. Reads every entry of the field block once (the caller holds
    /// the matrix densely anyway), and returns the largest magnitude loaded.
    pub fn load(&mut self, get: impl Fn(usize, usize) -> f64) -> Result<f64, ArrowLuError> {
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        let width = 2 * bw + 1;
        let mut norm: f64 = 0.0;
        for i in 0..nb {
            for j in 0..nb {
                let v = get(start + i, start + j);
                if i.abs_diff(j) <= bw {
                    self.band[i * width + bw + j - i] = v;
                    norm = norm.max(v.abs());
                } else if v != 0.0 {
                    return Err(ArrowLuError::Outside {
                        row: start + i,
                        column: start + j,
                        value: v,
                    });
                }
            }
        }
        let nr = self.border.len();
        for (r, &g) in self.border.iter().enumerate() {
            for b in 0..nb {
                self.rows[r * nb + b] = get(g, start + b);
                self.cols[r * nb + b] = get(start + b, g);
                norm = norm.max(self.rows[r * nb + b].abs().max(self.cols[r * nb + b].abs()));
            }
            for (c, &h) in self.border.iter().enumerate() {
                self.corner[r * nr + c] = get(g, h);
                norm = norm.max(self.corner[r * nr + c].abs());
            }
        }
        Ok(norm)
    }

    /// Factors the loaded matrix in place; a band pivot counts as zero below `n eps` times
    /// its diagonal entry as loaded (`norm`, the largest magnitude from [`ArrowLu::load`],
    /// where that entry is zero); a
    /// pivot of the Schur complement counts as zero below `n eps` times the border's largest
    /// entry. O(N) for a fixed bandwidth and border.
    pub fn factor(&mut self, norm: f64) -> Result<(), ArrowLuError> {
        let (start, nb, bw, nr) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
            self.border.len(),
        );
        let width = 2 * bw + 1;
        let units = f64::EPSILON * self.shape.dimension as f64;
        // The Schur complement's pivots are measured against the border's own entries: on a
        // fine mesh the band's stiffness dwarfs them (the hub's effective inertia with the
        // field free is about the first element's, 1e-10 of `c_q K` at 1024 elements) while
        // the elimination computes them to the rounding of the corner.
        let corner_scale = self.corner.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let border_norm = if corner_scale > 0.0 {
            corner_scale
        } else {
            norm
        };
        let singular = |coordinate: usize, value: f64, scale: f64| {
            if value.abs() <= scale * units || !value.is_finite() {
                Err(ArrowLuError::Singular { coordinate, value })
            } else {
                Ok(())
            }
        };
        let Self {
            band,
            rows,
            cols,
            corner,
            work: diagonal,
            ..
        } = self;
        // The band's diagonal as loaded (the solve's workspace is free until the solve).
        for k in 0..nb {
            diagonal[k] = band[k * width + bw];
        }
        for k in 0..nb {
            let pivot = band[k * width + bw];
            // Against the pivot's own diagonal entry as loaded, which the band's elimination
            // only reduces: a change of a coordinate's unit scales both alike, and on a fine
            // mesh a slope's row is `h^2` of a deflection's (the tip slope's pivot is `c_q EI / l`
            // against `c_q EI / h^3` for the norm), so a test against the whole matrix's norm
            // refused a regular matrix at 1024 elements once the step had shrunk.
            singular(start + k, pivot, diagonal_scale(diagonal[k], norm))?;
            let end = nb.min(k + bw + 1);
            // The band's rows below the pivot, and their entries in the border's columns.
            for i in k + 1..end {
                let l = band[i * width + bw + k - i] / pivot;
                band[i * width + bw + k - i] = l;
                for j in k + 1..end {
                    band[i * width + bw + j - i] -= l * band[k * width + bw + j - k];
                }
                for r in 0..nr {
                    cols[r * nb + i] -= l * cols[r * nb + k];
                }
            }
            // The border's rows, and the corner they update.
            for r in 0..nr {
                let l = rows[r * nb + k] / pivot;
                rows[r * nb + k] = l;
                for j in k + 1..end {
                    rows[r * nb + j] -= l * band[k * width + bw + j - k];
                }
                for c in 0..nr {
                    corner[r * nr + c] -= l * cols[c * nb + k];
                }
            }
        }
        // The Schur complement, densely with partial pivoting.
        for k in 0..nr {
            let p = (k..nr)
                .max_by(|&a, &b| {
                    corner[a * nr + k]
                        .abs()
                        .total_cmp(&corner[b * nr + k].abs())
                })
                .unwrap_or(k);
            self.perm[k] = p;
            if p != k {
                for c in 0..nr {
                    corner.swap(k * nr + c, p * nr + c);
                }
            }
            let pivot = corner[k * nr + k];
            singular(self.border[k], pivot, border_norm)?;
            for i in k + 1..nr {
                let l = corner[i * nr + k] / pivot;
                corner[i * nr + k] = l;
                for c in k + 1..nr {
                    corner[i * nr + c] -= l * corner[k * nr + c];
                }
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place (model order) with the factors of the last successful
    /// [`ArrowLu::factor`].
    #[allow(clippy::needless_range_loop)] // the index arithmetic is the band's
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        let (start, nb, bw, nr) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
            self.border.len(),
        );
        let width = 2 * bw + 1;
        let y = &mut self.work;
        y[..nb].copy_from_slice(&b[start..start + nb]);
        for (r, &g) in self.border.iter().enumerate() {
            y[nb + r] = b[g];
        }
        // L y = b: the band's unit lower factor, then the border's rows.
        for k in 0..nb {
            let yk = y[k];
            for i in k + 1..nb.min(k + bw + 1) {
                y[i] -= self.band[i * width + bw + k - i] * yk;
            }
            for r in 0..nr {
                y[nb + r] -= self.rows[r * nb + k] * yk;
            }
        }
        // S z = y on the border: the row exchanges, then its L and U.
        let (_, z) = y.split_at_mut(nb);
        for k in 0..nr {
            z.swap(k, self.perm[k]);
        }
        for i in 0..nr {
            for c in 0..i {
                z[i] -= self.corner[i * nr + c] * z[c];
            }
        }
        for i in (0..nr).rev() {
            for c in i + 1..nr {
                z[i] -= self.corner[i * nr + c] * z[c];
            }
            z[i] /= self.corner[i * nr + i];
        }
        // U x = y on the band, with the border's columns.
        for i in (0..nb).rev() {
            let mut v = y[i];
            for j in i + 1..nb.min(i + bw + 1) {
                v -= self.band[i * width + bw + j - i] * y[j];
            }
            for r in 0..nr {
                v -= self.cols[r * nb + i] * y[nb + r];
            }
            y[i] = v / self.band[i * width + bw];
        }
        b[start..start + nb].copy_from_slice(&y[..nb]);
        for (r, &g) in self.border.iter().enumerate() {
            b[g] = y[nb + r];
        }
    }
}

/// Arithmetic on matrices as built (before [`ArrowLu::factor`]), for an integrator that keeps
/// Jacobian blocks in the pattern and forms several Newton matrices from them.
impl ArrowLu {
    /// `self = a self + b other` entry by entry, for two matrices of one shape as built
    /// (`a = 0` overwrites, whatever `self` held); an entry `other` met outside the pattern is
    /// carried over.
    pub fn combine(&mut self, a: f64, other: &ArrowLu, b: f64) {
        debug_assert_eq!(self.shape, other.shape);
        for (mine, theirs) in [
            (&mut self.band, &other.band),
            (&mut self.rows, &other.rows),
            (&mut self.cols, &other.cols),
            (&mut self.corner, &other.corner),
        ] {
            for (x, y) in mine.iter_mut().zip(theirs) {
                *x = if a == 0.0 { b * y } else { a * *x + b * y };
            }
        }
        if a == 0.0 || self.outside.is_none() {
            self.outside = other.outside;
        }
    }

    /// Calls `f(i, j, v)` for every stored entry of the matrix as built (model indices), zeros
    /// of the pattern included.
    pub fn for_each_entry(&self, mut f: impl FnMut(usize, usize, f64)) {
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        let (width, nr) = (2 * bw + 1, self.border.len());
        for i in 0..nb {
            for j in i.saturating_sub(bw)..nb.min(i + bw + 1) {
                f(start + i, start + j, self.band[i * width + bw + j - i]);
            }
        }
        for (r, &g) in self.border.iter().enumerate() {
            for b in 0..nb {
                f(g, start + b, self.rows[r * nb + b]);
                f(start + b, g, self.cols[r * nb + b]);
            }
            for (c, &h) in self.border.iter().enumerate() {
                f(g, h, self.corner[r * nr + c]);
            }
        }
    }

    /// `out += A x` (model order) for the matrix as built: O(N).
    pub fn mul_add(&self, x: &[f64], out: &mut [f64]) {
        self.for_each_entry(|i, j, v| out[i] += v * x[j]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    fn random(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    /// A random nonsymmetric arrow matrix: a diagonally weighted random band and border.
    fn arrow(shape: &ArrowShape, seed: &mut u64) -> DMatrix<f64> {
        let (start, nb, bw) = (shape.band_start, shape.band_len, shape.bandwidth);
        let band = start..start + nb;
        DMatrix::from_fn(shape.dimension, shape.dimension, |i, j| {
            let inside = band.contains(&i) && band.contains(&j);
            if inside && i.abs_diff(j) > bw {
                0.0
            } else if i == j {
                4.0 + random(seed)
            } else {
                random(seed)
            }
        })
    }

    #[test]
    fn arrow_lu_agrees_with_the_dense_lu_on_random_arrow_matrices() {
        let mut seed = 11u64;
        for (elements, start, dimension) in [
            (1, 0, 2),
            (1, 0, 4),
            (2, 1, 6),
            (8, 0, 18),
            (17, 2, 36),
            (64, 0, 130),
        ] {
            let shape = ArrowShape::hermite(dimension, start, elements);
            let a = arrow(&shape, &mut seed);
            let b = DVector::from_fn(dimension, |_, _| random(&mut seed));
            let mut lu = ArrowLu::new(&shape);
            let norm = lu.load(|i, j| a[(i, j)]).unwrap();
            lu.factor(norm).unwrap();
            let mut x = b.clone();
            lu.solve_in_place(x.as_mut_slice());
            let y = a.clone().lu().solve(&b).unwrap();
            assert!(
                (&x - &y).amax() <= 1e-12 * y.amax(),
                "{elements} elements: {}",
                (&x - &y).amax()
            );
            assert!((&a * &x - &b).amax() < 1e-12);
        }
    }

    #[test]
    fn a_change_of_units_does_not_make_a_regular_matrix_singular() {
        // A fine beam's slope rows and columns are `h` of its deflection's: `D A D` with `d`
        // of 1 and 1e-8 in turn on the band is as regular as `A`, and was refused against the
        // norm of the whole matrix. (The border's pivots are still measured against the
        // border's largest entry.)
        let mut seed = 3u64;
        let shape = ArrowShape::hermite(36, 2, 17);
        let a = arrow(&shape, &mut seed);
        let d = DVector::from_fn(36, |i, _| if i >= 2 && i % 2 == 1 { 1e-8 } else { 1.0 });
        let scaled = DMatrix::from_fn(36, 36, |i, j| d[i] * a[(i, j)] * d[j]);
        let b = DVector::from_fn(36, |_, _| random(&mut seed));
        let mut lu = ArrowLu::new(&shape);
        let norm = lu.load(|i, j| scaled[(i, j)]).unwrap();
        lu.factor(norm).expect("regular");
        let mut x = b.clone();
        lu.solve_in_place(x.as_mut_slice());
        // x = D^-1 A^-1 D^-1 b.
        let y = a
            .lu()
            .solve(&b.component_div(&d))
            .unwrap()
            .component_div(&d);
        assert!((&x - &y).amax() <= 1e-9 * y.amax(), "{}", (&x - &y).amax());
    }

    #[test]
    fn an_entry_outside_the_pattern_or_a_singular_pivot_is_an_error() {
        let shape = ArrowShape::hermite(8, 0, 3);
        let mut seed = 5u64;
        let mut a = arrow(&shape, &mut seed);
        let mut lu = ArrowLu::new(&shape);
        a[(0, 5)] = 1e-3;
        assert_eq!(
            lu.load(|i, j| a[(i, j)]),
            Err(ArrowLuError::Outside {
                row: 0,
                column: 5,
                value: 1e-3
            })
        );
        a[(0, 5)] = 0.0;
        // Border entries are inside the pattern.
        a[(6, 0)] = 2.0;
        a[(0, 7)] = -2.0;
        assert!(lu.load(|i, j| a[(i, j)]).is_ok());
        // A zero pivot of the band, and a singular Schur complement.
        let mut z = a.clone();
        z.row_mut(2).fill(0.0);
        let norm = lu.load(|i, j| z[(i, j)]).unwrap();
        let e = lu.factor(norm).unwrap_err();
        assert!(
            matches!(e, ArrowLuError::Singular { coordinate: 2, .. }),
            "{e}"
        );
        let mut z = a.clone();
        let row = z.row(6).clone_owned();
        z.row_mut(7).copy_from(&row);
        let norm = lu.load(|i, j| z[(i, j)]).unwrap();
        let e = lu.factor(norm).unwrap_err();
        assert!(matches!(e, ArrowLuError::Singular { .. }), "{e}");
        let mut z = a;
        z[(1, 1)] = f64::NAN;
        let norm = lu.load(|i, j| z[(i, j)]).unwrap();
        assert!(lu.factor(norm).is_err());
    }
}
