//! The `L D L^T` of an arrow matrix whose band and border rows are fixed except in a window of
//! consecutive band rows: the band's factors are computed once, and each factorization is that
//! of a small dense separator.
//!
//! On a beam in a rotating frame the field's block of `M` and its coupling to the hub angle
//! are the elements' constant mass matrices; what moves with the state is the corner (the hub's
//! inertia grows with the deflection) and the rows of the element that carries a particle.
//! With the window's rows and the border as a separator,
//!
//! ```text
//!     [ T   0   Y_t ]     T: band rows before the window, fixed,
//!     [ 0   U   Y_u ]     U: band rows after the window, fixed,
//!     [ .   .   S   ]     S: the window's rows and the border (dense, small),
//! ```
//!
//! `T` and `U` do not touch when the window is at least a bandwidth long. `T` is a leading block
//! of the fixed band, whose factors are those of the whole band's first rows; `U` is a leading
//! block of the band taken in reverse order, factored once the same way. Only the Schur
//! complement of `S` is formed anew: its terms from `T` and `U` come from the few rows next to
//! the window and from running sums over the border rows, so a factorization costs the same at
//! every size, and a solve is one pass over each side. The pivots are those of a symmetric
//! factorization of `M` in this ordering: the separator's are positive exactly when `M` is
//! positive definite, the band's once for all.

use std::ops::Range;

use super::ldl::{dense_ldl, dot, ArrowLdl, Fixed, Width};
use super::{ArrowMatrix, ArrowShape, Slot};

/// One side of the window: the fixed band in one direction, factored once.
#[derive(Clone, Debug)]
struct Side {
    ldl: ArrowLdl,
    /// `band[i * (bw + 1) + k]`: the fixed band in this side's order.
    band: Vec<f64>,
    /// `prefix[j * nr * nr + r * nr + c] = sum_{k < j} d_k l_r[k] l_c[k]`: the corner's terms
    /// from the first `j` rows.
    prefix: Vec<f64>,
}

impl Side {
    /// The band and border rows of `a` read in this side's order (`reverse`: last row first),
    /// factored; `None` when a pivot of the band is not positive.
    fn new(a: &ArrowMatrix, reverse: bool) -> Option<Side> {
        let (nb, nr, bw) = (a.shape.band_len, a.border.len(), a.shape.bandwidth);
        let shape = ArrowShape {
            dimension: nb + nr,
            band_start: 0,
            band_len: nb,
            bandwidth: bw,
        };
        let mut ordered = ArrowMatrix::new(&shape);
        let at = |i: usize| if reverse { nb - 1 - i } else { i };
        for i in 0..nb {
            for k in 0..=bw.min(i) {
                // Entry (i, i - k) in this order is (at(i), at(i - k)) of `a`.
                let (p, q) = (at(i).max(at(i - k)), at(i).min(at(i - k)));
                ordered.band[i * (bw + 1) + k] = a.band[p * (bw + 1) + (p - q)];
            }
            for r in 0..nr {
                ordered.cross[r * nb + i] = a.cross[r * nb + at(i)];
            }
        }
        let mut ldl = ArrowLdl::new(&shape);
        if ldl.factor_band(&ordered).is_err() {
            return None;
        }
        let mut prefix = vec![0.0; (nb + 1) * nr * nr];
        for j in 0..nb {
            for r in 0..nr {
                for c in 0..nr {
                    let term = ldl.d[j] * ldl.l_cross[r * nb + j] * ldl.l_cross[c * nb + j];
                    prefix[(j + 1) * nr * nr + r * nr + c] =
                        prefix[j * nr * nr + r * nr + c] + term;
                }
            }
        }
        Some(Side {
            band: ordered.band,
            ldl,
            prefix,
        })
    }
}

/// Why a [`WindowLdl`] cannot be set up.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WindowError {
    /// The fixed band is not positive definite.
    BandNotPositive,
    /// A window row range outside the band, or longer than the setup allowed.
    BadWindow,
}

impl std::fmt::Display for WindowError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WindowError::BandNotPositive => write!(f, "the fixed band is not positive definite"),
            WindowError::BadWindow => write!(f, "the window lies outside the band"),
        }
    }
}

impl std::error::Error for WindowError {}

/// The factors of arrow matrices that equal one fixed matrix outside a window of band rows,
/// the border's corner and the border's columns in the window; sized once, allocation-free.
#[derive(Clone, Debug)]
pub struct WindowLdl {
    shape: ArrowShape,
    slots: Vec<Slot>,
    /// Model index of each border position.
    border: Vec<usize>,
    /// The fixed matrix's border rows, `cross[r * nb + j]`.
    cross: Vec<f64>,
    forward: Side,
    backward: Side,
    /// The longest window.
    most: usize,
    /// The window's band rows.
    rows: Range<usize>,
    /// The separator (the window's rows, then the border), dense by rows; its factors after
    /// [`WindowLdl::factor`]: strictly lower `L`, pivots on the diagonal.
    s: Vec<f64>,
    /// `y_t[k * w + p]`: `L^-1` of the band against window column `p` (of the `w` of the
    /// window begun) on the `k`-th of the `bw` rows before the window (`y_u` the same after
    /// it, in reverse order).
    y_t: Vec<f64>,
    y_u: Vec<f64>,
    /// Whether a nonzero entry outside the window, its border columns and the corner was added.
    outside: bool,
    work: Vec<f64>,
}

impl WindowLdl {
    /// Factors the band of `fixed` in both directions for windows of up to `most` rows (at
    /// least the bandwidth, so that the rows before and after a window do not touch). The
    /// corner of `fixed` is not read.
    pub fn new(fixed: &ArrowMatrix, most: usize) -> Result<WindowLdl, WindowError> {
        let shape = fixed.shape.clone();
        let (nb, nr, bw) = (shape.band_len, fixed.border.len(), shape.bandwidth);
        let most = most.max(bw).min(nb);
        let forward = Side::new(fixed, false).ok_or(WindowError::BandNotPositive)?;
        let backward = Side::new(fixed, true).ok_or(WindowError::BandNotPositive)?;
        let ns = most + nr;
        Ok(WindowLdl {
            slots: fixed.slots.clone(),
            border: fixed.border.clone(),
            cross: fixed.cross.clone(),
            forward,
            backward,
            most,
            rows: 0..most,
            s: vec![0.0; ns * ns],
            y_t: vec![0.0; bw * most],
            y_u: vec![0.0; bw * most],
            outside: false,
            work: vec![0.0; 2 * nb + most + nr],
            shape,
        })
    }

    /// Starts a matrix whose window is band rows `rows` (widened to a bandwidth when shorter):
    /// the window's block and border columns from the fixed matrix, a zero corner.
    pub fn begin(&mut self, rows: Range<usize>) -> Result<(), WindowError> {
        let (nb, bw) = (self.shape.band_len, self.shape.bandwidth);
        if rows.start > rows.end || rows.end > nb {
            return Err(WindowError::BadWindow);
        }
        let (mut start, mut end) = (rows.start, rows.end);
        while end - start < bw.min(nb) {
            if end < nb {
                end += 1;
            } else {
                start -= 1;
            }
        }
        if end - start > self.most {
            return Err(WindowError::BadWindow);
        }
        self.rows = start..end;
        self.outside = false;
        let (w, nr) = (end - start, self.border.len());
        let ns = w + nr;
        self.s[..ns * ns].iter_mut().for_each(|x| *x = 0.0);
        let band = &self.forward.band;
        for p in 0..w {
            let i = start + p;
            for q in p.saturating_sub(bw)..=p {
                self.s[p * ns + q] = band[i * (bw + 1) + (p - q)];
            }
        }
        for r in 0..nr {
            for p in 0..w {
                self.s[(w + r) * ns + p] = self.cross[r * nb + start + p];
            }
        }
        Ok(())
    }

    /// The window's band rows.
    pub fn rows(&self) -> Range<usize> {
        self.rows.clone()
    }

    /// Adds `v` to entry `(i, j)` (model indices) of the matrix begun; read in the lower
    /// triangle like [`ArrowMatrix::add`]. A nonzero outside the window's block, its border
    /// columns and the corner is dropped and reported by [`WindowLdl::has_outside`].
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let w = self.rows.len();
        let ns = w + self.border.len();
        let position = |s: Slot| match s {
            Slot::Band(a) => self.rows.contains(&a).then(|| a - self.rows.start),
            Slot::Border(r) => Some(w + r),
        };
        let (si, sj) = (self.slots[i], self.slots[j]);
        if si.order(self.shape.band_len) < sj.order(self.shape.band_len) {
            return;
        }
        match (position(si), position(sj)) {
            (Some(p), Some(q)) => self.s[p * ns + q] += v,
            _ if v != 0.0 => self.outside = true,
            _ => {}
        }
    }

    /// Adds `v` to entries `(i, j)` and `(j, i)` (model indices; once on the diagonal), like
    /// [`ArrowMatrix::add_symmetric`].
    #[inline]
    pub fn add_symmetric(&mut self, i: usize, j: usize, v: f64) {
        let nb = self.shape.band_len;
        if self.slots[i].order(nb) >= self.slots[j].order(nb) {
            self.add(i, j, v);
        } else {
            self.add(j, i, v);
        }
    }

    /// Adds `v` to the corner's entry of border positions `(r, c)`, `c <= r`.
    #[inline]
    pub fn add_corner(&mut self, r: usize, c: usize, v: f64) {
        let w = self.rows.len();
        let ns = w + self.border.len();
        self.s[(w + r) * ns + w + c] += v;
    }

    /// The border position of model coordinate `i`, `None` for a coordinate of the band.
    pub fn border_position(&self, i: usize) -> Option<usize> {
        Slot::border_position(&self.slots, i)
    }

    /// Whether a nonzero entry outside the window was added since [`WindowLdl::begin`].
    pub fn has_outside(&self) -> bool {
        self.outside
    }

    /// Factors the matrix begun; `false` when it is not positive definite (or an entry
    /// outside the window was added).
    pub fn factor(&mut self) -> bool {
        if self.outside {
            return false;
        }
        let (nb, nr, bw) = (self.shape.band_len, self.border.len(), self.shape.bandwidth);
        let (start, end) = (self.rows.start, self.rows.end);
        let w = end - start;
        let ns = w + nr;
        // The rows before the window in forward order, those after it in reverse order: each
        // side's terms of the separator's Schur complement.
        let sides = [
            (&self.forward, &mut self.y_t, start, false),
            (&self.backward, &mut self.y_u, nb - end, true),
        ];
        for (side, y, cut, reverse) in sides {
            let ldl = &side.ldl;
            let window_column = |p: usize| if reverse { w - 1 - p } else { p };
            let near = cut.saturating_sub(bw);
            // y = L^-1 (the band against the window) on the rows `near..cut`.
            for i in near..cut {
                for p in 0..w {
                    let j = cut + p;
                    let mut v = if j - i <= bw {
                        side.band[j * (bw + 1) + (j - i)]
                    } else {
                        0.0
                    };
                    for k in near.max(i.saturating_sub(bw))..i {
                        v -= ldl.l_band[i * bw + (i - k) - 1] * y[(k - near) * w + p];
                    }
                    y[(i - near) * w + p] = v;
                }
            }
            for p in 0..w {
                let sp = window_column(p);
                for q in 0..=p {
                    let sq = window_column(q);
                    let mut t = 0.0;
                    for i in near..cut {
                        t += y[(i - near) * w + p] * y[(i - near) * w + q] * ldl.d_inverse[i];
                    }
                    self.s[sp.max(sq) * ns + sp.min(sq)] -= t;
                }
                for r in 0..nr {
                    let mut t = 0.0;
                    for i in near..cut {
                        t += y[(i - near) * w + p] * ldl.l_cross[r * nb + i];
                    }
                    self.s[(w + r) * ns + sp] -= t;
                }
            }
            for r in 0..nr {
                for c in 0..=r {
                    self.s[(w + r) * ns + w + c] -= side.prefix[cut * nr * nr + r * nr + c];
                }
            }
        }
        dense_ldl(&mut self.s[..ns * ns], ns).is_ok()
    }

    /// Solves `A x = b` in place (model order) with the factors of the last successful
    /// [`WindowLdl::factor`].
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        match self.shape.bandwidth {
            3 => self.solve_with(b, Fixed::<3>),
            bw => self.solve_with(b, bw),
        }
    }

    fn solve_with(&mut self, b: &mut [f64], width: impl Width) {
        let (start0, nb, nr) = (
            self.shape.band_start,
            self.shape.band_len,
            self.border.len(),
        );
        let (start, end) = (self.rows.start, self.rows.end);
        let (w, cf, cb) = (end - start, start, nb - end);
        let ns = w + nr;
        // Each side's rows in its own order (the rows after the window last first), the
        // separator's right-hand side after them.
        let (zf, rest) = self.work.split_at_mut(nb);
        let (zb, g) = rest.split_at_mut(nb);
        let g = &mut g[..ns];
        let band = &b[start0..start0 + nb];
        zf[..cf].copy_from_slice(&band[..cf]);
        for (z, x) in zb[..cb].iter_mut().zip(band[end..].iter().rev()) {
            *z = *x;
        }
        g[..w].copy_from_slice(&band[start..end]);
        for (r, &m) in self.border.iter().enumerate() {
            g[w + r] = b[m];
        }
        let (f, u) = (&self.forward, &self.backward);
        // z = L^-1 b on both sides at once: two independent chains of dependent rows.
        chains::<true>(
            width,
            (&f.ldl.l_band, &mut zf[..cf]),
            (&u.ldl.l_band, &mut zb[..cb]),
        );
        side_rhs(f, &self.y_t, w, false, &zf[..cf], g);
        side_rhs(u, &self.y_u, w, true, &zb[..cb], g);
        // The separator: S x_s = g by its dense factors.
        let s = &self.s;
        for i in 0..ns {
            let mut v = g[i];
            for k in 0..i {
                v -= s[i * ns + k] * g[k];
            }
            g[i] = v;
        }
        for i in 0..ns {
            g[i] /= s[i * ns + i];
        }
        for i in (0..ns).rev() {
            let mut v = g[i];
            for k in i + 1..ns {
                v -= s[k * ns + i] * g[k];
            }
            g[i] = v;
        }
        // x = L^-T (D^-1 z - D^-1 Y x_s) on both sides: the terms of the separator first,
        // then the two chains.
        side_back_terms(f, &self.y_t, w, false, &mut zf[..cf], g);
        side_back_terms(u, &self.y_u, w, true, &mut zb[..cb], g);
        chains::<false>(
            width,
            (&f.ldl.l_band, &mut zf[..cf]),
            (&u.ldl.l_band, &mut zb[..cb]),
        );
        let out = &mut b[start0..start0 + nb];
        out[..cf].copy_from_slice(&zf[..cf]);
        out[start..end].copy_from_slice(&g[..w]);
        for (x, z) in out[end..].iter_mut().rev().zip(&zb[..cb]) {
            *x = *z;
        }
        for (r, &m) in self.border.iter().enumerate() {
            b[m] = g[w + r];
        }
    }
}

/// One row of a chain: `(l_band, z, row, bandwidth, inner)`, `inner` when the row has a full
/// bandwidth of neighbours on the side it reads.
type Row = fn(&[f64], &mut [f64], usize, usize, bool);

/// Runs `row` over the rows of two independent chains side by side (step `t` of each at
/// once), so that their latencies overlap.
#[inline(always)]
fn chains<const FORWARD: bool>(
    width: impl Width,
    (la, za): (&[f64], &mut [f64]),
    (lb, zb): (&[f64], &mut [f64]),
) {
    let row: Row = if FORWARD { forward_row } else { back_row };
    let bw = width.get();
    let (ca, cb) = (za.len(), zb.len());
    if bw == 3 {
        // The Hermite band with the last rows solved kept in registers: each row then waits
        // on one product and one difference, not on a store and a load of the row before.
        for t in 0..bw {
            if t < ca {
                row(la, za, t, bw, false);
            }
            if t < cb {
                row(lb, zb, t, bw, false);
            }
        }
        if FORWARD {
            forward_pair3(la, za, lb, zb);
        } else {
            back_pair3(la, za, lb, zb);
        }
        return;
    }
    let common = ca.min(cb);
    for t in 0..common {
        let inner = t >= bw;
        row(la, za, t, bw, inner);
        row(lb, zb, t, bw, inner);
    }
    for t in common..ca {
        row(la, za, t, bw, t >= bw);
    }
    for t in common..cb {
        row(lb, zb, t, bw, t >= bw);
    }
}

/// Rows 3.. of the forward substitution of two chains of half-bandwidth 3 (rows 0..3 done;
/// a chain of at most three rows is left as it is),
/// each chain's last three values in registers.
fn forward_pair3(la: &[f64], za: &mut [f64], lb: &[f64], zb: &mut [f64]) {
    #[inline(always)]
    fn step(l: &[f64], z: &mut [f64], i: usize, last: &mut [f64; 3]) {
        let l = &l[i * 3..][..3];
        let v = (z[i] - l[2] * last[2] - l[1] * last[1]) - l[0] * last[0];
        z[i] = v;
        *last = [v, last[0], last[1]];
    }
    let last3 = |z: &[f64]| {
        let at = |i: usize| z.get(i).copied().unwrap_or(0.0);
        [at(2), at(1), at(0)]
    };
    let (mut a, mut b) = (last3(za), last3(zb));
    let common = za.len().min(zb.len()).max(3);
    for i in 3..common {
        step(la, za, i, &mut a);
        step(lb, zb, i, &mut b);
    }
    for i in common..za.len() {
        step(la, za, i, &mut a);
    }
    for i in common..zb.len() {
        step(lb, zb, i, &mut b);
    }
}

/// Rows `len - 4` down to 0 of the back substitution of two chains of half-bandwidth 3 (the
/// last three rows done), each chain's last three values in registers.
fn back_pair3(la: &[f64], xa: &mut [f64], lb: &[f64], xb: &mut [f64]) {
    #[inline(always)]
    fn step(l: &[f64], x: &mut [f64], i: usize, last: &mut [f64; 3]) {
        // `L[i + k][i]` is `l[(i + k) * 3 + k - 1]`.
        let l = &l[i * 3..][..12];
        let v = (x[i] - l[11] * last[2] - l[7] * last[1]) - l[3] * last[0];
        x[i] = v;
        *last = [v, last[0], last[1]];
    }
    let (ca, cb) = (xa.len(), xb.len());
    let last3 = |x: &[f64]| {
        let at = |k: usize| x.len().checked_sub(k).map_or(0.0, |i| x[i]);
        [at(3), at(2), at(1)]
    };
    let (mut a, mut b) = (last3(xa), last3(xb));
    let common = ca.min(cb).max(3);
    for t in 3..common {
        step(la, xa, ca - 1 - t, &mut a);
        step(lb, xb, cb - 1 - t, &mut b);
    }
    for t in common..ca {
        step(la, xa, ca - 1 - t, &mut a);
    }
    for t in common..cb {
        step(lb, xb, cb - 1 - t, &mut b);
    }
}

/// Step `t` of the forward substitution `z_i -= sum_k L[i][k] z_k` (row `i = t`), the
/// farthest entry first.
#[inline(always)]
fn forward_row(l: &[f64], z: &mut [f64], i: usize, bw: usize, inner: bool) {
    let lo = if inner { i - bw } else { i.saturating_sub(bw) };
    let mut v = z[i];
    for k in lo..i {
        v -= l[i * bw + (i - k) - 1] * z[k];
    }
    z[i] = v;
}

/// Step `t` of the back substitution `x_i -= sum_k L[k][i] x_k` (row `i = len - 1 - t`), the
/// nearest entry last.
#[inline(always)]
fn back_row(l: &[f64], x: &mut [f64], t: usize, bw: usize, inner: bool) {
    let c = x.len();
    let i = c - 1 - t;
    let hi = if inner { i + bw + 1 } else { c.min(i + bw + 1) };
    let mut v = x[i];
    for k in (i + 1..hi).rev() {
        v -= l[k * bw + (k - i) - 1] * x[k];
    }
    x[i] = v;
}

/// One side's terms of the separator's right-hand side `g` (the window's `w` rows, then the
/// border), from `z = L^-1 b` on its rows.
fn side_rhs(side: &Side, y: &[f64], w: usize, reverse: bool, z: &[f64], g: &mut [f64]) {
    let ldl = &side.ldl;
    let (nb, bw, cut) = (ldl.d.len(), ldl.shape.bandwidth, z.len());
    for r in 0..g.len() - w {
        g[w + r] -= dot(&ldl.l_cross[r * nb..][..cut], z);
    }
    let near = cut.saturating_sub(bw);
    for p in 0..w {
        let sp = if reverse { w - 1 - p } else { p };
        let mut t = 0.0;
        for i in near..cut {
            t += y[(i - near) * w + p] * z[i] * ldl.d_inverse[i];
        }
        g[sp] -= t;
    }
}

/// One side's `D^-1 z - D^-1 Y x_s` in place of `z`, given the separator's solution `x`.
fn side_back_terms(side: &Side, y: &[f64], w: usize, reverse: bool, z: &mut [f64], x: &[f64]) {
    let ldl = &side.ldl;
    let (nb, bw, cut) = (ldl.d.len(), ldl.shape.bandwidth, z.len());
    for (v, d) in z.iter_mut().zip(&ldl.d_inverse) {
        *v *= d;
    }
    for (r, xr) in x[w..].iter().enumerate() {
        for (v, l) in z.iter_mut().zip(&ldl.l_cross[r * nb..][..cut]) {
            *v -= l * xr;
        }
    }
    let near = cut.saturating_sub(bw);
    for i in near..cut {
        let mut t = 0.0;
        for p in 0..w {
            let sp = if reverse { w - 1 - p } else { p };
            t += y[(i - near) * w + p] * x[sp];
        }
        z[i] -= t * ldl.d_inverse[i];
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{arrow_spd, random};
    use super::*;
    use crate::linalg::cholesky_solve;
    use nalgebra::{DMatrix, DVector};

    /// `fixed` plus two random rank-one terms on the window's rows and the border (which keep
    /// it positive definite), as a dense matrix and begun in `ldl`.
    fn moved(
        fixed: &DMatrix<f64>,
        shape: &ArrowShape,
        ldl: &mut WindowLdl,
        rows: Range<usize>,
        seed: &mut u64,
    ) -> DMatrix<f64> {
        ldl.begin(rows).expect("a window inside the band");
        let border = shape.border();
        let mut support: Vec<usize> = ldl.rows().map(|a| shape.band_start + a).collect();
        support.extend(&border);
        let mut m = fixed.clone();
        for _ in 0..2 {
            let v: Vec<f64> = support.iter().map(|_| random(seed)).collect();
            for (a, &i) in support.iter().enumerate() {
                for (b, &j) in support.iter().enumerate() {
                    m[(i, j)] += v[a] * v[b];
                    ldl.add(i, j, v[a] * v[b]);
                }
            }
        }
        for (r, &i) in border.iter().enumerate() {
            for (c, &j) in border.iter().enumerate().take(r + 1) {
                ldl.add_corner(r, c, fixed[(i, j)]);
            }
        }
        m
    }

    #[test]
    fn every_window_solves_as_the_dense_matrix() {
        let mut seed = 11u64;
        // (elements, band start, dimension, bandwidth, window length)
        let cases = [
            (1, 0, 4, 3, 4),
            (2, 0, 6, 3, 4),
            (3, 1, 8, 3, 4),
            (8, 0, 18, 3, 4),
            (9, 2, 21, 3, 2),
            (8, 0, 17, 5, 5),
            (6, 1, 15, 4, 6),
        ];
        for (elements, start, dimension, bandwidth, len) in cases {
            let shape = ArrowShape {
                bandwidth,
                ..ArrowShape::hermite(dimension, start, elements)
            };
            let fixed_dense = arrow_spd(&shape, &mut seed);
            let mut fixed = ArrowMatrix::new(&shape);
            fixed.load(|i, j| fixed_dense[(i, j)]);
            let mut ldl = WindowLdl::new(&fixed, len.max(bandwidth)).expect("positive band");
            let nb = shape.band_len;
            for first in 0..nb {
                let rows = first..(first + len).min(nb);
                let m = moved(&fixed_dense, &shape, &mut ldl, rows.clone(), &mut seed);
                assert!(!ldl.has_outside());
                assert!(ldl.factor(), "window {rows:?}");
                let b = DVector::from_fn(dimension, |_, _| random(&mut seed));
                let mut x = b.clone();
                ldl.solve_in_place(x.as_mut_slice());
                let y = cholesky_solve(&m, &b).expect("positive definite");
                let scale = 1.0 + y.amax();
                assert!(
                    (&x - &y).amax() < 1e-10 * scale,
                    "window {rows:?}: {x} vs {y}"
                );
            }
        }
    }

    #[test]
    fn a_corner_that_is_not_positive_fails_and_an_entry_outside_is_reported() {
        let mut seed = 5u64;
        let shape = ArrowShape::hermite(18, 0, 8);
        let fixed_dense = arrow_spd(&shape, &mut seed);
        let mut fixed = ArrowMatrix::new(&shape);
        fixed.load(|i, j| fixed_dense[(i, j)]);
        let mut ldl = WindowLdl::new(&fixed, 4).expect("positive band");
        ldl.begin(6..10).expect("inside");
        // The corner left at zero: the Schur complement's pivots are negative.
        assert!(!ldl.factor());
        ldl.begin(6..10).expect("inside");
        ldl.add_corner(0, 0, 1e6);
        ldl.add_corner(1, 1, 1e6);
        assert!(ldl.factor());
        ldl.add(0, 0, 1.0);
        assert!(ldl.has_outside());
        assert!(!ldl.factor());
        assert_eq!(ldl.begin(10..20), Err(WindowError::BadWindow));
        assert_eq!(ldl.begin(0..8), Err(WindowError::BadWindow));
        let mut negative = fixed.clone();
        negative.load(|i, j| {
            if i == j && i == 3 {
                -1.0
            } else {
                fixed_dense[(i, j)]
            }
        });
        assert_eq!(
            WindowLdl::new(&negative, 4).err(),
            Some(WindowError::BandNotPositive)
        );
        let _ = DMatrix::<f64>::zeros(1, 1);
    }
}
