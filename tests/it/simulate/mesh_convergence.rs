//! The N-element Hermite beam against the continuous cantilever: clamped-free frequencies
//! `omega_k = (beta_k l)^2 sqrt(EI / (rho A l^4))` with `beta l = 1.8751, 4.6941, 7.8548`.

use flexlink::codegen::EquationsOfMotion;
use flexlink::eigen::small_oscillations;
use flexlink::link::clamped_free_beta_l;

/// A rotating beam of `n` elements carrying a particle; hub and particle frozen. With
/// `stiffening`, the axial foreshortening of the beam, `s(x) = 1/2 int_0^x w'^2`, enters the
/// kinetic energy to second order as `-1/4 rho_a theta'^2 int (l^2 - x^2) w'^2 dx`.
fn beam_with(n: usize, stiffening: bool) -> EquationsOfMotion {
    let extra = if stiffening {
        " - integral(1/4*rho_a*theta_dot^2*(l^2 - x^2)*d(w, x)^2)"
    } else {
        ""
    };
    let text = format!(
        "model mesh; param rho_a; param ei; param l; param m;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta;
         let p = rot(theta) * [x, w];
         let particle = at(p, x, u);
         kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle)){extra};
         potential = integral(1/2*ei*d(w, x, 2)^2);"
    );
    EquationsOfMotion::from_source(&text).unwrap()
}

fn frequencies(n: usize, theta_dot: f64, mass: f64) -> Vec<f64> {
    frequencies_with(n, theta_dot, mass, false)
}

fn frequencies_with(n: usize, theta_dot: f64, mass: f64, stiffening: bool) -> Vec<f64> {
    let eom = beam_with(n, stiffening);
    let env = |name: &str| {
        Some(match name {
            "rho_a" | "ei" | "l" => 1.0,
            "m" => mass,
            "u" => 0.5,
            "theta_dot" => theta_dot,
            _ => 0.0,
        })
    };
    let freeze = vec!["u".to_string(), "theta".to_string()];
    small_oscillations(&eom, &env, &freeze)
        .unwrap()
        .modes
        .iter()
        .map(|m| m.omega().expect("every mode stable"))
        .collect()
}

#[test]
fn frequencies_converge_to_the_clamped_free_beam_at_fourth_order() {
    let exact: Vec<f64> = (1..=3).map(|k| clamped_free_beta_l(k).powi(2)).collect();
    let errors: Vec<Vec<f64>> = [2usize, 4, 8]
        .iter()
        .map(|&n| {
            frequencies(n, 0.0, 0.0)
                .iter()
                .zip(&exact)
                .map(|(w, e)| (w - e) / e)
                .collect()
        })
        .collect();
    for k in 0..3 {
        // Rayleigh-Ritz: frequencies converge from above.
        assert!(
            errors.iter().all(|e| e[k] > 0.0),
            "mode {}: {errors:?}",
            k + 1
        );
        // Cubic Hermite elements: frequency errors fall like h^4, a factor 16 per halving.
        let order = (errors[1][k] / errors[2][k]).log2();
        assert!(
            (3.5..4.5).contains(&order),
            "mode {}: observed order {order}",
            k + 1
        );
    }
    // Measured: 2.1e-6, 8.0e-5, 6.1e-4 at N = 8.
    assert!(errors[2].iter().all(|e| *e < 1e-3), "{errors:?}");
}

#[test]
fn one_element_gets_the_first_frequency_within_half_a_percent() {
    let w = frequencies(1, 0.0, 0.0);
    let exact = clamped_free_beta_l(1).powi(2);
    assert!(((w[0] - exact) / exact).abs() < 5e-3);
}

/// Without the axial foreshortening term the model has no centrifugal stiffening: a steady hub
/// rate only softens the beam (the `theta'^2 q` terms of r), unlike a real rotating blade.
#[test]
fn steady_rotation_softens_without_centrifugal_stiffening() {
    let rest = frequencies(4, 0.0, 0.0)[0];
    let spinning = frequencies(4, 1.0, 0.0)[0];
    // The softening term is -theta'^2 times the mass matrix of the elastic block, so the
    // eigenvalues shift by exactly -theta'^2.
    assert!(
        (spinning.powi(2) - (rest.powi(2) - 1.0)).abs() < 1e-9 * rest.powi(2),
        "{rest} {spinning}"
    );
}

/// With foreshortening, in-plane bending of a slowly spinning cantilever follows Southwell's
/// `omega^2 = omega_0^2 + (K - 1) theta'^2` with `K = 1.1933` for the first mode (the
/// first-order coefficient; at faster spin the mode shape changes and the rise is slower).
#[test]
fn foreshortening_gives_southwell_stiffening() {
    let rest = frequencies_with(8, 0.0, 0.0, true)[0];
    let spin = 0.05;
    let spinning = frequencies_with(8, spin, 0.0, true)[0];
    let coefficient = 1.0 + (spinning.powi(2) - rest.powi(2)) / spin.powi(2);
    assert!(
        (coefficient - 1.1933).abs() < 1e-3,
        "Southwell coefficient {coefficient}"
    );
}

#[test]
fn a_payload_lowers_the_frequencies() {
    let bare = frequencies(4, 0.0, 0.0);
    let loaded = frequencies(4, 0.0, 0.2);
    assert!(loaded[0] < bare[0] && loaded[1] < bare[1]);
}

#[test]
#[ignore = "convergence table: cargo test --release --test it mesh_convergence -- --ignored --nocapture"]
fn convergence_table() {
    let exact: Vec<f64> = (1..=3).map(|k| clamped_free_beta_l(k).powi(2)).collect();
    println!("| N | omega_1 | error | omega_2 | error | omega_3 | error |");
    println!("|---|---|---|---|---|---|---|");
    for n in [1usize, 2, 4, 8, 16, 32] {
        let w = frequencies(n, 0.0, 0.0);
        let cell = |k: usize| match w.get(k) {
            Some(x) => format!("{x:.6} | {:.2e}", (x - exact[k]) / exact[k]),
            None => "- | -".to_string(),
        };
        println!("| {n} | {} | {} | {} |", cell(0), cell(1), cell(2));
    }
    println!("exact: {exact:?}");
    println!("| theta_dot / omega_1 | omega_1(theta_dot) / omega_1(0) |");
    let rest = frequencies(8, 0.0, 0.0)[0];
    for ratio in [0.0, 0.25, 0.5, 0.75, 0.9] {
        let w = frequencies(8, ratio * rest, 0.0)[0];
        println!("| {ratio} | {:.6} |", w / rest);
    }
}
