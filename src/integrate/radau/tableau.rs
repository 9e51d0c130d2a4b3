//! The coefficients of three-stage Radau IIA and RADAU5's transformation of them.

/// The method's coefficients: nodes, `A`, `A^2`, the transformation `T` that takes `A` to
/// `diag(l1, [[p, s], [-s, p]])`, its inverse, and the error weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tableau {
    pub(crate) c: [f64; 3],
    pub(crate) a: [[f64; 3]; 3],
    pub(crate) a2: [[f64; 3]; 3],
    pub(crate) t: [[f64; 3]; 3],
    pub(crate) ti: [[f64; 3]; 3],
    /// The real eigenvalue of `A` (`1 / gamma`).
    pub(crate) l_real: f64,
    /// The complex eigenvalue of `A` acting on `W2 + i W3`.
    pub(crate) l_complex: (f64, f64),
    /// RADAU5's `DD1..DD3`: `sum d_i Z_i / h` is the embedded formula's part.
    pub(crate) d: [f64; 3],
}

impl Tableau {
    // RADAU5's transformation, digits as published.
    #[allow(clippy::excessive_precision)]
    pub(crate) fn new() -> Tableau {
        let s6 = 6f64.sqrt();
        let a = [
            [
                (88.0 - 7.0 * s6) / 360.0,
                (296.0 - 169.0 * s6) / 1800.0,
                (-2.0 + 3.0 * s6) / 225.0,
            ],
            [
                (296.0 + 169.0 * s6) / 1800.0,
                (88.0 + 7.0 * s6) / 360.0,
                (-2.0 - 3.0 * s6) / 225.0,
            ],
            [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0],
        ];
        // RADAU5's transformation (T^-1 A^-1 T = [[gamma, 0, 0], [0, alpha, -beta],
        // [0, beta, alpha]]).
        let t = [
            [
                9.123_239_487_089_294_279_2e-2,
                -0.141_255_295_020_954_208_43,
                -3.002_919_410_514_742_449_2e-2,
            ],
            [
                0.241_717_932_707_107_018_96,
                0.204_129_352_293_799_931_99,
                0.382_942_112_757_261_937_79,
            ],
            [0.966_048_182_615_092_936_19, 1.0, 0.0],
        ];
        let ti = [
            [
                4.325_579_890_063_155_351,
                0.339_199_251_815_809_869_54,
                0.541_770_539_935_874_871_19,
            ],
            [
                -4.178_718_591_551_904_727_3,
                -0.327_682_820_761_062_387_08,
                0.476_623_554_500_550_451_96,
            ],
            [
                -0.502_872_634_945_786_875_95,
                2.571_926_949_855_605_429_2,
                -0.596_039_204_828_224_924_97,
            ],
        ];
        let mul = |x: &[[f64; 3]; 3], y: &[[f64; 3]; 3]| {
            let mut z = [[0.0; 3]; 3];
            for (i, row) in z.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = (0..3).map(|k| x[i][k] * y[k][j]).sum();
                }
            }
            z
        };
        let b = mul(&mul(&ti, &a), &t);
        Tableau {
            c: [(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0],
            a2: mul(&a, &a),
            a,
            t,
            ti,
            l_real: b[0][0],
            l_complex: (b[1][1], b[2][1]),
            d: [
                -(13.0 + 7.0 * s6) / 3.0,
                (-13.0 + 7.0 * s6) / 3.0,
                -1.0 / 3.0,
            ],
        }
    }

    /// `T^-1 A T`, which the transformation makes block diagonal (for tests).
    #[cfg(test)]
    pub(crate) fn transformed(&self) -> [[f64; 3]; 3] {
        let mut z = [[0.0; 3]; 3];
        for (i, row) in z.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                for k in 0..3 {
                    for l in 0..3 {
                        *v += self.ti[i][k] * self.a[k][l] * self.t[l][j];
                    }
                }
            }
        }
        z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transformation_splits_a_into_a_real_and_a_complex_eigenvalue() {
        let tab = Tableau::new();
        let b = tab.transformed();
        let off = [
            b[0][1],
            b[0][2],
            b[1][0],
            b[2][0],
            b[1][1] - b[2][2],
            b[1][2] + b[2][1],
        ];
        assert!(off.iter().all(|x| x.abs() < 1e-14), "T^-1 A T = {b:?}");
        // The eigenvalues of A^-1: gamma = 3.6378..., alpha +- i beta = 2.6811 +- 3.0504 i.
        let gamma = 1.0 / tab.l_real;
        let (lr, li) = tab.l_complex;
        let d = lr * lr + li * li;
        assert!(
            (gamma - 3.637_834_252_744_496).abs() < 1e-13,
            "gamma {gamma}"
        );
        assert!(
            (lr / d - 2.681_082_873_627_752).abs() < 1e-13,
            "alpha {}",
            lr / d
        );
        assert!(
            ((li / d).abs() - 3.050_430_199_247_411).abs() < 1e-13,
            "beta {}",
            li / d
        );
        // Row sums of A are the nodes; A^2's are c^2 / 2 (the stages' q' and q).
        for i in 0..3 {
            let s: f64 = tab.a[i].iter().sum();
            let s2: f64 = tab.a2[i].iter().sum();
            assert!((s - tab.c[i]).abs() < 1e-15);
            assert!((s2 - tab.c[i] * tab.c[i] / 2.0).abs() < 1e-15);
        }
    }
}
