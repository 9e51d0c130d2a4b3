//! Products of an arrow matrix with a vector in O(N): `K q` and `M x` of a mesh without
//! forming either, plainly, compensated ([`CompensatedSum`]) and in absolute value.

use super::{ldl, ArrowMatrix};
use crate::linalg::CompensatedSum;

impl ArrowMatrix {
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

#[cfg(test)]
mod tests {
    use super::super::tests::{arrow_spd, random};
    use crate::linalg::{ArrowMatrix, ArrowShape};
    use nalgebra::DVector;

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
}
