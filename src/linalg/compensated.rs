//! Sums of products as accurate as if computed in twice the working precision, then rounded
//! once (Ogita, Rump and Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26, 2005:
//! `Dot2`), from error-free transformations: `a + b = s + e` and `a b = p + e` exactly.
//!
//! A fine mesh needs them in `K q`: the stiffness of an element grows as `1 / h^3`, the
//! coordinates are absolute, and the elastic force at a node is the difference of terms about
//! `|K| |q|` that cancel to the load. At 1024 elements `|K| |q|` is about `1e10` N against
//! loads of `5e-3` N, so a plain product leaves `eps |K| |q|` = `5e-6` N of rounding noise in
//! every row, which Newton's iterations cannot get below (docs/mesh.md, "Newton at 1024
//! elements"). Computed this way the error is `eps |K q| + eps^2 |K| |q|`.

/// A running sum `s + c` of terms and products, `c` collecting the rounding errors.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct CompensatedSum {
    sum: f64,
    error: f64,
}

impl CompensatedSum {
    /// A sum that starts at `value`.
    #[inline(always)]
    pub(crate) fn new(value: f64) -> CompensatedSum {
        CompensatedSum {
            sum: value,
            error: 0.0,
        }
    }

    /// Adds `a b`.
    #[inline(always)]
    pub(crate) fn add_product(&mut self, a: f64, b: f64) {
        let (p, pe) = two_product(a, b);
        let (s, se) = two_sum(self.sum, p);
        self.sum = s;
        self.error += pe + se;
    }

    /// The sum, rounded once.
    #[inline(always)]
    pub(crate) fn value(self) -> f64 {
        self.sum + self.error
    }
}

/// `a + b = s + e` exactly (Knuth's TwoSum, no branch).
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let z = s - a;
    (s, (a - (s - z)) + (b - z))
}

/// `a b = p + e` exactly (Dekker's TwoProduct with Veltkamp's splitting; no fused multiply-add,
/// which the baseline x86-64 target would call through libm), for `|a|, |b|` below `2^996`.
#[inline(always)]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, al * bl - (((p - ah * bh) - al * bh) - ah * bl))
}

/// `a = h + l` with `h` of 26 significant bits, so products of the halves are exact.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    const FACTOR: f64 = 134_217_729.0; // 2^27 + 1
    let c = FACTOR * a;
    let h = c - (c - a);
    (h, a - h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transformations_are_exact() {
        let (a, b) = (0.1_f64, 3.0_f64.sqrt());
        let (p, e) = two_product(a, b);
        assert_eq!(p, a * b);
        assert_eq!(e, a.mul_add(b, -p));
        let (s, e) = two_sum(1.0, 1e-17);
        assert_eq!((s, e), (1.0, 1e-17));
    }

    #[test]
    fn a_sum_that_cancels_keeps_its_small_remainder() {
        // 1e10 - 1e10 + 5e-3 in three products: a plain sum of them loses the remainder to
        // the rounding of 1e10 (about 2e-6).
        let big = 1.0e10 / 3.0;
        let mut s = CompensatedSum::new(5e-3);
        s.add_product(big, 3.0);
        s.add_product(-big, 3.0);
        assert_eq!(s.value(), 5e-3);
        let terms = [(2.4e11_f64, 0.0306562500012), (-2.4e11, 0.0306562500011)];
        let mut s = CompensatedSum::new(0.0);
        for (a, b) in terms {
            s.add_product(a, b);
        }
        let exact = 2.4e11 * (0.0306562500012 - 0.0306562500011);
        assert!((s.value() - exact).abs() <= 2.0 * f64::EPSILON * exact.abs());
        let plain = terms.iter().map(|(a, b)| a * b).sum::<f64>();
        assert!(
            (plain - exact).abs() > 1e-6 * exact.abs(),
            "{plain} {exact}"
        );
    }
}
