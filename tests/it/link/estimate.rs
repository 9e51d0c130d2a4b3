//! Strain-gauge estimation checked against independent linear algebra (explicit normal
//! equations and pseudo-inverse formulas on well-conditioned cases) and exact recovery.

use flexlink::link::{clamped_free_modes, estimate_modes, strain_matrix, LinkError};
use nalgebra::{DMatrix, DVector};

const L: f64 = 0.9;
const C: f64 = 0.0015;

fn strains_of(q: &[f64], gauges: &[f64]) -> Vec<f64> {
    // Forward model from the mode shapes' curvature: eps = c sum phi_j''(x) q_j.
    let modes = clamped_free_modes(L, q.len()).unwrap();
    gauges
        .iter()
        .map(|&x| {
            C * modes
                .iter()
                .zip(q)
                .map(|(m, qj)| m.derivative(x, 2) * qj)
                .sum::<f64>()
        })
        .collect()
}

#[test]
fn square_system_recovers_the_coordinates_exactly() {
    let q = [2e-3, -4e-4, 1e-4];
    let gauges = [0.05, 0.3, 0.6];
    let est = estimate_modes(L, 3, &gauges, &strains_of(&q, &gauges), C, None, false).unwrap();
    for (a, b) in est.q.iter().zip(q) {
        assert!((a - b).abs() < 1e-12 * 2e-3, "{a} vs {b}");
    }
    assert!(est.residual < 1e-15);
    assert_eq!(est.rank, 3);
    let modes = clamped_free_modes(L, 3).unwrap();
    let tip: f64 = modes.iter().zip(q).map(|(m, qj)| m.phi(L) * qj).sum();
    assert!((est.tip_deflection - tip).abs() < 1e-12 * tip.abs());
}

#[test]
fn overdetermined_matches_normal_equations_and_noise_propagation() {
    let gauges = [0.02, 0.15, 0.3, 0.45, 0.6, 0.75];
    let mut eps = strains_of(&[1e-3, 2e-4], &gauges);
    let noise = [3e-7, -2e-7, 1e-7, 4e-7, -5e-7, 2e-7];
    for (e, n) in eps.iter_mut().zip(noise) {
        *e += n;
    }
    let sigma = 1e-6;
    let est = estimate_modes(L, 2, &gauges, &eps, C, Some(sigma), false).unwrap();
    let phi = strain_matrix(L, 2, &gauges, C).unwrap();
    let e = DVector::from_column_slice(&eps);
    let ntn = phi.transpose() * &phi;
    let inv = ntn.clone().try_inverse().unwrap();
    let q = &inv * phi.transpose() * &e;
    for i in 0..2 {
        assert!((est.q[i] - q[i]).abs() < 1e-9 * q[i].abs());
    }
    let r = (&phi * &q - &e).norm();
    assert!((est.residual - r).abs() < 1e-9 * r);
    let modes = clamped_free_modes(L, 2).unwrap();
    let t = DVector::from_iterator(2, modes.iter().map(|m| m.phi(L)));
    let std = sigma * (t.transpose() * &inv * &t)[(0, 0)].sqrt();
    assert!((est.tip_std.unwrap() - std).abs() < 1e-9 * std);
    // Condition number against the eigenvalues of Phi^T Phi.
    let ev = ntn.symmetric_eigenvalues();
    let cond = (ev.max() / ev.min()).sqrt();
    assert!((est.condition_number - cond).abs() < 1e-6 * cond);
}

#[test]
fn too_few_gauges_is_an_error_unless_min_norm_is_asked_for() {
    let gauges = [0.1, 0.5];
    let eps = [1e-4, -3e-5];
    let err = estimate_modes(L, 4, &gauges, &eps, C, None, false).unwrap_err();
    assert_eq!(
        err,
        LinkError::GaugesMissing {
            missing: 2,
            modes: 4,
            gauges: 2
        }
    );
    assert!(err
        .to_string()
        .starts_with("2 gauge(s) missing: 4 modes need at least 4 gauges, got 2"));
    let est = estimate_modes(L, 4, &gauges, &eps, C, Some(1e-6), true).unwrap();
    assert!(est.min_norm && est.rank == 2);
    // Minimum-norm solution Phi^T (Phi Phi^T)^{-1} eps.
    let phi = strain_matrix(L, 4, &gauges, C).unwrap();
    let e = DVector::from_column_slice(&eps);
    let q: DVector<f64> = phi.transpose() * (&phi * phi.transpose()).try_inverse().unwrap() * e;
    for i in 0..4 {
        assert!((est.q[i] - q[i]).abs() < 1e-9 * q.norm());
    }
    assert!(est.residual < 1e-15);
}

#[test]
fn degenerate_layouts_and_bad_input_are_errors() {
    // Same point twice: two equations, one of them redundant.
    let err = estimate_modes(L, 2, &[0.3, 0.3], &[1e-4, 1e-4], C, None, false).unwrap_err();
    assert_eq!(err, LinkError::RankDeficient { rank: 1, modes: 2 });
    // The free tip carries no strain: an all-zero row.
    let phi: DMatrix<f64> = strain_matrix(L, 3, &[L], C).unwrap();
    assert!(phi.iter().all(|v| v.abs() < 1e-12));
    assert!(matches!(
        estimate_modes(L, 1, &[1.2], &[0.0], C, None, false),
        Err(LinkError::GaugeOutside { .. })
    ));
    assert!(matches!(
        estimate_modes(L, 1, &[0.1, 0.2], &[0.0], C, None, false),
        Err(LinkError::StrainCount {
            strains: 1,
            gauges: 2
        })
    ));
    assert!(matches!(
        estimate_modes(L, 1, &[0.1], &[f64::NAN], C, None, false),
        Err(LinkError::NotFinite {
            name: "strains",
            ..
        })
    ));
    assert!(matches!(
        estimate_modes(L, 1, &[0.1], &[0.0], 0.0, None, false),
        Err(LinkError::Zero { name: "c", .. })
    ));
}

/// Monte Carlo check of the tip standard deviation: 4000 noisy strain sets (Box-Muller on a
/// fixed linear congruential sequence); the sample standard deviation of the estimated tip
/// has a relative standard error of `1 / sqrt(2 * 4000) = 1.1%`, so 5% is a 4.5-sigma bound.
#[test]
fn tip_standard_deviation_matches_monte_carlo() {
    let gauges = [0.05, 0.2, 0.4, 0.55];
    let clean = strains_of(&[1e-3, -3e-4, 5e-5], &gauges);
    let sigma = 2e-6;
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut uniform = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let reference = estimate_modes(L, 3, &gauges, &clean, C, Some(sigma), false).unwrap();
    let n = 4000;
    let (mut sum, mut sum2) = (0.0, 0.0);
    for _ in 0..n {
        let noisy: Vec<f64> = clean
            .iter()
            .map(|e| {
                let (u1, u2) = (uniform(), uniform());
                e + sigma * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
            })
            .collect();
        let t = estimate_modes(L, 3, &gauges, &noisy, C, None, false)
            .unwrap()
            .tip_deflection;
        sum += t;
        sum2 += t * t;
    }
    let mean = sum / n as f64;
    let std = (sum2 / n as f64 - mean * mean).sqrt();
    let predicted = reference.tip_std.unwrap();
    assert!(
        (std - predicted).abs() < 0.05 * predicted,
        "{std} vs {predicted}"
    );
}
