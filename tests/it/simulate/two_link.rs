//! The two-link flexible arm and dissipation at run time: a damped run closes its energy
//! balance, the locked-joint arm has the frequencies of one uniform beam, and the arm hanging
//! at rest is a stable equilibrium with as many modes as coordinates.

use flexlink::eigen::small_oscillations;
use flexlink::simulate::{self, Scenario};
use flexlink_codegen::EquationsOfMotion;

fn model(path: &str) -> EquationsOfMotion {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render(&path, &text)))
}

/// A PD hub slew of a beam with Kelvin-Voigt damping and hub friction, started bent: the
/// energy the dissipation takes out is accounted for, so `E(t) - E(0) - W_in + W_diss` stays at
/// the integrator's accuracy while a large part of the energy is dissipated.
#[test]
fn a_damped_run_closes_its_energy_balance() {
    let text = r#"
model = "damped_beam.flex"
t_end = 2.0
output_interval = 0.01
[params]
rho_a = 0.5
ei = 4.0
c = 0.02
b = 0.05
l = 1.0
j_h = 0.1
[initial]
q3 = 0.02
[inputs]
tau = "2*(1 - theta) - 0.5*theta_dot"
[integrator]
method = "dopri5"
rtol = 1e-11
atol = 1e-13
"#;
    let base = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let s = Scenario::parse(text, "damped.toml", &base).unwrap_or_else(|e| panic!("{e}"));
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.error.is_none(), "{:?}", r.error);
    let scale = r
        .energy_initial
        .abs()
        .max(r.energy_final.abs())
        .max(r.input_work.abs());
    eprintln!(
        "E(0) = {:e}, E(t) = {:e}, input work = {:e}, dissipated = {:e}, balance error = {:e}",
        r.energy_initial, r.energy_final, r.input_work, r.dissipated, r.energy_balance_error
    );
    assert!(r.dissipated > 0.2 * scale, "{} of {scale}", r.dissipated);
    assert!(
        r.energy_balance_error.abs() < 1e-8 * scale,
        "balance error {:e} of {scale:e}",
        r.energy_balance_error
    );
    // The CSV column grows monotonically: dissipation only takes energy out.
    let col = r
        .columns
        .iter()
        .position(|c| c == "dissipated")
        .expect("column");
    assert!(r.rows.windows(2).all(|w| w[1][col] >= w[0][col] - 1e-15));
}

/// Joints locked at zero, no bodies, equal links of length 1/2: one clamped beam of length 1 in
/// four equal Hermite elements.
#[test]
fn locked_joint_frequencies_are_those_of_one_uniform_beam() {
    let arm = model("model/two_link_flexible.flex");
    let env = |name: &str| match name {
        "rho_a1" | "rho_a2" => Some(0.7),
        "ei1" | "ei2" => Some(3.0),
        "l1" | "l2" => Some(0.5),
        "j_h" | "m_j" | "j_j" | "m_p" | "j_p" | "g" => Some(0.0),
        _ => Some(0.0),
    };
    let freeze = ["theta1".to_string(), "theta2".to_string()];
    let arm = small_oscillations(&arm, &env, &freeze).expect("modes");
    let beam = EquationsOfMotion::from_source(
        "model beam; param rho_a; param ei; param l;
         space x in 0..l elements 4;
         field w = hermite(x, q);
         kinetic = integral(1/2*rho_a*dt(w)^2);
         potential = integral(1/2*ei*d(w, x, 2)^2);",
    )
    .expect("beam derives");
    let env = |name: &str| match name {
        "rho_a" => Some(0.7),
        "ei" => Some(3.0),
        "l" => Some(1.0),
        _ => Some(0.0),
    };
    let beam = small_oscillations(&beam, &env, &[]).expect("modes");
    assert_eq!(arm.modes.len(), 8);
    assert_eq!(beam.modes.len(), 8);
    for (a, b) in arm.modes.iter().zip(&beam.modes) {
        let (a, b) = (a.omega().expect("stable"), b.omega().expect("stable"));
        assert!((a - b).abs() <= 1e-9 * b, "{a} vs {b}");
    }
}

/// Hanging straight down at rest the arm is in equilibrium and every mode is stable: two
/// pendulum-like modes and eight elastic ones.
#[test]
fn the_hanging_arm_is_a_stable_equilibrium() {
    let arm = model("model/two_link_flexible.flex");
    let env = |name: &str| match name {
        "rho_a1" => Some(1.0),
        "ei1" => Some(20.0),
        "l1" | "l2" => Some(0.5),
        "rho_a2" => Some(0.5),
        "ei2" => Some(5.0),
        "j_h" => Some(0.05),
        "m_j" => Some(0.5),
        "j_j" => Some(0.001),
        "m_p" => Some(0.2),
        "j_p" => Some(0.0005),
        "g" => Some(9.81),
        "theta1" => Some(-std::f64::consts::FRAC_PI_2),
        _ => Some(0.0),
    };
    let o = small_oscillations(&arm, &env, &[]).expect("modes");
    assert_eq!(o.modes.len(), 10);
    assert!(o.equilibrium_residual < 1e-12, "{}", o.equilibrium_residual);
    assert!(o.modes.iter().all(|m| m.eigenvalue > 0.0), "{:?}", o.modes);
}
