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
mod product;
mod window;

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
