//! The n-mode assumed-modes link: mass and stiffness against the energy integrals, the exact
//! closed form against a direct solve, convergence to the hub-inertia modes, poles and zeros
//! against independent facts (clamped-free frequencies, continuous-beam zeros from mpmath).
// Reference values are quoted with all the digits of their source.
#![allow(clippy::excessive_precision)]

use flexlink::link::{
    gauss_legendre, hub_modes, integrate, interlacing_modes, one_mode_tip, passivity_thresholds,
    position_output_zeros, siso_zeros, AssumedModes, Link, LinkStateSpace, Output,
};
use nalgebra::{Complex, DMatrix, DVector};

/// Aluminium strip 1 m x 50 mm x 3 mm: EI = 70e9 * 0.05 * 0.003^3 / 12, rho A = 2700 * 1.5e-4.
fn link() -> Link {
    Link::new(1.0, 7.875, 0.405).unwrap()
}

const HUB: f64 = 0.05;

/// `M` and `K` from `T = 1/2 I_h q1'^2 + 1/2 int rho_a (x q1' + w')^2 dx` and
/// `V = 1/2 int EI w''^2 dx` by quadrature (no use of gamma's closed form or orthogonality).
#[test]
fn mass_and_stiffness_match_the_energy_integrals() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 6).unwrap();
    let rule = gauss_legendre(24);
    let n = 7;
    // Velocity field of coordinate i: x for the hub angle, phi_k for mode k.
    let field = |i: usize, x: f64, order: u32| -> f64 {
        if i == 0 {
            match order {
                0 => x,
                _ => 0.0,
            }
        } else {
            model.modes[i - 1].derivative(x, order)
        }
    };
    for i in 0..n {
        for j in 0..n {
            let m = integrate(&rule, 0.0, 1.0, 30, |x| {
                link.rho_a * field(i, x, 0) * field(j, x, 0)
            }) + if i == 0 && j == 0 { HUB } else { 0.0 };
            let k = if i == 0 || j == 0 {
                0.0
            } else {
                integrate(&rule, 0.0, 1.0, 30, |x| {
                    link.ei * field(i, x, 2) * field(j, x, 2)
                })
            };
            let (me, ke) = (model.mass[(i, j)], model.stiffness[(i, j)]);
            assert!(
                (m - me).abs() < 1e-11 * model.mass[(0, 0)],
                "M[{i},{j}] {m} vs {me}"
            );
            assert!(
                (k - ke).abs() < 1e-9 * model.stiffness[(n - 1, n - 1)],
                "K[{i},{j}] {k} vs {ke}"
            );
        }
    }
}

/// The closed-form accelerations with the exact denominator equal an LU solve of
/// `M q'' = e1 tau - K q`; the seed's `I_h` denominator does not, except as n grows.
#[test]
fn exact_closed_form_matches_direct_solve_and_seed_form_does_not() {
    let link = link();
    for n in [1usize, 2, 4] {
        let model = AssumedModes::new(&link, HUB, n).unwrap();
        let q: Vec<f64> = (0..=n).map(|i| 0.01 * (1.0 + i as f64).sin()).collect();
        let tau = 0.3;
        let mut rhs = DVector::zeros(n + 1);
        rhs[0] = tau;
        rhs -= &model.stiffness * DVector::from_column_slice(&q);
        let direct = model.mass.clone().lu().solve(&rhs).unwrap();
        let exact = model.accelerations(&q, tau, false);
        let seed = model.accelerations(&q, tau, true);
        let scale = direct.norm();
        for i in 0..=n {
            assert!((exact[i] - direct[i]).abs() < 1e-12 * scale);
        }
        let seed_gap = (seed[0] - direct[0]).abs() / direct[0].abs();
        // Relative error of q1'' equals (I_eff - I_h) / I_h = rho_a (l^3/3 - sum gamma^2) / I_h.
        let predicted = (model.effective_inertia() - HUB) / HUB;
        assert!(
            (seed_gap - predicted).abs() < 1e-9,
            "n = {n}: {seed_gap} vs {predicted}"
        );
    }
}

/// Rayleigh-Ritz: the n-mode frequencies are upper bounds of the link-on-hub frequencies and
/// fall monotonically to them as n grows.
#[test]
fn frequencies_converge_from_above_to_hub_modes() {
    let link = link();
    let hub: Vec<f64> = hub_modes(&link, HUB, 4)
        .unwrap()
        .iter()
        .map(|m| m.omega(&link))
        .collect();
    let mut prev = [f64::INFINITY; 4];
    for n in 4..=12 {
        let w = AssumedModes::new(&link, HUB, n)
            .unwrap()
            .natural_frequencies();
        for k in 0..4 {
            assert!(
                w[k] >= hub[k] * (1.0 - 1e-13),
                "n {n} k {k}: {} < {}",
                w[k],
                hub[k]
            );
            assert!(w[k] <= prev[k] * (1.0 + 1e-13));
            prev[k] = w[k];
        }
    }
    assert!(
        (prev[0] - hub[0]) / hub[0] < 1e-7,
        "{} vs {}",
        prev[0],
        hub[0]
    );
}

#[test]
fn state_matrix_has_the_model_poles_and_interleaved_layout() {
    let link = link();
    let ss = LinkStateSpace::new(AssumedModes::new(&link, HUB, 3).unwrap(), 0.1, 0.0015).unwrap();
    assert_eq!(ss.a.shape(), (8, 8));
    assert_eq!(ss.c.shape(), (4, 8));
    // Position rows integrate the rates: x'_{2i} = x_{2i+1}.
    for i in 0..4 {
        for j in 0..8 {
            assert_eq!(ss.a[(2 * i, j)], if j == 2 * i + 1 { 1.0 } else { 0.0 });
        }
    }
    let eig = ss.a.complex_eigenvalues();
    for (re, im) in ss.poles().into_iter().filter(|p| p.1 != 0.0) {
        let found = eig
            .iter()
            .any(|e| (e - Complex::new(re, im)).norm() < 1e-8 * im.abs());
        assert!(found, "pole {im}i not an eigenvalue of A");
    }
}

/// `c^T (M s^2 + K)^{-1} e1` by a direct complex solve: independent of the zero algorithm.
fn transfer(model: &AssumedModes, c: &DVector<f64>, s: Complex<f64>) -> Complex<f64> {
    let n = model.mode_count() + 1;
    let m = model.mass.map(|x| Complex::new(x, 0.0)) * (s * s)
        + model.stiffness.map(|x| Complex::new(x, 0.0));
    let mut e1 = DVector::from_element(n, Complex::new(0.0, 0.0));
    e1[0] = Complex::new(1.0, 0.0);
    let x = m.lu().solve(&e1).unwrap();
    c.map(|v| Complex::new(v, 0.0)).dot(&x)
}

#[test]
fn zeros_null_the_transfer_function() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 4).unwrap();
    let ss = LinkStateSpace::new(model.clone(), 0.1, 0.0015).unwrap();
    for out in Output::ALL {
        let c = ss.output_vector(out);
        let zs = position_output_zeros(&model, &c).unwrap();
        for s in zs.s.iter().filter(|s| s.norm() > 0.0) {
            let at = transfer(&model, &c, *s).norm();
            let near = transfer(&model, &c, *s * 1.05).norm();
            assert!(
                at < 1e-7 * near,
                "{}: |G({s})| = {at} vs {near}",
                out.name()
            );
        }
    }
}

/// With clamped-free assumed modes the zeros of tau -> q1 are exactly `+-i omega_k`.
#[test]
fn hub_angle_zeros_are_clamped_free_frequencies() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 5).unwrap();
    let ss = LinkStateSpace::new(model.clone(), 0.1, 0.0015).unwrap();
    let zs = position_output_zeros(&model, &ss.output_vector(Output::HubAngle)).unwrap();
    let mut mags = zs.imaginary_magnitudes().unwrap();
    mags.sort_by(f64::total_cmp);
    for (z, w) in mags.iter().zip(model.clamped_frequencies()) {
        assert!((z - w).abs() < 1e-10 * w, "{z} vs {w}");
    }
    assert!(zs.minimum_phase());
}

/// Cofactors of the first column of `M s^2 + K` do not contain `I_h`: zeros do not move with it.
#[test]
fn zeros_do_not_depend_on_hub_inertia() {
    let link = link();
    let a = AssumedModes::new(&link, 0.01, 4).unwrap();
    let b = a.with_hub_inertia(2.0).unwrap();
    let c = LinkStateSpace::new(a.clone(), 0.2, 0.001)
        .unwrap()
        .output_vector(Output::Tip);
    let mut za = position_output_zeros(&a, &c).unwrap().z;
    let mut zb = position_output_zeros(&b, &c).unwrap().z;
    za.sort_by(|x, y| x.re.total_cmp(&y.re));
    zb.sort_by(|x, y| x.re.total_cmp(&y.re));
    for (x, y) in za.iter().zip(&zb) {
        assert!((x - y).norm() < 1e-8 * x.norm());
    }
}

/// The tip output is non-minimum phase: a real pair `+-sigma` whose value tends to the
/// continuous beam's, `(beta l)^4 = -125.140975435108` (roots of the determinant of
/// `u(0) = u(l) = u''(l) = u'''(l) = 0`, mpmath), `sigma^2 = 125.14.. EI / (rho_a l^4)`.
#[test]
fn tip_output_has_real_nonminimum_phase_zeros() {
    let link = link();
    let exact = 125.140_975_435_108_15 * link.ei / link.rho_a;
    let mut errors = Vec::new();
    for n in [3usize, 10] {
        let model = AssumedModes::new(&link, HUB, n).unwrap();
        let c = LinkStateSpace::new(model.clone(), 0.1, 0.0015)
            .unwrap()
            .output_vector(Output::Tip);
        let zs = position_output_zeros(&model, &c).unwrap();
        assert!(!zs.minimum_phase());
        let smallest_real =
            zs.z.iter()
                .filter(|z| z.im == 0.0 && z.re > 0.0)
                .map(|z| z.re)
                .fold(f64::INFINITY, f64::min);
        // Symmetric pair in s.
        let r = smallest_real.sqrt();
        assert!(zs
            .s
            .iter()
            .any(|s| (s.re - r).abs() < 1e-12 * r && s.im == 0.0));
        assert!(zs
            .s
            .iter()
            .any(|s| (s.re + r).abs() < 1e-12 * r && s.im == 0.0));
        errors.push((smallest_real - exact).abs() / exact);
    }
    assert!(errors[1] < errors[0] && errors[1] < 1e-3, "{errors:?}");
}

/// Zeros of tau -> y_r tend to the continuous ones: `beta l` roots of the determinant of
/// `u(0) = 0, u''(l) = u'''(l) = 0, 2 l u'(0) - u(l) = 0` (mpmath): 1.55118.., 4.79848.., 7.79053..
#[test]
fn reflected_tip_zeros_are_imaginary_and_converge() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 12).unwrap();
    let c = LinkStateSpace::new(model.clone(), 0.1, 0.0015)
        .unwrap()
        .output_vector(Output::ReflectedTip);
    let zs = position_output_zeros(&model, &c).unwrap();
    assert!(zs.minimum_phase());
    let mags = zs.imaginary_magnitudes().unwrap();
    let cont = [
        1.551_180_999_685_185,
        4.798_486_181_655_296_6,
        7.790_532_908_578_578,
    ];
    for (z, bl) in mags.iter().zip(cont) {
        let expect = bl * bl * link.wave_coefficient();
        assert!((z - expect).abs() < 1e-4 * expect, "{z} vs {expect}");
    }
    // Positive high-frequency gain c^T M^{-1} e1, needed with interlacing for passivity.
    assert!(c.dot(&model.input_direction()) > 0.0);
}

/// Passivity threshold of tau -> y_r: the hub inertia at which the k-th pole crosses the
/// k-th zero; for the continuum `eta = -(sin L cosh L - sinh L cos L) / (L^3 (1 + cos L cosh L))`
/// at the zero's `L = beta l`: eta_2 = 0.0955895614623460, eta_4 = 0.0171330620651534 (mpmath);
/// modes 1, 3 and 5 interlace for every hub (their zeros lie below the clamped-free roots).
#[test]
fn passivity_thresholds_match_the_continuum() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 10).unwrap();
    let c = LinkStateSpace::new(model.clone(), 0.1, 0.0015)
        .unwrap()
        .output_vector(Output::ReflectedTip);
    let t = passivity_thresholds(&model, &c).unwrap();
    let scale = link.rho_a * link.length.powi(3);
    assert_eq!(t[0], Some(f64::INFINITY));
    let t2 = t[1].unwrap();
    assert!(
        (t2 / scale - 0.095_589_561_462_346_01).abs() < 1e-4 * 0.0956,
        "{}",
        t2 / scale
    );
    assert_eq!(t[2], t[1]);
    let t4 = t[3].unwrap();
    assert!(
        (t4 / scale - 0.017_133_062_065_153_39).abs() < 1e-3 * 0.0171,
        "{}",
        t4 / scale
    );
    // The pattern itself, just below and above the two-mode threshold.
    let zs = position_output_zeros(&model, &c).unwrap();
    let below = model
        .with_hub_inertia(0.99 * t2)
        .unwrap()
        .natural_frequencies();
    let above = model
        .with_hub_inertia(1.01 * t2)
        .unwrap()
        .natural_frequencies();
    assert!(interlacing_modes(&zs, &below) >= 2);
    assert_eq!(interlacing_modes(&zs, &above), 1);
}

#[test]
fn one_mode_tip_formula_is_exact_for_the_first_mode_only() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 2).unwrap();
    let ss = LinkStateSpace::new(model, 0.15, 0.0015).unwrap();
    let cq = ss.output_vector(Output::HubAngle);
    let ce = ss.output_vector(Output::Strain);
    let cy = ss.output_vector(Output::Tip);
    for (q, exact) in [
        (DVector::from_vec(vec![0.1, 0.02, 0.0]), true),
        (DVector::from_vec(vec![0.1, 0.02, 0.005]), false),
    ] {
        let y = cy.dot(&q);
        let est = one_mode_tip(1.0, cq.dot(&q), ce.dot(&q), 0.15, 0.0015).unwrap();
        assert_eq!((est - y).abs() < 1e-14, exact, "{est} vs {y}");
    }
}

/// Generic SISO zeros against a transfer function known in closed form:
/// `(s - 4)(s + 5) / ((s + 1)(s + 2)(s + 3))` in controllable canonical form.
#[test]
fn siso_zeros_of_a_known_transfer_function() {
    // Denominator s^3 + 6 s^2 + 11 s + 6, numerator s^2 + s - 20.
    let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -6.0, -11.0, -6.0]);
    let b = DVector::from_vec(vec![0.0, 0.0, 1.0]);
    let c = DVector::from_vec(vec![-20.0, 1.0, 1.0]);
    let mut z: Vec<f64> = siso_zeros(&a, &b, &c)
        .unwrap()
        .iter()
        .map(|z| z.re)
        .collect();
    z.sort_by(f64::total_cmp);
    assert!(
        (z[0] + 5.0).abs() < 1e-12 && (z[1] - 4.0).abs() < 1e-12,
        "{z:?}"
    );
    // Relative degree 3: no finite zeros; an output that never sees the input: none at all.
    let c3 = DVector::from_vec(vec![1.0, 0.0, 0.0]);
    assert!(siso_zeros(&a, &b, &c3).unwrap().is_empty());
    let a0 = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 2.0]);
    assert!(siso_zeros(
        &a0,
        &DVector::from_vec(vec![1.0, 0.0]),
        &DVector::from_vec(vec![0.0, 1.0])
    )
    .is_none());
}

/// The continuum has a whole sequence of real zero pairs for the tip (`u(0) = u(l) = u''(l)
/// = u'''(l) = 0` with `beta = kappa e^{i pi/4}`: 49.3285, 266.5669 rad/s for this link, mpmath)
/// and, for a gauge at `a = 0.1`, a real pair for the strain (`u(0) = u''(a) = u''(l) = u'''(l)
/// = 0`: 2176.0432 rad/s): both outputs are non-minimum phase beyond a frequency set by the
/// distance from the hub, the reflected tip is not.
#[test]
fn higher_real_zeros_of_tip_and_strain_match_the_continuum() {
    let link = link();
    let model = AssumedModes::new(&link, HUB, 40).unwrap();
    let ss = LinkStateSpace::new(model.clone(), 0.1, 0.0015).unwrap();
    let real_positive = |out: Output| -> Vec<f64> {
        let zs = position_output_zeros(&model, &ss.output_vector(out)).unwrap();
        let mut r: Vec<f64> =
            zs.s.iter()
                .filter(|s| s.im == 0.0 && s.re > 0.0)
                .map(|s| s.re)
                .collect();
        r.sort_by(f64::total_cmp);
        r
    };
    let tip = real_positive(Output::Tip);
    for (got, want) in tip
        .iter()
        .zip([49.328_457_755_858_81, 266.566_922_645_161_26])
    {
        assert!((got - want).abs() < 1e-3 * want, "tip zero {got} vs {want}");
    }
    let strain = real_positive(Output::Strain);
    let want = 2_176.043_231_992_29;
    assert!(
        (strain[0] - want).abs() < 1e-3 * want,
        "strain zero {} vs {want}",
        strain[0]
    );
}
