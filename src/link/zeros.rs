//! Transmission zeros of the single-input single-output channels `tau -> output`, minimum-phase
//! classification and the interlacing (passivity) test of `tau -> y_r`.
//!
//! Every output is a position `y = c^T q`, so `G(s) = c^T (M s^2 + K)^{-1} e1` is a function of
//! `z = s^2`: the zeros are found for the first-order system `(-M^{-1} K, M^{-1} e1, c^T)` in
//! `z` and mapped to `s = +-sqrt(z)`, which keeps the symmetric pairs exact.

use nalgebra::{Complex, DMatrix, DVector};

use super::assumed::{generalized_frequencies, AssumedModes};
use super::LinkError;

/// Zeros of one channel in `s`, each pair `+-sqrt(z)` listed once per sign.
#[derive(Debug, Clone)]
pub struct ZeroSet {
    /// Zeros in `z = s^2`.
    pub z: Vec<Complex<f64>>,
    /// Zeros in `s`, `2 len(z)` of them, sorted by magnitude then real part.
    pub s: Vec<Complex<f64>>,
}

impl ZeroSet {
    /// No zero in the open right half plane (zeros on the imaginary axis, as in any undamped
    /// model, count as minimum phase); "on the axis" means `|Re s| <= 1e-9 |s|`.
    pub fn minimum_phase(&self) -> bool {
        self.s.iter().all(|s| s.re <= 1e-9 * s.norm())
    }

    /// Magnitudes of the zeros if all lie on the imaginary axis (`z` real and negative).
    pub fn imaginary_magnitudes(&self) -> Option<Vec<f64>> {
        let mut out = Vec::with_capacity(self.z.len());
        for z in &self.z {
            if z.re < 0.0 && z.im.abs() <= 1e-9 * z.norm() {
                out.push((-z.re).sqrt());
            } else {
                return None;
            }
        }
        out.sort_by(f64::total_cmp);
        Some(out)
    }
}

/// Finite zeros of `c^T (sI - A)^{-1} b` via the zero dynamics: with relative degree `r`
/// (first nonzero Markov parameter `c A^{r-1} b`), the zeros are the eigenvalues of
/// `A - b c A^r / (c A^{r-1} b)` on the kernel of `[c; cA; ..; cA^{r-1}]`.
/// Returns `None` for an identically zero transfer function.
pub fn siso_zeros(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &DVector<f64>,
) -> Option<Vec<Complex<f64>>> {
    let n = a.nrows();
    let mut rows: Vec<DVector<f64>> = Vec::new();
    let mut ck = c.clone(); // (c A^{k})^T
    let anorm = a.norm().max(f64::MIN_POSITIVE);
    let mut r = 0;
    let mut markov = 0.0;
    for k in 0..n {
        rows.push(ck.clone());
        let m = ck.dot(b);
        // Relative size against the norms the product is built from.
        let scale = c.norm() * b.norm() * anorm.powi(k as i32);
        if m.abs() > 1e-11 * scale {
            r = k + 1;
            markov = m;
            break;
        }
        ck = a.transpose() * ck;
    }
    if r == 0 {
        return None;
    }
    if r == n {
        return Some(Vec::new());
    }
    let car = a.transpose() * &rows[r - 1]; // (c A^r)^T
    let f = a - b * car.transpose() / markov;
    // Orthonormal basis of the kernel of the observability rows.
    let mut o = DMatrix::zeros(r, n);
    for (i, row) in rows.iter().enumerate() {
        o.set_row(i, &row.transpose());
    }
    let svd = o.svd(false, true);
    let v_t = svd.v_t?;
    let mut proj = DMatrix::<f64>::identity(n, n);
    for i in 0..v_t.nrows() {
        let v = v_t.row(i).transpose();
        proj -= &v * v.transpose();
    }
    let eig = proj.symmetric_eigen();
    let mut basis = DMatrix::zeros(n, n - r);
    let mut col = 0;
    for i in 0..n {
        if eig.eigenvalues[i] > 0.5 && col < n - r {
            basis.set_column(col, &eig.eigenvectors.column(i));
            col += 1;
        }
    }
    let reduced = basis.transpose() * f * &basis;
    Some(reduced.complex_eigenvalues().iter().copied().collect())
}

/// Zeros of `tau -> out` for the n-mode model (independent of `I_h`: the cofactors of the
/// first column of `M s^2 + K` do not contain the hub entry).
pub fn position_output_zeros(
    model: &AssumedModes,
    out: &DVector<f64>,
) -> Result<ZeroSet, LinkError> {
    let minv_e1 = model.input_direction();
    let az = model.acceleration_matrix();
    let z = siso_zeros(&az, &minv_e1, out).ok_or(LinkError::ZeroTransfer { output: "output" })?;
    let mut s = Vec::with_capacity(2 * z.len());
    for zi in &z {
        // Real z gives an exact real or imaginary pair; complex z a quartet member.
        let root = if zi.im == 0.0 {
            if zi.re < 0.0 {
                Complex::new(0.0, (-zi.re).sqrt())
            } else {
                Complex::new(zi.re.sqrt(), 0.0)
            }
        } else {
            zi.sqrt()
        };
        s.push(root);
        s.push(Complex::new(0.0 - root.re, 0.0 - root.im));
    }
    s.sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(x.re.total_cmp(&y.re)));
    Ok(ZeroSet { z, s })
}

/// How many of the first modes interlace: the largest `k` with
/// `zeta_1 < Omega_1 < zeta_2 < .. < zeta_k < Omega_k (< zeta_{k+1} if it exists)`, where
/// `zeta` are the zero and `Omega` the pole magnitudes on the imaginary axis. Together with
/// the double pole at 0 and a positive high-frequency gain this is the pole-zero pattern of a
/// passive (positive-real) `tau -> y'` channel. 0 if the zeros are not all imaginary.
pub fn interlacing_modes(zeros: &ZeroSet, poles: &[f64]) -> usize {
    let Some(zeta) = zeros.imaginary_magnitudes() else {
        return 0;
    };
    let mut k = 0;
    for (j, &p) in poles.iter().enumerate() {
        let below = zeta.get(j).is_some_and(|&z| z < p);
        let above = zeta.get(j + 1).is_none_or(|&z| p < z);
        if below && above {
            k = j + 1;
        } else {
            break;
        }
    }
    k
}

/// For `k = 1..=n`, the largest hub inertia for which `tau -> y_r` interlaces over the first
/// `k` modes. The zeros do not move with `I_h`; the poles solve the secular equation
/// `I_h + I_b + rho_a sum_k gamma_k^2 W / (omega_k^2 - W) = 0` in `W = Omega^2` (the Schur
/// complement of `K - W M`) and fall as `I_h` grows, the j-th from `Omega_j(0)` towards
/// `omega_j`. So mode `j` interlaces for `I_h < t_j` with `t_j` the inertia that puts the
/// j-th pole on the j-th zero, read off the same equation at `W = zeta_j^2`, and the answer for
/// `k` is `min_{j<=k} t_j`. `None`: fails even at `I_h = 0`; `Some(f64::INFINITY)`: holds for
/// every hub (the zero lies below the clamped-free frequency `omega_j`).
pub fn passivity_thresholds(
    model: &AssumedModes,
    out: &DVector<f64>,
) -> Result<Vec<Option<f64>>, LinkError> {
    let zeros = position_output_zeros(model, out)?;
    let n = model.mode_count();
    let Some(zeta) = zeros.imaginary_magnitudes() else {
        return Ok(vec![None; n]);
    };
    let light = model.with_hub_inertia(0.0)?;
    let poles0 = generalized_frequencies(&light.mass, &light.stiffness);
    let omega = model.clamped_frequencies();
    let gamma = model.gammas();
    let ib = model.link.beam_inertia();
    let mut running = Some(f64::INFINITY);
    let mut out_list = Vec::with_capacity(n);
    for j in 0..n {
        let t = match (zeta.get(j), poles0.get(j)) {
            (Some(&z), Some(&p0)) if z < p0 && zeta.get(j + 1).is_none_or(|&z1| p0 < z1) => {
                if z <= omega[j] {
                    Some(f64::INFINITY)
                } else {
                    let w = z * z;
                    let s: f64 = gamma
                        .iter()
                        .zip(&omega)
                        .map(|(g, o)| g * g * w / (o * o - w))
                        .sum();
                    Some((-(ib + model.link.rho_a * s)).max(0.0))
                }
            }
            _ => None,
        };
        running = match (running, t) {
            (Some(a), Some(b)) => Some(a.min(b)),
            _ => None,
        };
        out_list.push(running);
    }
    Ok(out_list)
}
