//! HHT-alpha with error control on the eight-element slew (`scenarios/default_8_elements.toml`,
//! a compiled kernel): against a tight dopri5 reference it reaches the requested tolerance,
//! in fewer steps than the fixed step of the same accuracy.

use flexlink::simulate::{self, IntegratorSpec, Method, Report, Scenario};

fn slew(t_end: f64, integrator: IntegratorSpec) -> Report {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut s: Scenario =
        simulate::read_scenario(Some(&dir.join("default_8_elements.toml"))).unwrap();
    s.t_end = t_end;
    s.integrator = integrator;
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    assert!(r.evaluator.contains("beam_particle_8"), "{}", r.evaluator);
    r
}

fn spec(method: Method, rtol: Option<f64>, step: Option<f64>) -> IntegratorSpec {
    IntegratorSpec {
        method,
        rtol,
        atol: rtol.map(|r| 1e-2 * r),
        step,
        alpha: Some(-0.1),
        max_step: None,
        // The shipped scenario's Newton tolerances, for the fixed step.
        newton_rtol: rtol.is_none().then_some(1e-8),
        newton_atol: rtol.is_none().then_some(1e-10),
        finite_differences: false,
        dense_solve: false,
        velocity_error_per_step: false,
    }
}

/// The worst difference from the reference over the output grid, in the hub angle, the tip
/// deflection and the particle's position.
fn error(r: &Report, reference: &Report) -> f64 {
    let col = |r: &Report, name: &str| r.columns.iter().position(|c| c == name).unwrap();
    let mut worst: f64 = 0.0;
    assert_eq!(r.rows.len(), reference.rows.len());
    for name in ["theta", "tip_deflection", "u"] {
        let (i, j) = (col(r, name), col(reference, name));
        for (x, y) in r.rows.iter().zip(&reference.rows) {
            worst = worst.max((x[i] - y[j]).abs());
        }
    }
    worst
}

fn steps(r: &Report) -> u64 {
    r.stats.accepted + r.stats.rejected
}

/// The heaviest part is the reference: dopri5 resolves modes near 2e4 rad/s (55 000 steps).
#[test]
fn hht_with_error_control_beats_the_fixed_step_of_equal_accuracy_on_the_eight_element_slew() {
    // The first 0.1 s: the step torque rings the beam's modes while the slew starts.
    let t_end = 0.1;
    let reference = slew(t_end, spec(Method::Dopri5, Some(1e-11), None));
    let rtol = 1e-5;
    let adaptive = slew(t_end, spec(Method::Hht, Some(rtol), Some(1e-3)));
    let e = error(&adaptive, &reference);
    println!(
        "adaptive, rtol {rtol:e}: {} steps, error {e:.2e}",
        steps(&adaptive)
    );
    assert!(e < 10.0 * rtol, "error {e:e} at rtol {rtol:e}");
    assert!(adaptive.stats.rejected > 0, "the step adapted");
    // Fixed steps, halving: the error falls with the step, and the first one as accurate as
    // the adaptive run takes more steps than it.
    let mut previous = f64::INFINITY;
    for h in [1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5] {
        let fixed = slew(t_end, spec(Method::Hht, None, Some(h)));
        let e_fixed = error(&fixed, &reference);
        println!(
            "fixed h = {h:e}: {} steps, error {e_fixed:.2e}",
            steps(&fixed)
        );
        assert!(e_fixed < previous, "the error falls with the step");
        previous = e_fixed;
        if e_fixed <= e {
            assert!(
                steps(&fixed) > steps(&adaptive),
                "fixed h = {h} is as accurate in {} steps, adaptive {}",
                steps(&fixed),
                steps(&adaptive)
            );
            return;
        }
    }
    panic!("no fixed step tried is as accurate as the adaptive run");
}

/// `x'' = -x` as the integrators see it.
struct Oscillator;

impl flexlink::dynamics::SecondOrderSystem<nalgebra::Const<1>> for Oscillator {
    fn mass_and_force(
        &mut self,
        _: f64,
        q: &nalgebra::Vector1<f64>,
        _: &nalgebra::Vector1<f64>,
        mass: &mut nalgebra::Matrix1<f64>,
        force: &mut nalgebra::Vector1<f64>,
    ) -> Result<(), flexlink::dynamics::DynamicsError> {
        mass[0] = 1.0;
        force[0] = -q[0];
        Ok(())
    }

    fn acceleration(
        &mut self,
        _: f64,
        q: &nalgebra::Vector1<f64>,
        _: &nalgebra::Vector1<f64>,
        out: &mut nalgebra::Vector1<f64>,
    ) -> Result<(), flexlink::dynamics::DynamicsError> {
        out[0] = -q[0];
        Ok(())
    }
}

#[test]
fn hht_error_control_scales_with_the_tolerance_as_a_second_order_method() {
    use flexlink::integrate::{Hht, State, Stepper};
    use nalgebra::Vector1;
    // With the local error of q held to the tolerance per step (O(h^3)), the global error of a
    // second-order method goes as tol^(2/3) and the number of steps as tol^(-1/3): a hundred
    // times tighter gives about 21.5 times the accuracy and 4.6 times the steps.
    let mut results = Vec::new();
    for rtol in [1e-4, 1e-6, 1e-8] {
        let start = State::new(0.0, Vector1::new(1.0), Vector1::new(0.0));
        let mut hht = Hht::new(start, 1e-3, -0.05, 1e-12, 1e-14)
            .unwrap()
            .with_error_control(rtol, rtol, f64::INFINITY)
            .unwrap();
        let mut worst: f64 = 0.0;
        while hht.state().t < 20.0 {
            hht.step(&mut Oscillator, 20.0).unwrap();
            let s = hht.state();
            worst = worst.max((s.q[0] - s.t.cos()).abs());
        }
        let steps = hht.stats().accepted + hht.stats().rejected;
        println!("rtol {rtol:e}: {steps} steps, worst error {worst:.2e}");
        results.push((steps as f64, worst));
    }
    for w in results.windows(2) {
        let (accuracy, work) = (w[0].1 / w[1].1, w[1].0 / w[0].0);
        assert!(
            (10.0..50.0).contains(&accuracy),
            "accuracy ratio {accuracy}"
        );
        assert!((3.0..7.0).contains(&work), "work ratio {work}");
    }
}
