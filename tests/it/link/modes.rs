//! Modal analysis of the uniform link checked against analytic facts: the roots of the
//! frequency equations (30-digit reference values), orthonormality by quadrature, the closed
//! form of gamma, completeness of `x` and the limits of the hub-inertia modes.
// Reference values are quoted with all the digits of their source.
#![allow(clippy::excessive_precision)]

use flexlink::link::{
    clamped_free_beta_l, clamped_free_modes, gauss_legendre, hub_modes, integrate,
    pinned_free_beta_l, Link, LinkError,
};

/// Roots of `cos x cosh x = -1`, computed with mpmath at 40 digits (`findroot` of
/// `cos(x) + sech(x)` from `(2k-1) pi / 2`).
const CLAMPED_FREE: [f64; 20] = [
    1.875_104_068_711_961_2,
    4.694_091_132_974_174_6,
    7.854_757_438_237_612_6,
    10.995_540_734_875_467,
    14.137_168_391_046_471,
    17.278_759_532_088_236,
    20.420_352_251_041_251,
    23.561_944_901_806_444,
    26.703_537_555_518_299,
    29.845_130_209_102_817,
    32.986_722_862_692_838,
    36.128_315_516_282_622,
    39.269_908_169_872_415,
    42.411_500_823_462_209,
    45.553_093_477_052_002,
    48.694_686_130_641_795,
    51.836_278_784_231_588,
    54.977_871_437_821_382,
    58.119_464_091_411_175,
    61.261_056_745_000_968,
];

/// Roots of `tan x = tanh x` (pinned-free), mpmath at 40 digits.
const PINNED_FREE: [f64; 5] = [
    3.926_602_312_047_918_8,
    7.068_582_745_628_732_1,
    10.210_176_122_813_031,
    13.351_768_777_754_093,
    16.493_361_431_346_41,
];

#[test]
fn clamped_free_roots_match_reference_to_1e_12() {
    for (k, &r) in CLAMPED_FREE.iter().enumerate() {
        let bl = clamped_free_beta_l(k + 1);
        assert!((bl - r).abs() < 1e-12, "mode {}: {bl} vs {r}", k + 1);
    }
}

/// The n-point rule integrates `x^(2n-1)` exactly.
#[test]
fn gauss_legendre_degree_of_exactness() {
    for n in [3usize, 8, 24] {
        let rule = gauss_legendre(n);
        let exact = |p: i32| {
            if p % 2 == 0 {
                2.0 / (p as f64 + 1.0)
            } else {
                0.0
            }
        };
        for p in 0..(2 * n as i32) {
            let q: f64 = rule.iter().map(|(x, w)| w * x.powi(p)).sum();
            assert!((q - exact(p)).abs() < 1e-14, "n {n}, p {p}: {q}");
        }
    }
    // Three points miss x^6: 2 (5/9) (3/5)^3 = 0.24 instead of 2/7.
    let q: f64 = gauss_legendre(3).iter().map(|(x, w)| w * x.powi(6)).sum();
    assert!((q - 0.24).abs() < 1e-15);
}

#[test]
fn pinned_free_roots_match_reference() {
    for (k, &r) in PINNED_FREE.iter().enumerate() {
        assert!((pinned_free_beta_l(k + 1) - r).abs() < 1e-12);
    }
}

/// Gram matrix of 20 modes by 40 panels of 24-point Gauss-Legendre on a 0.7 m link.
#[test]
fn twenty_modes_are_orthonormal_to_1e_10() {
    let l = 0.7;
    let modes = clamped_free_modes(l, 20).unwrap();
    let rule = gauss_legendre(24);
    for i in 0..20 {
        for j in 0..=i {
            let g = integrate(&rule, 0.0, l, 40, |x| modes[i].phi(x) * modes[j].phi(x));
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!(
                (g - expect).abs() < 1e-10,
                "<phi_{}, phi_{}> = {g}",
                i + 1,
                j + 1
            );
        }
    }
}

/// `int phi_i'' phi_j'' = beta^4 delta_ij` (the stiffness is diagonal) and the boundary
/// conditions `phi(0) = phi'(0) = phi''(l) = phi'''(l) = 0` hold for high modes.
#[test]
fn curvatures_are_orthogonal_and_boundary_conditions_hold() {
    let l = 1.3;
    let modes = clamped_free_modes(l, 20).unwrap();
    let rule = gauss_legendre(24);
    for i in 0..20 {
        let b4 = modes[i].beta.powi(4);
        for j in 0..=i {
            let g = integrate(&rule, 0.0, l, 40, |x| {
                modes[i].derivative(x, 2) * modes[j].derivative(x, 2)
            }) / b4;
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!((g - expect).abs() < 1e-10, "({i},{j}): {g}");
        }
        let m = &modes[i];
        let b = m.beta;
        assert!(m.phi(0.0).abs() < 1e-13);
        assert!((m.derivative(0.0, 1) / b).abs() < 1e-13);
        assert!((m.derivative(l, 2) / b.powi(2)).abs() < 1e-12);
        assert!((m.derivative(l, 3) / b.powi(3)).abs() < 1e-12);
    }
}

/// The shape satisfies `phi'''' = beta^4 phi` (checked by a finite difference of `phi''`).
#[test]
fn shape_solves_the_fourth_order_equation() {
    let l = 1.0;
    let m = &clamped_free_modes(l, 6).unwrap()[5];
    let h = 1e-3;
    for &x in &[0.2, 0.5, 0.8] {
        let fd =
            (m.derivative(x + h, 2) - 2.0 * m.derivative(x, 2) + m.derivative(x - h, 2)) / (h * h);
        let rel = (fd - m.beta.powi(4) * m.phi(x)).abs() / m.beta.powi(4);
        // Truncation error h^2/12 |phi| with |phi| < 2 / sqrt(l) for clamped-free modes.
        let bound = h * h * m.beta.powi(2) / 12.0 * 2.0 / l.sqrt();
        assert!(rel < bound, "x = {x}: rel {rel}, bound {bound}");
    }
}

#[test]
fn gamma_closed_form_matches_quadrature_and_completeness() {
    let l = 0.9;
    let modes = clamped_free_modes(l, 200).unwrap();
    let rule = gauss_legendre(24);
    for m in modes.iter().take(20) {
        let q = integrate(&rule, 0.0, l, 40, |x| x * m.phi(x));
        assert!((q - m.gamma()).abs() < 1e-12, "mode {}", m.index);
    }
    // sum gamma_k^2 -> l^3/3; the tail is 4 l^3 sum_{k>n} (beta_k l)^-4 with
    // beta_k l ~ (k - 1/2) pi, bounded by 4 l^3 / (3 pi^4 (n - 1)^3).
    for n in [5usize, 20, 200] {
        let s: f64 = modes.iter().take(n).map(|m| m.gamma().powi(2)).sum();
        let gap = l.powi(3) / 3.0 - s;
        let bound =
            4.0 * l.powi(3) / (3.0 * std::f64::consts::PI.powi(4) * ((n - 1) as f64).powi(3));
        assert!(
            gap > 0.0 && gap < bound,
            "n = {n}: gap {gap}, bound {bound}"
        );
    }
}

#[test]
fn clamped_free_frequency_formula() {
    // Aluminium strip 1 m x 50 mm x 3 mm.
    let link = Link::new(1.0, 7.875, 0.405).unwrap();
    let m = &clamped_free_modes(1.0, 1).unwrap()[0];
    let expect = 1.875_104_068_711_961_2f64.powi(2) * (7.875f64 / 0.405).sqrt();
    assert!((m.omega(&link) - expect).abs() < 1e-12 * expect);
}

fn link() -> Link {
    Link::new(0.8, 5.0, 0.6).unwrap()
}

#[test]
fn hub_modes_tend_to_clamped_free_and_pinned_free() {
    let link = link();
    let big = hub_modes(&link, 1e9, 10).unwrap();
    let zero = hub_modes(&link, 0.0, 10).unwrap();
    for k in 0..10 {
        assert!(
            (big[k].beta_l - CLAMPED_FREE[k]).abs() < 1e-8,
            "k {k}: {}",
            big[k].beta_l
        );
        if k < 5 {
            assert!((zero[k].beta_l - PINNED_FREE[k]).abs() < 1e-12);
        }
    }
    // In between, strictly inside the bracket and falling as the hub gets heavier.
    let ib = link.beam_inertia();
    let mut prev = zero.clone();
    for ih in [0.01 * ib, 0.3 * ib, 3.0 * ib, 100.0 * ib] {
        let m = hub_modes(&link, ih, 10).unwrap();
        for k in 0..10 {
            assert!(m[k].beta_l < prev[k].beta_l && m[k].beta_l > CLAMPED_FREE[k]);
        }
        prev = m;
    }
}

/// Hub modes solve their boundary-value problem, are orthonormal with the hub term included,
/// and are orthogonal to the rigid rotation `phi_0 = x` (which is what gamma = -I_h phi'(0) / rho_a says).
#[test]
fn hub_modes_satisfy_their_conditions() {
    let link = link();
    let l = link.length;
    let ih = 0.4 * link.beam_inertia();
    let r = ih / link.rho_a;
    let modes = hub_modes(&link, ih, 12).unwrap();
    let rule = gauss_legendre(24);
    for m in &modes {
        let b = m.beta;
        assert!(m.phi(0.0).abs() < 1e-12);
        let root = m.derivative(0.0, 2) + ih * b.powi(4) / link.rho_a * m.derivative(0.0, 1);
        assert!(root.abs() < 1e-10 * b.powi(2), "hub moment residual {root}");
        assert!((m.derivative(l, 2) / b.powi(2)).abs() < 1e-11);
        assert!((m.derivative(l, 3) / b.powi(3)).abs() < 1e-11);
        let g = integrate(&rule, 0.0, l, 40, |x| x * m.phi(x));
        assert!((g - m.gamma()).abs() < 1e-11);
        assert!((g + r * m.derivative(0.0, 1)).abs() < 1e-11);
    }
    for i in 0..modes.len() {
        for j in 0..=i {
            let g = integrate(&rule, 0.0, l, 40, |x| modes[i].phi(x) * modes[j].phi(x))
                + r * modes[i].derivative(0.0, 1) * modes[j].derivative(0.0, 1);
            let expect = if i == j { 1.0 } else { 0.0 };
            assert!((g - expect).abs() < 1e-10);
        }
    }
}

#[test]
fn bad_parameters_are_errors() {
    assert!(matches!(
        Link::new(-1.0, 1.0, 1.0),
        Err(LinkError::NotPositive { name: "length", .. })
    ));
    assert!(matches!(
        Link::new(1.0, f64::NAN, 1.0),
        Err(LinkError::NotPositive { name: "ei", .. })
    ));
    assert!(matches!(
        hub_modes(&link(), -1.0, 3),
        Err(LinkError::Negative { .. })
    ));
    assert!(matches!(
        clamped_free_modes(1.0, 0),
        Err(LinkError::Count { .. })
    ));
}
