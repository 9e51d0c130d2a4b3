//! The mass matrix of a mesh model as an arrow matrix, and its `L D L^T` in O(N).
//!
//! On a beam of cubic Hermite elements each node (deflection and slope) couples only to its
//! neighbours, so the field's block of `M` is banded with half-bandwidth 3; the coordinates
//! that are not the field's (the hub angle, the particle) couple to every node and add dense
//! rows and columns: ordered last, they form the border of an arrow matrix
//!
//! ```text
//!     [ B   C^T ]      B: banded (field), C: border rows against the field,
//!     [ C   E   ]      E: the border's own dense corner.
//! ```
//!
//! With the band first and the border last, `L D L^T` fills in nothing outside that pattern:
//! `B = L_B D_B L_B^T` banded, the border rows of `L` by a banded forward solve, and the
//! corner by the factorisation of the Schur complement `E - C B^-1 C^T`. The pivots are those
//! of the symmetric factorisation of `M` in this ordering, so a non-positive one means exactly
//! that `M` is not positive definite. Storage and factors are sized once; assembling,
//! factoring and solving allocate nothing.

mod ldl;
mod lu;
mod window;

use super::CompensatedSum;
pub use ldl::ArrowLdl;
pub use lu::{ArrowLu, ArrowLuError};
pub use window::{WindowError, WindowLdl};

/// Where the band and the border of an arrow matrix lie among the model's coordinates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrowShape {
    /// The number of coordinates.
    pub dimension: usize,
    /// The first coordinate of the banded block (the field's first coordinate).
    pub band_start: usize,
    /// The number of coordinates in the banded block (the field's).
    pub band_len: usize,
    /// The half-bandwidth of the banded block: `B[i][j] = 0` for `|i - j| > bandwidth`.
    pub bandwidth: usize,
}

impl ArrowShape {
    /// The shape of a beam of `elements` cubic Hermite elements whose `2 * elements` field
    /// coordinates start at `field_start` among `dimension` coordinates (half-bandwidth 3).
    pub fn hermite(dimension: usize, field_start: usize, elements: usize) -> ArrowShape {
        ArrowShape {
            dimension,
            band_start: field_start,
            band_len: 2 * elements,
            bandwidth: 3,
        }
    }

    /// The shape a generated kernel of `dimension` coordinates reports
    /// ([`flexlink_kernel_api::Kernel::MASS_STRUCTURE`]); `None` when it does not fit them
    /// (a band outside the dimension, a border that is not every coordinate outside the band).
    pub fn from_kernel(
        s: &flexlink_kernel_api::ArrowStructure,
        dimension: usize,
    ) -> Option<ArrowShape> {
        s.fits(dimension).then_some(ArrowShape {
            dimension,
            band_start: s.band_start,
            band_len: s.band_len,
            bandwidth: s.bandwidth,
        })
    }

    /// Whether the band lies inside the dimension.
    pub fn is_valid(&self) -> bool {
        self.band_start + self.band_len <= self.dimension
    }

    fn border(&self) -> Vec<usize> {
        (0..self.dimension)
            .filter(|&i| !(self.band_start..self.band_start + self.band_len).contains(&i))
            .collect()
    }
}

/// Where one model coordinate sits in the arrow ordering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Band(usize),
    Border(usize),
}

impl Slot {
    /// The position in the arrow ordering (the band of `band_len` rows first, then the border):
    /// an entry is stored in the lower triangle of that ordering.
    fn order(self, band_len: usize) -> usize {
        match self {
            Slot::Band(a) => a,
            Slot::Border(r) => band_len + r,
        }
    }

    /// The border position of model coordinate `i` among `slots`, `None` for one of the band.
    fn border_position(slots: &[Slot], i: usize) -> Option<usize> {
        match slots.get(i)? {
            Slot::Border(r) => Some(*r),
            Slot::Band(_) => None,
        }
    }
}

/// A symmetric arrow matrix stored by its lower triangle: the band, the border rows against
/// the band, and the border's corner.
#[derive(Clone, Debug)]
pub struct ArrowMatrix {
    shape: ArrowShape,
    slots: Vec<Slot>,
    /// Model index of each border position.
    border: Vec<usize>,
    /// `band[i * (bw + 1) + k] = B[i][i - k]`, `k = 0..=bw`.
    band: Vec<f64>,
    /// `cross[r * nb + j] = C[r][j]`.
    cross: Vec<f64>,
    /// `corner[r * nr + c] = E[r][c]`, `c <= r`.
    corner: Vec<f64>,
    /// Whether an entry outside the pattern was added (and dropped).
    outside: bool,
}

impl ArrowMatrix {
    /// A zero matrix of `shape`; the only allocation.
    pub fn new(shape: &ArrowShape) -> ArrowMatrix {
        let border = shape.border();
        let mut slots = vec![Slot::Border(0); shape.dimension];
        for (k, s) in slots
            .iter_mut()
            .enumerate()
            .skip(shape.band_start)
            .take(shape.band_len)
        {
            *s = Slot::Band(k - shape.band_start);
        }
        for (r, &g) in border.iter().enumerate() {
            slots[g] = Slot::Border(r);
        }
        let (nb, nr) = (shape.band_len, border.len());
        ArrowMatrix {
            shape: shape.clone(),
            slots,
            border,
            band: vec![0.0; nb * (shape.bandwidth + 1)],
            cross: vec![0.0; nr * nb],
            corner: vec![0.0; nr * nr],
            outside: false,
        }
    }

    /// The shape.
    pub fn shape(&self) -> &ArrowShape {
        &self.shape
    }

    /// Sets every entry to zero.
    pub fn clear(&mut self) {
        self.band.iter_mut().for_each(|x| *x = 0.0);
        self.cross.iter_mut().for_each(|x| *x = 0.0);
        self.corner.iter_mut().for_each(|x| *x = 0.0);
        self.outside = false;
    }

    /// Adds `v` to entry `(i, j)` (model indices) if it lies in the stored lower triangle;
    /// an entry of the upper triangle is ignored (its mirror is the one stored), so a full
    /// symmetric element matrix is scattered entry by entry. A nonzero outside the pattern is
    /// dropped and reported by [`ArrowMatrix::has_outside`].
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let bw = self.shape.bandwidth;
        let nb = self.shape.band_len;
        let nr = self.border.len();
        match (self.slots[i], self.slots[j]) {
            (Slot::Band(a), Slot::Band(b)) => {
                if a >= b {
                    if a - b <= bw {
                        self.band[a * (bw + 1) + (a - b)] += v;
                    } else if v != 0.0 {
                        self.outside = true;
                    }
                }
            }
            (Slot::Border(r), Slot::Band(b)) => self.cross[r * nb + b] += v,
            (Slot::Band(_), Slot::Border(_)) => {}
            (Slot::Border(r), Slot::Border(c)) => {
                if r >= c {
                    self.corner[r * nr + c] += v;
                }
            }
        }
    }

    /// Adds `v` to entries `(i, j)` and `(j, i)` of the symmetric matrix (once on the
    /// diagonal): the lower triangle of one element matrix scattered entry by entry.
    #[inline]
    pub fn add_symmetric(&mut self, i: usize, j: usize, v: f64) {
        let nb = self.shape.band_len;
        if self.slots[i].order(nb) >= self.slots[j].order(nb) {
            self.add(i, j, v);
        } else {
            self.add(j, i, v);
        }
    }

    /// The border position of model coordinate `i`, `None` for a coordinate of the band.
    pub(crate) fn border_position(&self, i: usize) -> Option<usize> {
        Slot::border_position(&self.slots, i)
    }

    /// The storage of the band, the border rows and the corner, for an assembly that knows
    /// where each element's entries go (see [`ArrowMatrix`] for the layout).
    pub(crate) fn parts_mut(&mut self) -> (&mut [f64], &mut [f64], &mut [f64]) {
        (&mut self.band, &mut self.cross, &mut self.corner)
    }

    /// Whether a nonzero entry outside the arrow pattern was added since the last clear.
    pub fn has_outside(&self) -> bool {
        self.outside
    }

    /// Loads the pattern from a symmetric matrix given entry by entry (model indices, read in
    /// its lower triangle).
    pub fn load(&mut self, get: impl Fn(usize, usize) -> f64) {
        self.clear();
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        for a in 0..nb {
            for k in 0..=bw.min(a) {
                self.band[a * (bw + 1) + k] = get(start + a, start + a - k);
            }
        }
        let nr = self.border.len();
        for r in 0..nr {
            let g = self.border[r];
            for b in 0..nb {
                self.cross[r * nb + b] = get(g.max(start + b), g.min(start + b));
            }
            for c in 0..=r {
                let h = self.border[c];
                self.corner[r * nr + c] = get(g.max(h), g.min(h));
            }
        }
    }

    /// Calls `f(i, j, v)` for every stored entry of the symmetric matrix and its mirror
    /// (model indices; the diagonal once): the pattern's entries, zeros included.
    pub fn for_each_entry(&self, mut f: impl FnMut(usize, usize, f64)) {
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        let nr = self.border.len();
        for a in 0..nb {
            f(start + a, start + a, self.band[a * (bw + 1)]);
            for k in 1..=bw.min(a) {
                let v = self.band[a * (bw + 1) + k];
                f(start + a, start + a - k, v);
                f(start + a - k, start + a, v);
            }
        }
        for (r, &g) in self.border.iter().enumerate() {
            for b in 0..nb {
                let v = self.cross[r * nb + b];
                f(g, start + b, v);
                f(start + b, g, v);
            }
            for (c, &h) in self.border.iter().enumerate().take(r + 1) {
                let v = self.corner[r * nr + c];
                f(g, h, v);
                if c != r {
                    f(h, g, v);
                }
            }
        }
    }

    /// `out += A x` (model order) for the symmetric matrix: O(N), what `K q` and `M x` cost on
    /// a mesh without forming either.
    pub fn mul_add(&self, x: &[f64], out: &mut [f64]) {
        self.product::<false, false>(x, out);
    }

    /// `out -= A x` (model order), what `r - K q` costs.
    pub fn mul_sub(&self, x: &[f64], out: &mut [f64]) {
        self.product::<false, true>(x, out);
    }

    /// `out -= A x` (model order) as accurate as if computed in twice the working precision
    /// and rounded once ([`CompensatedSum`]): `r - K q` on a fine mesh, where the terms of a
    /// row cancel by ten orders of magnitude and a plain product's rounding would be the
    /// residual's floor. About four times the work of [`ArrowMatrix::mul_sub`].
    pub fn mul_sub_compensated(&self, x: &[f64], out: &mut [f64]) {
        let (start, nb, bw) = (
            self.shape.band_start,
            self.shape.band_len,
            self.shape.bandwidth,
        );
        let stride = bw + 1;
        let nr = self.border.len();
        let xb = &x[start..start + nb];
        for a in 0..nb {
            let mut sum = CompensatedSum::new(out[start + a]);
            for k in 0..=bw.min(a) {
                sum.add_product(-self.band[a * stride + k], xb[a - k]);
            }
            for k in 1..=bw.min(nb - 1 - a) {
                sum.add_product(-self.band[(a + k) * stride + k], xb[a + k]);
            }
            for (r, &g) in self.border.iter().enumerate() {
                sum.add_product(-self.cross[r * nb + a], x[g]);
            }
            out[start + a] = sum.value();
        }
        for (r, &g) in self.border.iter().enumerate() {
            let mut sum = CompensatedSum::new(out[g]);
            for (&c, &xv) in self.cross[r * nb..][..nb].iter().zip(xb) {
                sum.add_product(-c, xv);
            }
            for (c, &h) in self.border.iter().enumerate() {
                sum.add_product(-self.corner[r.max(c) * nr + r.min(c)], x[h]);
            }
            out[g] = sum.value();
        }
    }

    /// `out += |A| |x|` (entry by entry in absolute value): the scale of the rounding errors
    /// of [`ArrowMatrix::mul_add`].
    pub fn abs_mul_add(&self, x: &[f64], out: &mut [f64]) {
        self.product::<true, false>(x, out);
    }

    /// [`ArrowMatrix::mul_add`], of the absolute values when `ABS`, subtracted when `SUB`.
    fn product<const ABS: bool, const SUB: bool>(&self, x: &[f64], out: &mut [f64]) {
        match self.shape.bandwidth {
            3 => self.product_with::<ABS, SUB>(x, out, ldl::Fixed::<3>),
            bw => self.product_with::<ABS, SUB>(x, out, bw),
        }
    }

    /// Each band row's sum is gathered from both triangles (its own row and the column below
    /// it), so rows do not wait on each other's stores; the border rows are a dot product and
    /// an update of the band's rows each.
    #[inline(always)]
    fn product_with<const ABS: bool, const SUB: bool>(
        &self,
        x: &[f64],
        out: &mut [f64],
        width: impl ldl::Width,
    ) {
        let v = |e: f64| if ABS { e.abs() } else { e };
        let signed = |e: f64| if SUB { -e } else { e };
        let (start, nb, bw) = (self.shape.band_start, self.shape.band_len, width.get());
        let nr = self.border.len();
        let xb = &x[start..start + nb];
        let band = &self.band[..nb * (bw + 1)];
        let ob = &mut out[start..start + nb];
        let head = bw.min(nb);
        let tail = nb.saturating_sub(bw).max(head);
        for (a, o) in ob.iter_mut().enumerate() {
            let sum = if (head..tail).contains(&a) {
                band_row_sum::<ABS, true>(band, xb, a, bw)
            } else {
                band_row_sum::<ABS, false>(band, xb, a, bw)
            };
            *o += signed(sum);
        }
        for (r, &g) in self.border.iter().enumerate() {
            let cross = &self.cross[r * nb..][..nb];
            let xg = signed(v(x[g]));
            for (o, &c) in out[start..start + nb].iter_mut().zip(cross) {
                *o += v(c) * xg;
            }
            let mut sum = if ABS {
                abs_dot(cross, xb)
            } else {
                ldl::dot(cross, xb)
            };
            for (c, &h) in self.border.iter().enumerate() {
                let e = self.corner[r.max(c) * nr + r.min(c)];
                sum += v(e) * v(x[h]);
            }
            out[g] += signed(sum);
        }
    }

    /// Entry `(i, j)` (model indices) of the symmetric matrix; zero outside the pattern.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let bw = self.shape.bandwidth;
        let nb = self.shape.band_len;
        let nr = self.border.len();
        match (self.slots[i], self.slots[j]) {
            (Slot::Band(a), Slot::Band(b)) => {
                let (a, b) = (a.max(b), a.min(b));
                if a - b <= bw {
                    self.band[a * (bw + 1) + (a - b)]
                } else {
                    0.0
                }
            }
            (Slot::Border(r), Slot::Band(b)) | (Slot::Band(b), Slot::Border(r)) => {
                self.cross[r * nb + b]
            }
            (Slot::Border(r), Slot::Border(c)) => self.corner[r.max(c) * nr + r.min(c)],
        }
    }
}

/// A nonzero entry of a matrix outside the arrow pattern: a term that couples field
/// coordinates of elements that are not neighbours (a spring between distant nodes, a term
/// outside the elements that touches the field).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("entry ({row}, {column}) = {value} lies outside the arrow pattern")]
pub struct OutsidePattern {
    /// Its row (model index).
    pub row: usize,
    /// Its column (model index).
    pub column: usize,
    /// Its value.
    pub value: f64,
}

/// Row `a` of the symmetric band (stored by its lower triangle, `bw + 1` entries a row) times
/// `x`, of the absolute values when `ABS`; `INNER`: the row has `bw` neighbours on both sides.
#[inline(always)]
fn band_row_sum<const ABS: bool, const INNER: bool>(
    band: &[f64],
    x: &[f64],
    a: usize,
    bw: usize,
) -> f64 {
    let v = |e: f64| if ABS { e.abs() } else { e };
    let stride = bw + 1;
    let nb = x.len();
    if INNER {
        // One bound check per slice: the row, its column below the diagonal, `x` around `a`.
        let own = &band[a * stride..][..stride];
        let below = &band[(a + 1) * stride..][..bw * stride];
        let near = &x[a - bw..][..2 * bw + 1];
        let (mut lower, mut upper) = (v(own[0]) * v(near[bw]), 0.0);
        for k in 1..=bw {
            lower += v(own[k]) * v(near[bw - k]);
            upper += v(below[(k - 1) * stride + k]) * v(near[bw + k]);
        }
        return lower + upper;
    }
    let (lo, hi) = if INNER {
        (bw, bw)
    } else {
        (bw.min(a), bw.min(nb - 1 - a))
    };
    let mut sum = v(band[a * stride]) * v(x[a]);
    for k in 1..=lo {
        sum += v(band[a * stride + k]) * v(x[a - k]);
    }
    for k in 1..=hi {
        sum += v(band[(a + k) * stride + k]) * v(x[a + k]);
    }
    sum
}

/// `sum |a[k]| |b[k]|` in four interleaved sums, like [`ldl::dot`].
fn abs_dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            acc[i] += x[i].abs() * y[i].abs();
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x.abs() * y.abs()).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// The first nonzero of the symmetric matrix given entry by entry in its field block beyond
/// the bandwidth (the only entries [`ArrowMatrix::load`] does not read): O(N^2) reads, as
/// many as the dense evaluation wrote.
pub(super) fn outside_band(
    shape: &ArrowShape,
    get: impl Fn(usize, usize) -> f64,
) -> Option<OutsidePattern> {
    let (start, bw) = (shape.band_start, shape.bandwidth);
    (0..shape.band_len).find_map(|a| {
        (0..a.saturating_sub(bw)).find_map(|b| {
            let (row, column) = (start + a, start + b);
            let value = get(row, column);
            (value != 0.0).then_some(OutsidePattern { row, column, value })
        })
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::linalg::{cholesky_solve, NotPositiveDefinite};
    use nalgebra::{DMatrix, DVector};

    pub(crate) fn random(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    /// A random SPD arrow matrix: a sum of random element matrices on neighbouring nodes
    /// (coupled to the border) plus a diagonal shift.
    pub(crate) fn arrow_spd(shape: &ArrowShape, seed: &mut u64) -> DMatrix<f64> {
        let n = shape.dimension;
        let mut m = DMatrix::<f64>::identity(n, n) * 0.5;
        let border = shape.border();
        let elements = shape.band_len / 2;
        for e in 0..elements {
            let mut dofs: Vec<usize> = (0..4)
                .filter_map(|i| {
                    let node = e + i / 2;
                    (node > 0).then(|| shape.band_start + 2 * (node - 1) + i % 2)
                })
                .collect();
            dofs.extend(&border);
            let k = dofs.len();
            let g = DMatrix::from_fn(k, k, |_, _| random(seed));
            let local = g.transpose() * g;
            for (a, &i) in dofs.iter().enumerate() {
                for (b, &j) in dofs.iter().enumerate() {
                    m[(i, j)] += local[(a, b)];
                }
            }
        }
        m
    }

    #[test]
    fn arrow_solve_agrees_with_the_dense_solve() {
        let mut seed = 7u64;
        // Half-bandwidth 3 (the Hermite band, unrolled) and wider bands holding the same
        // matrices (the general loops).
        let cases = [
            (1, 0, 4, 3),
            (2, 0, 6, 3),
            (3, 1, 8, 3),
            (8, 0, 18, 3),
            (17, 2, 36, 3),
        ]
        .into_iter()
        .chain([(8, 0, 18, 4), (8, 1, 19, 6), (17, 2, 36, 5)]);
        for (elements, start, dimension, bandwidth) in cases {
            let shape = ArrowShape {
                bandwidth,
                ..ArrowShape::hermite(dimension, start, elements)
            };
            let m = arrow_spd(&shape, &mut seed);
            let b = DVector::from_fn(dimension, |_, _| random(&mut seed));
            let mut a = ArrowMatrix::new(&shape);
            for i in 0..dimension {
                for j in 0..dimension {
                    a.add(i, j, m[(i, j)]);
                }
            }
            assert!(!a.has_outside());
            let mut loaded = ArrowMatrix::new(&shape);
            loaded.load(|i, j| m[(i, j)]);
            for i in 0..dimension {
                for j in 0..dimension {
                    assert_eq!(a.get(i, j), m[(i, j)]);
                    assert_eq!(loaded.get(i, j), m[(i, j)]);
                }
            }
            let mut ldl = ArrowLdl::new(&shape);
            assert_eq!(ldl.factor(&a), Ok(()));
            let mut x = b.clone();
            ldl.solve_in_place(x.as_mut_slice());
            let y = cholesky_solve(&m, &b).expect("positive definite");
            assert!((&x - &y).amax() < 1e-10 * (1.0 + y.amax()), "{x} vs {y}");
            assert!((&m * &x - &b).amax() < 1e-10);
        }
    }

    #[test]
    fn products_agree_with_the_dense_products() {
        let mut seed = 5u64;
        for (elements, start, dimension, bandwidth) in
            [(1, 0, 4, 3), (2, 1, 6, 3), (8, 0, 18, 3), (9, 2, 21, 5)]
        {
            let shape = ArrowShape {
                bandwidth,
                ..ArrowShape::hermite(dimension, start, elements)
            };
            let mut m = arrow_spd(&shape, &mut seed);
            // Entries of both signs, so that the absolute product differs from the product.
            m.iter_mut().for_each(|v| *v -= 0.3);
            for i in 0..dimension {
                for j in 0..dimension {
                    let (a, b) = (i.max(j), i.min(j));
                    let band = |k: usize| (start..start + 2 * elements).contains(&k);
                    if band(a) && band(b) && a - b > bandwidth {
                        m[(i, j)] = 0.0;
                    }
                }
            }
            let mut a = ArrowMatrix::new(&shape);
            a.load(|i, j| m[(i, j)]);
            let x = DVector::from_fn(dimension, |_, _| random(&mut seed));
            let base = DVector::from_fn(dimension, |_, _| random(&mut seed));
            let abs = m.abs() * x.abs();
            for (got, want) in [
                (ArrowMatrix::mul_add as fn(&_, &_, &mut _), &base + &m * &x),
                (ArrowMatrix::mul_sub, &base - &m * &x),
                (ArrowMatrix::mul_sub_compensated, &base - &m * &x),
                (ArrowMatrix::abs_mul_add, &base + &abs),
            ] {
                let mut out = base.clone();
                got(&a, x.as_slice(), out.as_mut_slice());
                assert!((&out - &want).amax() < 1e-13, "{out} vs {want}");
            }
        }
    }

    /// The bending stiffness of a fine Hermite mesh times a cantilever's sag: each row's
    /// terms are about `|K| |q|` = `1e10` and cancel to the nodal load. The compensated product
    /// keeps the load to rounding of the load; the plain one leaves noise of `eps |K| |q|`.
    #[test]
    fn the_compensated_product_keeps_what_the_stiffness_rows_cancel_to() {
        let (elements, ei, load) = (1024usize, 20.0, 4.905);
        let h = 1.0 / elements as f64;
        let shape = ArrowShape::hermite(2 * elements, 0, elements);
        let mut k = ArrowMatrix::new(&shape);
        let ke = [
            [12.0, 6.0 * h, -12.0, 6.0 * h],
            [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
            [-12.0, -6.0 * h, 12.0, -6.0 * h],
            [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
        ];
        let dof = |e: usize, i: usize| (2 * e + i).checked_sub(2);
        for e in 0..elements {
            for (i, row) in ke.iter().enumerate() {
                for (j, &entry) in row.iter().enumerate().take(i + 1) {
                    if let (Some(a), Some(b)) = (dof(e, i), dof(e, j)) {
                        k.add_symmetric(a, b, entry * ei / h.powi(3));
                    }
                }
            }
        }
        // The exact static sag under the uniform load (Hermite elements are exact at nodes).
        let (mut q, mut f) = (vec![0.0; 2 * elements], vec![0.0; 2 * elements]);
        for n in 1..=elements {
            let x = n as f64 * h;
            q[2 * n - 2] = -load * x * x * (6.0 - 4.0 * x + x * x) / (24.0 * ei);
            q[2 * n - 1] = -load * x * (3.0 - 3.0 * x + x * x) / (6.0 * ei);
            // The consistent nodal load: `-load h` at inner nodes (the slopes' moments cancel).
            f[2 * n - 2] = -load * h * if n == elements { 0.5 } else { 1.0 };
            f[2 * n - 1] = if n == elements {
                load * h * h / 12.0
            } else {
                0.0
            };
        }
        // The resultant of `f - K q` over the deflections. Rounding the sag to doubles moves
        // each node by an ulp, which `K` turns into forces of about `1e-6` N that sum to
        // nothing (the beam's translation carries no strain); the rounding of a plain product
        // does not sum to nothing.
        let resultant = |product: fn(&ArrowMatrix, &[f64], &mut [f64])| {
            let mut r = f.clone();
            product(&k, &q, &mut r);
            r.iter().step_by(2).sum::<f64>().abs()
        };
        let (plain, compensated) = (
            resultant(ArrowMatrix::mul_sub),
            resultant(ArrowMatrix::mul_sub_compensated),
        );
        assert!(plain > 1e-6, "{plain}");
        assert!(compensated < 1e-10, "{compensated} vs {plain}");
    }

    #[test]
    fn a_matrix_that_is_not_positive_definite_fails_to_factor() {
        let shape = ArrowShape::hermite(6, 0, 2);
        let mut seed = 3u64;
        let m = arrow_spd(&shape, &mut seed);
        for bad in [0, 3, 4, 5] {
            let mut a = ArrowMatrix::new(&shape);
            a.load(|i, j| {
                if i == bad && j == bad {
                    -1e3
                } else {
                    m[(i, j)]
                }
            });
            // The pivots before it are those of a positive definite matrix; its own is
            // at most the entry itself.
            let err = ArrowLdl::new(&shape).factor(&a).unwrap_err();
            assert_eq!(err.pivot, bad, "the failing coordinate");
            assert!(err.value <= -1e3, "pivot {bad}: {err:?}");
        }
        let mut a = ArrowMatrix::new(&shape);
        a.load(|i, j| {
            if i == 1 && j == 1 {
                f64::NAN
            } else {
                m[(i, j)]
            }
        });
        assert!(matches!(
            ArrowLdl::new(&shape).factor(&a),
            Err(NotPositiveDefinite { pivot: 1, value }) if value.is_nan()
        ));
        let mut a = ArrowMatrix::new(&ArrowShape::hermite(8, 0, 3));
        a.add(6, 0, 1.0);
        assert!(!a.has_outside(), "a border entry");
        a.add(5, 0, 1.0);
        assert!(a.has_outside(), "outside the band");
    }
}
