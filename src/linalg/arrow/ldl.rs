//! The `L D L^T` of an arrow matrix in O(N): the band by rows, the border rows by a banded
//! forward solve, the corner by its Schur complement (see the parent module for the pattern).

use super::{ArrowMatrix, ArrowShape};
use crate::linalg::NotPositiveDefinite;

/// The `L D L^T` factors of an [`ArrowMatrix`] in a workspace sized once.
#[derive(Clone, Debug)]
pub struct ArrowLdl {
    pub(super) shape: ArrowShape,
    pub(super) border: Vec<usize>,
    /// `l_band[i * bw + k - 1] = L[i][i - k]`, `k = 1..=bw`.
    pub(super) l_band: Vec<f64>,
    /// The band's pivots.
    pub(super) d: Vec<f64>,
    /// Their inverses.
    pub(super) d_inverse: Vec<f64>,
    /// `ld_band[i * bw + k - 1] = L[i][i - k] d[i - k]`, what the updates below it read.
    pub(super) ld_band: Vec<f64>,
    /// `l_cross[r * nb + j] = L[nb + r][j]`.
    pub(super) l_cross: Vec<f64>,
    /// The Schur complement's factors: strictly lower part `L`, pivots on the diagonal.
    s: Vec<f64>,
    /// The right-hand side in arrow order.
    work: Vec<f64>,
}

impl ArrowLdl {
    /// A workspace for matrices of `shape`; the only allocation.
    pub fn new(shape: &ArrowShape) -> ArrowLdl {
        let border = shape.border();
        let (nb, nr, bw) = (shape.band_len, border.len(), shape.bandwidth);
        ArrowLdl {
            shape: shape.clone(),
            border,
            l_band: vec![0.0; nb * bw],
            d: vec![0.0; nb],
            d_inverse: vec![0.0; nb],
            ld_band: vec![0.0; nb * bw],
            l_cross: vec![0.0; nr * nb],
            s: vec![0.0; nr * nr],
            work: vec![0.0; shape.dimension],
        }
    }

    /// Factors `a`; the first pivot that is not positive (or not finite), with the model
    /// coordinate it eliminates, when there is one, which is exactly when `a` is not positive
    /// definite. O(N) for a fixed bandwidth and border.
    pub fn factor(&mut self, a: &ArrowMatrix) -> Result<(), NotPositiveDefinite> {
        // The Hermite band (half-bandwidth 3) with the width known to the compiler.
        let factored = match self.shape.bandwidth {
            3 => self.factor_with(a, Fixed::<3>),
            bw => self.factor_with(a, bw),
        };
        factored.map_err(|e| NotPositiveDefinite {
            pivot: self.coordinate(e.pivot),
            value: e.value,
        })
    }

    fn factor_with(
        &mut self,
        a: &ArrowMatrix,
        width: impl Width,
    ) -> Result<(), NotPositiveDefinite> {
        self.factor_band_with(a, width)?;
        self.factor_corner(a)
    }

    /// The model coordinate at position `k` of the arrow ordering (the band, then the border).
    pub(super) fn coordinate(&self, k: usize) -> usize {
        match k.checked_sub(self.shape.band_len) {
            None => self.shape.band_start + k,
            Some(r) => self.border[r],
        }
    }

    /// Factors the band and the border rows of `a` (not its corner); the first pivot of the
    /// band that is not positive (its position in the band) when there is one.
    pub(super) fn factor_band(&mut self, a: &ArrowMatrix) -> Result<(), NotPositiveDefinite> {
        match self.shape.bandwidth {
            3 => self.factor_band_with(a, Fixed::<3>),
            bw => self.factor_band_with(a, bw),
        }
    }

    fn factor_band_with(
        &mut self,
        a: &ArrowMatrix,
        width: impl Width,
    ) -> Result<(), NotPositiveDefinite> {
        let (nb, nr) = (self.shape.band_len, self.border.len());
        let bw = width.get();
        // The band: B = L D L^T. Row `j` of `L D` is kept beside `L` (`ld_band`), so each
        // update is one product, and each pivot is inverted once instead of divided by for
        // every entry below it. Away from the ends of the band every row has `bw` entries to
        // each side: those rows run with fixed trip counts (unrolled for a fixed width).
        // Rows in order: the first `bw`, the inner ones, the last `bw`.
        let (head, tail) = (bw.min(nb), nb.saturating_sub(bw).max(bw.min(nb)));
        for j in 0..head {
            self.band_row::<false>(a, j, bw)?;
        }
        for j in head..tail {
            self.band_row::<true>(a, j, bw)?;
        }
        for j in tail..nb {
            self.band_row::<false>(a, j, bw)?;
        }
        // The border rows: L_C = C L_B^-T D^-1, a banded forward solve per row, the rows side
        // by side so that their recurrences overlap.
        for j in 0..nb {
            let lo = j.saturating_sub(bw);
            for r in 0..nr {
                let row = r * nb;
                let mut v = a.cross[row + j];
                for k in lo..j {
                    v -= self.l_cross[row + k] * self.ld_band[j * bw + (j - k) - 1];
                }
                self.l_cross[row + j] = v * self.d_inverse[j];
            }
        }
        Ok(())
    }

    /// The corner from the factored band and border rows: the Schur complement
    /// `E - L_C D L_C^T`, factored densely; the first pivot that is not positive (its
    /// position in the arrow ordering) when there is one.
    fn factor_corner(&mut self, a: &ArrowMatrix) -> Result<(), NotPositiveDefinite> {
        let (nb, nr) = (self.shape.band_len, self.border.len());
        for r in 0..nr {
            for c in 0..=r {
                let (lr, lc) = (&self.l_cross[r * nb..][..nb], &self.l_cross[c * nb..][..nb]);
                self.s[r * nr + c] = a.corner[r * nr + c] - weighted_dot(lr, lc, &self.d);
            }
        }
        dense_ldl(&mut self.s, nr).map_err(|e| NotPositiveDefinite {
            pivot: nb + e.pivot,
            value: e.value,
        })
    }

    /// Row `j` of the band's factors from the rows above it: its pivot, then the entries of
    /// `L` and `L D` below it; the pivot (at its position `j`) when it is not positive.
    /// `INNER`: the row has
    /// `bw` rows above and below it, so no bound is clamped.
    #[inline(always)]
    fn band_row<const INNER: bool>(
        &mut self,
        a: &ArrowMatrix,
        j: usize,
        bw: usize,
    ) -> Result<(), NotPositiveDefinite> {
        let nb = self.shape.band_len;
        let (lo, end) = if INNER {
            (j - bw, j + bw + 1)
        } else {
            (j.saturating_sub(bw), nb.min(j + bw + 1))
        };
        let mut dj = a.band[j * (bw + 1)];
        for k in lo..j {
            let at = j * bw + (j - k) - 1;
            dj -= self.l_band[at] * self.ld_band[at];
        }
        if !(dj > 0.0 && dj.is_finite()) {
            return Err(NotPositiveDefinite {
                pivot: j,
                value: dj,
            });
        }
        self.d[j] = dj;
        let inverse = 1.0 / dj;
        for i in j + 1..end {
            let mut v = a.band[i * (bw + 1) + (i - j)];
            let first = if INNER { i - bw } else { i.saturating_sub(bw) };
            for k in first..j {
                v -= self.l_band[i * bw + (i - k) - 1] * self.ld_band[j * bw + (j - k) - 1];
            }
            self.ld_band[i * bw + (i - j) - 1] = v;
            self.l_band[i * bw + (i - j) - 1] = v * inverse;
        }
        self.d_inverse[j] = inverse;
        Ok(())
    }

    /// Solves `A x = b` in place (model order) with the factors of the last successful
    /// [`ArrowLdl::factor`].
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        match self.shape.bandwidth {
            3 => self.solve_with(b, Fixed::<3>),
            bw => self.solve_with(b, bw),
        }
    }

    #[allow(clippy::needless_range_loop)] // the index arithmetic is the band's
    fn solve_with(&mut self, b: &mut [f64], width: impl Width) {
        let (start, nb, bw, nr) = (
            self.shape.band_start,
            self.shape.band_len,
            width.get(),
            self.border.len(),
        );
        let y = &mut self.work;
        y[..nb].copy_from_slice(&b[start..start + nb]);
        for (r, &g) in self.border.iter().enumerate() {
            y[nb + r] = b[g];
        }
        // L y = b.
        for i in 0..nb {
            let mut v = y[i];
            for k in i.saturating_sub(bw)..i {
                v -= self.l_band[i * bw + (i - k) - 1] * y[k];
            }
            y[i] = v;
        }
        for r in 0..nr {
            let (band, border) = y.split_at(nb);
            let mut v = border[r] - dot(&self.l_cross[r * nb..][..nb], band);
            for c in 0..r {
                v -= self.s[r * nr + c] * y[nb + c];
            }
            y[nb + r] = v;
        }
        // D z = y.
        for i in 0..nb {
            y[i] *= self.d_inverse[i];
        }
        for r in 0..nr {
            y[nb + r] /= self.s[r * nr + r];
        }
        // L^T x = z.
        for r in (0..nr).rev() {
            let mut v = y[nb + r];
            for c in r + 1..nr {
                v -= self.s[c * nr + r] * y[nb + c];
            }
            y[nb + r] = v;
        }
        // Each row waits on the row just solved: the border terms come first and the nearest
        // band entry last, so that only one product and one difference are on that chain.
        for i in (0..nb).rev() {
            let mut v = y[i];
            for r in 0..nr {
                v -= self.l_cross[r * nb + i] * y[nb + r];
            }
            for k in (i + 1..nb.min(i + bw + 1)).rev() {
                v -= self.l_band[k * bw + (k - i) - 1] * y[k];
            }
            y[i] = v;
        }
        b[start..start + nb].copy_from_slice(&y[..nb]);
        for (r, &g) in self.border.iter().enumerate() {
            b[g] = y[nb + r];
        }
    }
}

/// A bandwidth: a number known at run time, or one the compiler knows ([`Fixed`]) so that the
/// loops over the band unroll.
pub(super) trait Width: Copy {
    fn get(self) -> usize;
}

impl Width for usize {
    fn get(self) -> usize {
        self
    }
}

/// A bandwidth fixed at compile time.
#[derive(Clone, Copy)]
pub(super) struct Fixed<const W: usize>;

impl<const W: usize> Width for Fixed<W> {
    #[inline(always)]
    fn get(self) -> usize {
        W
    }
}

/// `sum a[k] b[k]` in four interleaved sums, so that the additions do not wait on each other.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            acc[i] += x[i] * y[i];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `sum a[k] b[k] w[k]` in four interleaved sums.
fn weighted_dot(a: &[f64], b: &[f64], w: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let n = a.len().min(b.len()).min(w.len());
    let whole = n - n % 4;
    for k in (0..whole).step_by(4) {
        for i in 0..4 {
            acc[i] += a[k + i] * b[k + i] * w[k + i];
        }
    }
    let tail: f64 = (whole..n).map(|k| a[k] * b[k] * w[k]).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `L D L^T` of the dense symmetric `a` (`n x n`, lower triangle by rows) in place: `L`
/// strictly below the diagonal, `D` on it; the first pivot that is not positive (its row)
/// when there is one.
pub(super) fn dense_ldl(a: &mut [f64], n: usize) -> Result<(), NotPositiveDefinite> {
    for j in 0..n {
        let mut dj = a[j * n + j];
        for k in 0..j {
            let l = a[j * n + k];
            dj -= l * l * a[k * n + k];
        }
        if !(dj > 0.0 && dj.is_finite()) {
            return Err(NotPositiveDefinite {
                pivot: j,
                value: dj,
            });
        }
        a[j * n + j] = dj;
        for i in j + 1..n {
            let mut v = a[i * n + j];
            for k in 0..j {
                v -= a[i * n + k] * a[j * n + k] * a[k * n + k];
            }
            a[i * n + j] = v / dj;
        }
    }
    Ok(())
}
