//! Strain gauges -> modal coordinates: `eps_i = c sum_j phi_j''(x_i) q_j`, solved in the least
//! squares sense through the SVD (never the normal equations, which square the condition).

use nalgebra::{DMatrix, DVector};

use super::modes::{clamped_free_modes, ClampedFreeMode};
use super::{finite, mode_count, non_negative, nonzero, positive, LinkError};

/// The estimate and the numbers that say how far to trust it.
#[derive(Debug, Clone)]
pub struct StrainEstimate {
    /// Modal coordinates `q_1..q_n` of the clamped-free modes, m^{3/2}.
    pub q: Vec<f64>,
    /// `s_max / s_min` of the strain matrix over its nonzero singular values.
    pub condition_number: f64,
    /// Numerical rank of the strain matrix.
    pub rank: usize,
    /// `|Phi q - eps|`, same unit as the strains.
    pub residual: f64,
    /// Tip deflection `w(l) = sum phi_j(l) q_j`, m.
    pub tip_deflection: f64,
    /// Standard deviation of `w(l)` for independent gauge noise of the given standard
    /// deviation: `sigma sqrt(phi(l)^T (Phi^T Phi)^+ phi(l))`.
    pub tip_std: Option<f64>,
    /// Whether the minimum-norm solution of an underdetermined system was returned.
    pub min_norm: bool,
}

/// The `m x n` matrix of `c phi_j''(x_i)` for the first `modes` clamped-free modes.
pub fn strain_matrix(
    length: f64,
    modes: usize,
    gauges: &[f64],
    surface: f64,
) -> Result<DMatrix<f64>, LinkError> {
    positive("length", length)?;
    mode_count("modes", modes)?;
    nonzero("c", surface)?;
    for &x in gauges {
        finite("gauges", x)?;
        if !(0.0..=length).contains(&x) {
            return Err(LinkError::GaugeOutside { value: x, length });
        }
    }
    let shapes = clamped_free_modes(length, modes)?;
    Ok(DMatrix::from_fn(gauges.len(), modes, |i, j| {
        surface * shapes[j].derivative(gauges[i], 2)
    }))
}

/// Least-squares modal coordinates from gauge strains. `m < n` gauges is an error unless
/// `min_norm` asks for the minimum-norm solution (which sets the unobserved combinations to 0).
pub fn estimate_modes(
    length: f64,
    modes: usize,
    gauges: &[f64],
    strains: &[f64],
    surface: f64,
    noise: Option<f64>,
    min_norm: bool,
) -> Result<StrainEstimate, LinkError> {
    if gauges.is_empty() || gauges.len() > super::MAX_MODES {
        return Err(LinkError::Count {
            name: "gauges",
            min: 1,
            max: super::MAX_MODES,
            value: gauges.len(),
        });
    }
    if strains.len() != gauges.len() {
        return Err(LinkError::StrainCount {
            strains: strains.len(),
            gauges: gauges.len(),
        });
    }
    for &e in strains {
        finite("strains", e)?;
    }
    if let Some(s) = noise {
        non_negative("noise", s)?;
    }
    let phi = strain_matrix(length, modes, gauges, surface)?;
    let m = gauges.len();
    if m < modes && !min_norm {
        return Err(LinkError::GaugesMissing {
            missing: modes - m,
            modes,
            gauges: m,
        });
    }
    let eps = DVector::from_column_slice(strains);
    let svd = phi.clone().svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        return Err(LinkError::RankDeficient { rank: 0, modes });
    };
    let sv = &svd.singular_values;
    let smax = sv.iter().copied().fold(0.0, f64::max);
    let tol = smax * f64::EPSILON * (m.max(modes) as f64);
    let rank = sv.iter().filter(|&&s| s > tol).count();
    if rank < modes && !min_norm {
        return Err(LinkError::RankDeficient { rank, modes });
    }
    let smin = sv
        .iter()
        .copied()
        .filter(|&s| s > tol)
        .fold(f64::INFINITY, f64::min);
    // q = V S^+ U^T eps over the nonzero singular values.
    let mut q = DVector::zeros(modes);
    let tip_row = DVector::from_iterator(
        modes,
        (1..=modes).map(|k| ClampedFreeMode::new(k, length).phi(length)),
    );
    let mut tip_var = 0.0;
    for i in 0..sv.len() {
        if sv[i] > tol {
            let vi = v_t.row(i).transpose();
            q += &vi * (u.column(i).dot(&eps) / sv[i]);
            tip_var += (vi.dot(&tip_row) / sv[i]).powi(2);
        }
    }
    let residual = (&phi * &q - &eps).norm();
    Ok(StrainEstimate {
        tip_deflection: tip_row.dot(&q),
        tip_std: noise.map(|s| s * tip_var.sqrt()),
        q: q.iter().copied().collect(),
        condition_number: if rank > 0 { smax / smin } else { f64::INFINITY },
        rank,
        residual,
        min_norm: m < modes || rank < modes,
    })
}
