//! `model/flexible_link.flex`, derived symbolically, against the numerical assumed-modes model
//! of `flexlink::link` (two independent routes to the same finite-mode equations).

use flexlink::codegen::EquationsOfMotion;
use flexlink::link::{AssumedModes, Link};
use nalgebra::{DMatrix, DVector};

#[test]
fn derived_accelerations_match_the_closed_form_with_the_exact_denominator() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/model/flexible_link.flex"
    ))
    .unwrap();
    let eom = EquationsOfMotion::from_source(&text).unwrap();
    // An aluminium strip 1 m long: EI = 2.1 N m^2, rho A = 0.27 kg/m, hub 0.02 kg m^2.
    let link = Link::new(1.0, 2.1, 0.27).unwrap();
    let hub = 0.02;
    let assumed = AssumedModes::new(&link, hub, 2).unwrap();
    let (omega, gamma) = (assumed.clamped_frequencies(), assumed.gammas());
    let q = [0.3, 0.01, -0.004];
    let tau = 0.7;
    let value = |name: &str| -> Option<f64> {
        Some(match name {
            "i_h" => hub,
            "rho_a" => link.rho_a,
            "l" => link.length,
            "omega2" => omega[0],
            "omega3" => omega[1],
            "gamma2" => gamma[0],
            "gamma3" => gamma[1],
            "phi2_tip" | "phi3_tip" => 1.0,
            "q1" => q[0],
            "q2" => q[1],
            "q3" => q[2],
            "tau" => tau,
            _ if name.ends_with("_dot") => 0.0,
            _ => return None,
        })
    };
    let numeric = eom.evaluate(&value).unwrap();
    let m = DMatrix::from_fn(3, 3, |i, j| numeric.mass[i][j]);
    let k = DMatrix::from_fn(3, 3, |i, j| numeric.stiffness[i][j]);
    let force = DVector::from_column_slice(&numeric.rhs) - k * DVector::from_column_slice(&q);
    let qdd = m.cholesky().unwrap().solve(&force);
    let exact = assumed.accelerations(&q, tau, false);
    let seed = assumed.accelerations(&q, tau, true);
    for i in 0..3 {
        assert!(
            (qdd[i] - exact[i]).abs() <= 1e-12 * exact[i].abs().max(1.0),
            "q{}'': {} vs {}",
            i + 1,
            qdd[i],
            exact[i]
        );
    }
    // The seed's `I_h` denominator is exact only with infinitely many modes: with two modes the
    // true denominator `I_h + I_b - rho_a sum gamma_k^2` exceeds `I_h` by 2 % on this link.
    assert!(assumed.effective_inertia() > 1.01 * hub);
    assert!((seed[0] - exact[0]).abs() > 0.01 * exact[0].abs());
}
