//! The integrators against independent physics: analytic solutions, conserved quantities,
//! convergence orders on step halving, and vibration frequencies from the eigenvalues of (K, M).

use super::models;

use flexlink::dynamics::{Dynamics, DynamicsError, SecondOrderSystem, ZeroInputs};
use flexlink::integrate::{Dopri5, Hht, IntegrateError, Rk4, State, Stepper};
use flexlink::model::{Const, Model};
use models::{BeadBar, Blowup, Cantilever, Chain, ChainN, Pendulum};
use nalgebra::{SVector, Vector1, Vector2};

/// Steps `stepper` to `t_end` and returns the end state (shared with the Radau IIA tests).
pub(super) fn run<const N: usize, S: SecondOrderSystem<Const<N>>, I: Stepper<Const<N>>>(
    stepper: &mut I,
    sys: &mut S,
    t_end: f64,
) -> Result<State<Const<N>>, IntegrateError> {
    while stepper.state().t < t_end {
        stepper.step(sys, t_end)?;
    }
    Ok(*stepper.state())
}

/// The model's energy at `s` with its inputs at zero.
pub(super) fn energy<const N: usize, M: Model<Const<N>>>(model: &M, s: &State<Const<N>>) -> f64 {
    let mut e = flexlink::model::Evaluation::zeros();
    model
        .eval(&s.q, &s.qd, &vec![0.0; model.inputs().len()], &mut e)
        .unwrap();
    e.energy()
}

/// Bead on a massless bar (I = 0) with no inputs: no force acts on the bead, so it moves on a
/// straight line in the plane and `u = |p0 + v0 t|`, `theta = atan2` of that point.
fn free_bead_exact(t: f64) -> (f64, f64) {
    let (u0, ud0, th0, thd0): (f64, f64, f64, f64) = (0.5, 0.3, 0.2, 1.5);
    let p0 = Vector2::new(u0 * th0.cos(), u0 * th0.sin());
    let v0 = Vector2::new(
        ud0 * th0.cos() - u0 * thd0 * th0.sin(),
        ud0 * th0.sin() + u0 * thd0 * th0.cos(),
    );
    let p = p0 + v0 * t;
    (p.norm(), p.y.atan2(p.x))
}

fn free_bead_start() -> State<Const<2>> {
    State::new(0.0, Vector2::new(0.5, 0.2), Vector2::new(0.3, 1.5))
}

fn free_bead_error<I: Stepper<Const<2>>>(mut stepper: I, t_end: f64) -> f64 {
    let model = BeadBar::new(0.0, 0.7);
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let end = run(&mut stepper, &mut sys, t_end).unwrap();
    let (u, th) = free_bead_exact(t_end);
    (end.q[0] - u).abs().max((end.q[1] - th).abs())
}

fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn rk4_converges_with_order_four() {
    let errors: Vec<f64> = [0.1, 0.05, 0.025, 0.0125]
        .iter()
        .map(|&h| free_bead_error(Rk4::new(free_bead_start(), h).unwrap(), 2.0))
        .collect();
    let p = orders(&errors);
    eprintln!("errors {errors:?}, observed orders {p:.3?}");
    assert!(
        p.iter().all(|&p| (p - 4.0).abs() < 0.25),
        "errors {errors:?}, orders {p:?}"
    );
}

#[test]
fn dopri5_converges_with_order_five() {
    // The bead's straight-line motion has a tiny fifth-order error constant (observed orders
    // 7 -> 5.6 before round-off), so the order is measured on the chain's slow mode instead:
    // q(t) = q0 cos(w1 t) exactly.
    let chain = Chain::new(1.0, 1.0, 1.0, 2.0);
    let (m, k) = chain.mass_stiffness();
    let (w1, _, mode) = frequencies_2x2(m, k);
    let t_end = 10.0;
    let errors: Vec<f64> = [0.2, 0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let mut sys = Dynamics::new(&chain, ZeroInputs);
            let start = State::new(0.0, mode * 0.1, Vector2::zeros());
            let end = run(&mut Dopri5::fixed(start, h).unwrap(), &mut sys, t_end).unwrap();
            (end.q - mode * (0.1 * (w1 * t_end).cos())).amax()
        })
        .collect();
    let p = orders(&errors);
    eprintln!("errors {errors:?}, observed orders {p:.3?}");
    assert!(
        p.iter().all(|&p| (p - 5.0).abs() < 0.2),
        "errors {errors:?}, orders {p:?}"
    );
}

#[test]
fn hht_converges_with_order_two() {
    let errors: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| {
            free_bead_error(
                Hht::new(free_bead_start(), h, -0.1, 1e-13, 1e-15).unwrap(),
                1.0,
            )
        })
        .collect();
    let p = orders(&errors);
    eprintln!("errors {errors:?}, observed orders {p:.3?}");
    assert!(
        p.iter().all(|&p| (p - 2.0).abs() < 0.15),
        "errors {errors:?}, orders {p:?}"
    );
}

#[test]
fn dopri5_meets_its_tolerance_on_the_exact_solution() {
    for rtol in [1e-6, 1e-9, 1e-12] {
        let err = free_bead_error(
            Dopri5::new(free_bead_start(), rtol, rtol * 1e-2, None).unwrap(),
            2.0,
        );
        // Global error stays within a modest multiple of the local tolerance here.
        assert!(err < 50.0 * rtol, "rtol {rtol}: error {err}");
    }
}

#[test]
fn dense_output_matches_the_exact_solution_between_steps() {
    let model = BeadBar::new(0.0, 0.7);
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let mut dp = Dopri5::new(free_bead_start(), 1e-10, 1e-12, None).unwrap();
    let mut rk = Rk4::new(free_bead_start(), 0.01).unwrap();
    let mut worst_dp: f64 = 0.0;
    let mut worst_rk: f64 = 0.0;
    while dp.state().t < 2.0 {
        dp.step(&mut sys, 2.0).unwrap();
        for k in 1..4 {
            let t = dp.previous_time() + (dp.state().t - dp.previous_time()) * k as f64 / 4.0;
            let s = dp.interpolate(t);
            let (u, th) = free_bead_exact(t);
            worst_dp = worst_dp.max((s.q[0] - u).abs()).max((s.q[1] - th).abs());
        }
    }
    while rk.state().t < 2.0 {
        rk.step(&mut sys, 2.0).unwrap();
        let t = 0.5 * (rk.previous_time() + rk.state().t);
        let s = rk.interpolate(t);
        let (u, th) = free_bead_exact(t);
        worst_rk = worst_rk.max((s.q[0] - u).abs()).max((s.q[1] - th).abs());
    }
    assert!(dp.stats().accepted > 10);
    assert!(worst_dp < 1e-8, "dopri5 dense output error {worst_dp}");
    assert!(worst_rk < 1e-8, "rk4 dense output error {worst_rk}");
}

#[test]
fn energy_is_conserved_at_tight_tolerances() {
    // Large-amplitude pendulum: strongly nonlinear, conservative.
    let pendulum = Pendulum::new(0.8, 1.3, 9.81);
    let start = State::new(0.0, Vector1::new(2.5), Vector1::new(0.0));
    let e0 = energy(&pendulum, &start);
    let mut sys = Dynamics::new(&pendulum, ZeroInputs);
    let end = run(
        &mut Dopri5::new(start, 1e-13, 1e-15, None).unwrap(),
        &mut sys,
        20.0,
    )
    .unwrap();
    let rel = (energy(&pendulum, &end) - e0).abs() / e0.abs();
    assert!(rel < 1e-10, "dopri5 pendulum energy drift {rel:e}");
    let end = run(&mut Rk4::new(start, 1e-3).unwrap(), &mut sys, 20.0).unwrap();
    let rel = (energy(&pendulum, &end) - e0).abs() / e0.abs();
    assert!(rel < 1e-10, "rk4 pendulum energy drift {rel:e}");

    // The bead on a rotating bar with hub inertia: energy and angular momentum both conserved.
    let bar = BeadBar::new(0.05, 0.2);
    let start = State::new(0.0, Vector2::new(0.3, 0.0), Vector2::new(-0.1, 4.0));
    let e0 = energy(&bar, &start);
    let l0 = (0.05 + 0.2 * 0.09) * 4.0;
    let mut sys = Dynamics::new(&bar, ZeroInputs);
    let end = run(
        &mut Dopri5::new(start, 1e-13, 1e-15, None).unwrap(),
        &mut sys,
        1.0,
    )
    .unwrap();
    let rel = (energy(&bar, &end) - e0).abs() / e0;
    let l1 = (0.05 + 0.2 * end.q[0] * end.q[0]) * end.qd[1];
    assert!(
        end.q[0] > 0.5,
        "the bead should have moved outward: u = {}",
        end.q[0]
    );
    assert!(rel < 1e-10, "dopri5 bead energy drift {rel:e}");
    assert!(
        ((l1 - l0) / l0).abs() < 1e-10,
        "angular momentum drift {}",
        (l1 - l0) / l0
    );
}

/// Angular frequencies of `(K, M)` for 2x2 matrices from the characteristic quadratic
/// `det(K - w^2 M) = 0`, independent of any library eigen-solver.
pub(super) fn frequencies_2x2(
    m: nalgebra::Matrix2<f64>,
    k: nalgebra::Matrix2<f64>,
) -> (f64, f64, Vector2<f64>) {
    let a = m.determinant();
    let b = -(k[(0, 0)] * m[(1, 1)] + k[(1, 1)] * m[(0, 0)]
        - k[(0, 1)] * m[(1, 0)]
        - k[(1, 0)] * m[(0, 1)]);
    let c = k.determinant();
    let disc = (b * b - 4.0 * a * c).sqrt();
    let (l1, l2) = ((-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a));
    // Mode shape of the lower frequency: (K - l1 M) x = 0 from its first row.
    let r = k - m * l1;
    let mode = Vector2::new(-r[(0, 1)], r[(0, 0)]).normalize();
    (l1.sqrt(), l2.sqrt(), mode)
}

/// Period from the upward zero crossings of the first coordinate, found on dense output.
fn measured_period<I: Stepper<Const<2>>, S: SecondOrderSystem<Const<2>>>(
    mut st: I,
    sys: &mut S,
    t_end: f64,
    pick: Vector2<f64>,
) -> f64 {
    let mut crossings = Vec::new();
    let g = |s: &State<Const<2>>| s.q.dot(&pick);
    let mut prev = g(st.state());
    while st.state().t < t_end {
        st.step(sys, t_end).unwrap();
        let now = g(st.state());
        if prev < 0.0 && now >= 0.0 {
            let (mut a, mut b) = (st.previous_time(), st.state().t);
            for _ in 0..60 {
                let mid = 0.5 * (a + b);
                if g(&st.interpolate(mid)) < 0.0 {
                    a = mid
                } else {
                    b = mid
                }
            }
            crossings.push(0.5 * (a + b));
        }
        prev = now;
    }
    assert!(crossings.len() >= 3, "too few crossings: {crossings:?}");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

#[test]
fn clamped_beam_vibrates_at_the_eigenfrequency_of_k_and_m() {
    let (rho_a, ei, l) = (0.5, 20.0, 1.0);
    let beam = Cantilever::new(rho_a, ei, l);
    let (m, k) = beam.mass_stiffness();
    let (w1, w2, mode) = frequencies_2x2(m, k);
    // One cubic element overestimates the exact clamped-free 1.8751^2 = 3.516 by 0.5 %:
    // the textbook value for this element is 3.533.
    let scale = (ei / (rho_a * l.powi(4))).sqrt();
    assert!(
        (w1 / scale - 3.533).abs() < 1e-3,
        "w1 / scale = {}",
        w1 / scale
    );
    assert!(w2 > 5.0 * w1);
    let start = State::new(0.0, mode * 0.01, Vector2::zeros());
    let mut sys = Dynamics::new(&beam, ZeroInputs);
    let period = 2.0 * std::f64::consts::PI / w1;
    let pick = Vector2::new(1.0, 0.0);
    let p = measured_period(
        Dopri5::new(start, 1e-11, 1e-14, None).unwrap(),
        &mut sys,
        10.5 * period,
        pick,
    );
    assert!(
        (p - period).abs() / period < 1e-8,
        "dopri5 period {p} vs {period}"
    );
    let p = measured_period(
        Rk4::new(start, period / 200.0).unwrap(),
        &mut sys,
        10.5 * period,
        pick,
    );
    assert!(
        (p - period).abs() / period < 1e-8,
        "rk4 period {p} vs {period}"
    );
    // Trapezoidal rule (alpha = 0): period elongation (w h)^2 / 12 to leading order.
    let h = period / 400.0;
    let p = measured_period(
        Hht::new(start, h, 0.0, 1e-12, 1e-15).unwrap(),
        &mut sys,
        10.5 * period,
        pick,
    );
    let expected = period * (1.0 + (w1 * h).powi(2) / 12.0);
    assert!(
        (p - expected).abs() / period < 2e-6,
        "hht period {p} vs {expected} (exact {period})"
    );
}

#[test]
fn chain_eigenfrequency_under_hht_with_numerical_damping() {
    // A stiff two-mass chain: the second mode is 100x faster and unresolved by the step.
    let chain = Chain::new(1.0, 1.0, 1.0, 1e4);
    let (m, k) = chain.mass_stiffness();
    let (w1, w2, mode) = frequencies_2x2(m, k);
    assert!(w2 / w1 > 100.0);
    let period = 2.0 * std::f64::consts::PI / w1;
    let h = period / 200.0; // w2 h is about 4.4: far beyond explicit stability
    let ortho = Vector2::new(mode[1], -mode[0]);
    // Start in the slow mode with the fast one excited too.
    let start = State::new(0.0, mode * 0.1 + ortho * 1e-3, Vector2::zeros());
    let mut sys = Dynamics::new(&chain, ZeroInputs);
    let mut hht = Hht::new(start, h, -0.3, 1e-12, 1e-15).unwrap();
    run(&mut hht, &mut sys, 20.0 * period).unwrap();
    let fast = hht.state().q.dot(&ortho);
    assert!(fast.abs() < 1e-6, "fast mode not damped: {fast}");
    let slow = hht.state().q.dot(&mode);
    assert!(
        slow.is_finite() && (slow.abs() - 0.1).abs() < 0.01,
        "slow amplitude {slow}"
    );
    // Free vibration frequency of the slow mode under HHT, to its second-order accuracy.
    let p = measured_period(
        Hht::new(start, h, -0.05, 1e-12, 1e-15).unwrap(),
        &mut sys,
        10.5 * period,
        mode,
    );
    assert!((p - period).abs() / period < 1e-3, "period {p} vs {period}");
}

#[test]
fn hht_without_damping_conserves_linear_energy() {
    let beam = Cantilever::new(0.5, 20.0, 1.0);
    let start = State::new(0.0, Vector2::new(0.01, 0.02), Vector2::new(0.0, 0.1));
    let e0 = energy(&beam, &start);
    let mut sys = Dynamics::new(&beam, ZeroInputs);
    let end = run(
        &mut Hht::new(start, 1e-3, 0.0, 1e-13, 1e-16).unwrap(),
        &mut sys,
        3.0,
    )
    .unwrap();
    let rel = (energy(&beam, &end) - e0).abs() / e0;
    assert!(rel < 1e-10, "trapezoidal energy drift {rel:e}");
}

#[test]
fn singular_mass_matrix_is_an_error_naming_t_and_the_state() {
    // Zero bead mass on a bar without hub inertia: M = 0.
    let model = BeadBar::new(0.0, 0.0);
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let err = run(
        &mut Rk4::new(free_bead_start(), 0.01).unwrap(),
        &mut sys,
        1.0,
    )
    .unwrap_err();
    let text = err.to_string();
    assert!(
        matches!(
            err,
            // M = 0: the first pivot is zero, and the error keeps it.
            IntegrateError::Dynamics(DynamicsError::NotPositiveDefinite { pivot: 0, value, .. })
                if value == 0.0
        ),
        "{text}"
    );
    assert!(
        text.contains("t = 0") && text.contains("u = 0.5") && text.contains("theta_dot = 1.5"),
        "{text}"
    );
    let err = run(
        &mut Hht::new(free_bead_start(), 0.01, 0.0, 1e-10, 1e-12).unwrap(),
        &mut sys,
        1.0,
    )
    .unwrap_err();
    assert!(err.to_string().contains("not positive definite"), "{err}");
}

#[test]
fn finite_time_blowup_ends_in_step_underflow() {
    let model = Blowup::new();
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let start = State::new(0.0, Vector1::new(1.0), Vector1::new(1.0));
    let mut dp = Dopri5::new(start, 1e-8, 1e-10, None).unwrap();
    let err = run(&mut dp, &mut sys, 2.0).unwrap_err();
    match err {
        IntegrateError::StepUnderflow { t, .. } => assert!((t - 1.0).abs() < 1e-6, "t = {t}"),
        other => panic!("expected step underflow, got {other}"),
    }
    // RK4 marches on with its fixed step until the state is no longer finite.
    let err = run(&mut Rk4::new(start, 0.01).unwrap(), &mut sys, 2.0).unwrap_err();
    assert!(err.to_string().starts_with("non-finite"), "{err}");
}

#[test]
fn nan_state_and_bad_settings_are_errors() {
    let model = Pendulum::new(1.0, 1.0, 9.81);
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let start = State::new(0.0, Vector1::new(f64::NAN), Vector1::new(0.0));
    let err = Rk4::new(start, 0.1)
        .unwrap()
        .step(&mut sys, 1.0)
        .unwrap_err();
    assert!(
        err.to_string()
            .contains("non-finite state at t = 0: phi = NaN"),
        "{err}"
    );
    assert!(Rk4::<Const<1>>::new(start, 0.0).is_err());
    assert!(Dopri5::<Const<1>>::new(start, -1.0, 1e-9, None).is_err());
    assert!(Hht::<Const<1>>::new(start, 0.1, -0.5, 1e-9, 1e-9).is_err());
    let nan_input =
        |_: f64, _: &SVector<f64, 1>, _: &SVector<f64, 1>, out: &mut [f64]| out[0] = f64::NAN;
    let mut sys = Dynamics::new(&model, nan_input);
    let ok = State::new(0.0, Vector1::new(0.1), Vector1::new(0.0));
    let err = Rk4::new(ok, 0.1).unwrap().step(&mut sys, 1.0).unwrap_err();
    assert!(err.to_string().contains("non-finite input `tau`"), "{err}");
}

#[test]
fn input_power_integral_matches_the_energy_change() {
    // Pendulum driven by tau = 0.5 cos(2t): E(t) - E(0) = int tau phi' dt (trapezoid on fine
    // RK4 steps, independent of the method's own dense output).
    let model = Pendulum::new(1.0, 1.0, 9.81);
    let law = |t: f64, _: &SVector<f64, 1>, _: &SVector<f64, 1>, out: &mut [f64]| {
        out[0] = 0.5 * (2.0 * t).cos()
    };
    let mut sys = Dynamics::new(&model, law);
    let start = State::new(0.0, Vector1::new(0.3), Vector1::new(0.0));
    let mut rk = Rk4::new(start, 1e-4).unwrap();
    let mut work = 0.0;
    let mut p_prev = sys.input_power(0.0, &start.q, &start.qd).unwrap();
    while rk.state().t < 3.0 {
        rk.step(&mut sys, 3.0).unwrap();
        let s = *rk.state();
        let p = sys.input_power(s.t, &s.q, &s.qd).unwrap();
        work += 0.5 * (p + p_prev) * (s.t - rk.previous_time());
        p_prev = p;
    }
    let de = energy(&model, rk.state()) - energy(&model, &start);
    assert!(de.abs() > 0.01, "the torque should do work");
    assert!(
        (de - work).abs() < 1e-7,
        "energy change {de} vs work {work}"
    );
}

/// HHT-alpha steps over modes of `w h >> 1` without resolving them; its output between the step
/// ends must not make up energy in them. The Hermite interpolants did, through the step ends'
/// accelerations (quintic) or velocities (cubic) of the unresolved mode, by about `(w h)^2`;
/// the linear interpolant of `q` and `q'` stays within the ends' energies (docs/mesh.md,
/// "Newton at 1024 elements").
#[test]
fn hht_output_between_steps_makes_no_energy_in_unresolved_modes() {
    let chain = ChainN::<12>::new(1.0, 1e4);
    let h = 50.0 / chain.frequency(12);
    let start = State::new(
        0.0,
        chain.mode(1) * 0.01 + chain.mode(12) * 1e-3,
        SVector::zeros(),
    );
    let mut sys = Dynamics::new(&chain, ZeroInputs);
    // Undamped, so the fast mode keeps its energy at the step ends.
    let mut hht = Hht::new(start, h, 0.0, 1e-12, 1e-15).unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..40 {
        let (t0, e0) = (hht.state().t, energy(&chain, hht.state()));
        hht.step(&mut sys, 1e3).unwrap();
        let (t1, e1) = (hht.state().t, energy(&chain, hht.state()));
        for s in [0.25, 0.5, 0.75] {
            let e = energy(&chain, &hht.interpolate(t0 + s * (t1 - t0)));
            worst = worst.max(e / e0.max(e1));
        }
    }
    assert!(
        worst <= 1.0 + 1e-12,
        "output energy {worst} times the step ends'"
    );
}

#[test]
fn hht_runs_a_stiff_twelve_mass_chain_at_steps_where_rk4_explodes() {
    let chain = ChainN::<12>::new(1.0, 1e4);
    let (w1, w12) = (chain.frequency(1), chain.frequency(12));
    let h = 4.0 / w12; // w_max h = 4: beyond RK4's stability limit of about 2.8
    let start = State::new(
        0.0,
        chain.mode(1) * 0.01 + chain.mode(12) * 1e-4,
        SVector::zeros(),
    );
    let mut sys = Dynamics::new(&chain, ZeroInputs);
    let period = 2.0 * std::f64::consts::PI / w1;
    let rk = run(&mut Rk4::new(start, h).unwrap(), &mut sys, 20.0 * period);
    let blew_up = match rk {
        Err(_) => true,
        Ok(s) => s.q.amax() > 1.0,
    };
    assert!(blew_up, "rk4 should be unstable at w h = 4");
    let mut hht = Hht::new(start, h, -0.3, 1e-12, 1e-15).unwrap();
    let end = run(&mut hht, &mut sys, 20.0 * period).unwrap();
    // The slow mode keeps its amplitude (to the method's small damping at w1 h = 0.5), the
    // fastest is damped away.
    let project =
        |q: &SVector<f64, 12>, j: usize| q.dot(&chain.mode(j)) / chain.mode(j).norm_squared();
    let slow = (project(&end.q, 1).powi(2) + (project(&end.qd, 1) / w1).powi(2)).sqrt();
    assert!(
        (slow - 0.01).abs() < 0.01 * 0.05,
        "slow mode amplitude {slow}"
    );
    assert!(
        project(&end.q, 12).abs() < 1e-8,
        "fast mode {}",
        project(&end.q, 12)
    );
    // The slow mode's period against the analytic eigenfrequency, resolved with 100 steps a
    // period: HHT's period error (w1 h)^2 / 12 is then 3e-4.
    let mut probe = Hht::new(
        State::new(0.0, chain.mode(1) * 0.01, SVector::zeros()),
        period / 100.0,
        -0.05,
        1e-12,
        1e-15,
    )
    .unwrap();
    let mut crossings = Vec::new();
    let mut prev = probe.state().q[11];
    while probe.state().t < 10.5 * period {
        probe.step(&mut sys, 10.5 * period).unwrap();
        let now = probe.state().q[11];
        if prev > 0.0 && now <= 0.0 {
            let (mut a, mut b) = (probe.previous_time(), probe.state().t);
            for _ in 0..60 {
                let mid = 0.5 * (a + b);
                if probe.interpolate(mid).q[11] > 0.0 {
                    a = mid
                } else {
                    b = mid
                }
            }
            crossings.push(a);
        }
        prev = now;
    }
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    assert!(
        (measured - period).abs() / period < 1e-3,
        "period {measured} vs {period}"
    );
}
