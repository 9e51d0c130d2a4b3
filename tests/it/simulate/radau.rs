//! Radau IIA against independent physics: its order on a linear oscillator, its energy
//! behaviour (never gaining energy on a conservative linear system, damping the unresolved
//! modes), and its agreement with dopri5 on a shipped mesh model.

use super::integrators::{energy, frequencies_2x2, run};
use super::models::{Chain, ChainN, Pendulum};

use std::path::Path;

use flexlink::dynamics::{Dynamics, DynamicsError, SecondOrderSystem, ZeroInputs};
use flexlink::integrate::{Radau, State, Stepper};
use flexlink::simulate;
use nalgebra::{Const, SMatrix, SVector, Vector1, Vector2};

#[test]
fn radau_converges_with_order_five_at_the_step_points() {
    // The chain's slow mode, q(t) = q0 cos(w1 t): the stiffly accurate end point of the
    // three-stage Radau IIA is of order 5, so halving the step divides the error by about 32.
    let chain = Chain::new(1.0, 1.0, 1.0, 2.0);
    let (m, k) = chain.mass_stiffness();
    let (w1, _, mode) = frequencies_2x2(m, k);
    let t_end = 10.0;
    let errors: Vec<f64> = [0.4, 0.2, 0.1]
        .iter()
        .map(|&h| {
            let mut sys = Dynamics::new(&chain, ZeroInputs);
            let start = State::new(0.0, mode * 0.1, Vector2::zeros());
            let end = run(&mut Radau::fixed(start, h).unwrap(), &mut sys, t_end).unwrap();
            (end.q - mode * (0.1 * (w1 * t_end).cos())).amax()
        })
        .collect();
    let ratios: Vec<f64> = errors.windows(2).map(|w| w[0] / w[1]).collect();
    eprintln!("errors {errors:?}, ratios {ratios:.2?}");
    assert!(
        ratios.iter().all(|&r| (26.0..40.0).contains(&r)),
        "errors {errors:?}, ratios {ratios:?}"
    );
}

#[test]
fn radau_dense_output_keeps_order_five_between_steps() {
    // The same oscillator read between the step points: the interpolant of `q` through `q`,
    // `q'`, `q''` at both ends of a step adds an error of order 6 to the end points' order 5,
    // so the worst error over a fine grid still falls about 32 times per halving.
    let chain = Chain::new(1.0, 1.0, 1.0, 2.0);
    let (m, k) = chain.mass_stiffness();
    let (w1, _, mode) = frequencies_2x2(m, k);
    let t_end = 10.0;
    let errors: Vec<[f64; 2]> = [0.4, 0.2, 0.1]
        .iter()
        .map(|&h| {
            let mut sys = Dynamics::new(&chain, ZeroInputs);
            let start = State::new(0.0, mode * 0.1, Vector2::zeros());
            let mut radau = Radau::fixed(start, h).unwrap();
            let mut out = start;
            let mut worst = [0.0f64; 2];
            let mut t = 0.0;
            while radau.state().t < t_end {
                radau.step(&mut sys, t_end).unwrap();
                while t <= radau.state().t {
                    radau.interpolate_into(t, &mut out);
                    let exact_q = mode * (0.1 * (w1 * t).cos());
                    let exact_v = mode * (-0.1 * w1 * (w1 * t).sin());
                    worst[0] = worst[0].max((out.q - exact_q).amax());
                    worst[1] = worst[1].max((out.qd - exact_v).amax());
                    t += 0.0137;
                }
            }
            worst
        })
        .collect();
    let ratios: Vec<[f64; 2]> = errors
        .windows(2)
        .map(|w| [w[0][0] / w[1][0], w[0][1] / w[1][1]])
        .collect();
    eprintln!("errors (q, q') {errors:?}, ratios {ratios:.2?}");
    assert!(
        ratios.iter().flatten().all(|&r| (26.0..40.0).contains(&r)),
        "errors {errors:?}, ratios {ratios:?}"
    );
}

#[test]
fn radau_meets_its_tolerance_on_a_large_amplitude_pendulum() {
    // Strongly nonlinear and conservative: the energy error follows the tolerance, and the
    // end state agrees with a tight run.
    let pendulum = Pendulum::new(0.8, 1.3, 9.81);
    let start = State::new(0.0, Vector1::new(2.5), Vector1::new(0.0));
    let e0 = energy(&pendulum, &start);
    let mut sys = Dynamics::new(&pendulum, ZeroInputs);
    let tight = run(
        &mut Radau::new(start, 1e-12, 1e-14, None).unwrap(),
        &mut sys,
        10.0,
    )
    .unwrap();
    let mut errors = Vec::new();
    for rtol in [1e-6, 1e-8, 1e-10] {
        let mut radau = Radau::new(start, rtol, 1e-2 * rtol, None).unwrap();
        let end = run(&mut radau, &mut sys, 10.0).unwrap();
        let drift = (energy(&pendulum, &end) - e0).abs() / e0.abs();
        let error = (end.q - tight.q)
            .amax()
            .max((end.qd - tight.qd).amax() / 5.0);
        let stats = radau.stats();
        eprintln!("rtol {rtol:e}: {stats:?}, error {error:e}, energy drift {drift:e}");
        // Every rejection has one cause.
        let causes = stats.rejections;
        assert_eq!(
            causes.error + causes.newton_diverged + causes.newton_slow + causes.singular,
            stats.rejected,
            "{stats:?}"
        );
        // Four swings of a global error that the local tolerance only bounds per step.
        assert!(
            error < 100.0 * rtol && drift < 10.0 * rtol,
            "rtol {rtol:e}: error {error:e}, drift {drift:e}"
        );
        errors.push(error);
    }
    // A hundredfold tighter tolerance buys at least twentyfold in the error.
    assert!(
        errors.windows(2).all(|w| w[1] * 20.0 < w[0]),
        "errors {errors:?}"
    );
}

#[test]
fn radau_never_gains_energy_and_damps_the_modes_it_steps_over() {
    // A stiff chain of twelve masses, undamped and linear: Radau IIA is algebraically stable,
    // so the energy can only fall (to round-off), and being L-stable it removes the fastest
    // mode at w h = 4 while the slow one (w h = 0.25) keeps its amplitude.
    let chain = ChainN::<12>::new(1.0, 1e4);
    let (w1, w12) = (chain.frequency(1), chain.frequency(12));
    let h = 4.0 / w12;
    let start = State::new(
        0.0,
        chain.mode(1) * 0.01 + chain.mode(12) * 1e-4,
        SVector::zeros(),
    );
    let mut sys = Dynamics::new(&chain, ZeroInputs);
    let mut radau = Radau::fixed(start, h).unwrap();
    let period = 2.0 * std::f64::consts::PI / w1;
    let mut last = energy(&chain, &start);
    let e0 = last;
    while radau.state().t < 5.0 * period {
        radau.step(&mut sys, 5.0 * period).unwrap();
        let e = energy(&chain, radau.state());
        assert!(
            e <= last * (1.0 + 1e-12),
            "energy rose from {last:e} to {e:e} at t = {}",
            radau.state().t
        );
        last = e;
    }
    let end = radau.state();
    let fast = chain.mode(12).dot(&end.q) / chain.mode(12).dot(&chain.mode(12));
    let slow = chain.mode(1).dot(&end.q) / chain.mode(1).dot(&chain.mode(1));
    eprintln!(
        "w1 h = {:.3}, energy {e0:e} -> {last:e}, fast {fast:e}, slow {slow:e}",
        w1 * h
    );
    assert!(fast.abs() < 1e-8, "fast mode amplitude {fast:e}");
    assert!(
        (slow.abs() - 0.01).abs() < 1e-5,
        "slow mode amplitude {slow:e}"
    );
}

#[test]
fn radau_agrees_with_dopri5_on_the_eight_element_slew() {
    // The shipped eight-element beam with the particle, compiled: radau at rtol 1e-10 against
    // dopri5 at 1e-12, on the CSV's points over the first 0.1 s.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let text = std::fs::read_to_string(dir.join("default_8_elements.toml")).unwrap();
    let with = |integrator: &str| {
        let text = text
            .replace("t_end = 4.0", "t_end = 0.1")
            .split("[integrator]")
            .next()
            .unwrap()
            .to_string()
            + integrator
            + "\n[record]\nparticle_x = \"u*cos(theta)\"\n";
        let s = simulate::Scenario::parse(&text, "slew.toml", &dir).unwrap();
        simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap()
    };
    let reference = with("[integrator]\nmethod = \"dopri5\"\nrtol = 1e-12\natol = 1e-14\n");
    let radau = with("[integrator]\nmethod = \"radau\"\nrtol = 1e-10\natol = 1e-12\n");
    assert!(radau.error.is_none(), "{:?}", radau.error);
    assert_eq!(reference.rows.len(), radau.rows.len());
    let n = reference.coordinates.len();
    let mut worst: f64 = 0.0;
    for (a, b) in reference.rows.iter().zip(&radau.rows) {
        for c in 1..=n {
            worst = worst.max((a[c] - b[c]).abs() / (1e-3 + a[c].abs()));
        }
    }
    eprintln!(
        "radau {} steps, dopri5 {}; worst relative difference {worst:e}",
        radau.stats.accepted, reference.stats.accepted
    );
    assert!(worst < 1e-8, "worst relative difference {worst:e}");
    assert!(radau.stats.accepted < reference.stats.accepted);
    // The measure at the tolerances users run: the largest difference in `q` over the
    // output points, relative to each coordinate's largest magnitude, within 10 rtol (with
    // atol = rtol / 100, below the elastic coordinates' size of 1e-3 to 6e-2).
    let largest: Vec<f64> = (1..=n)
        .map(|c| reference.rows.iter().fold(0.0f64, |m, r| m.max(r[c].abs())))
        .collect();
    for rtol in [1e-6, 1e-8] {
        let run = with(&format!(
            "[integrator]\nmethod = \"radau\"\nrtol = {rtol:e}\natol = {:e}\n",
            rtol / 100.0
        ));
        let error = reference
            .rows
            .iter()
            .zip(&run.rows)
            .flat_map(|(a, b)| (1..=n).map(move |c| (a[c] - b[c]).abs()))
            .enumerate()
            .fold(0.0f64, |m, (k, d)| m.max(d / largest[k % n]));
        eprintln!(
            "rtol {rtol:e}: {} steps, error in q {error:e}",
            run.stats.accepted
        );
        assert!(error < 10.0 * rtol, "rtol {rtol:e}: error in q {error:e}");
    }
}

#[test]
fn radau_lands_on_the_mesh_node_the_particle_crosses() {
    use flexlink::kernels::BeamParticle8;
    use flexlink::model::Model;
    use flexlink_kernels::beam_particle_8 as k;
    // The compiled eight-element beam, the particle started just inside the node at 0.25 and
    // pushed outward: `r` jumps there, and the step that would cross it is cut to end on it
    // (once), so the run crosses with the rejections of a smooth right-hand side. The end
    // state agrees with dopri5 at 1e-12 to a few `rtol`.
    let model = BeamParticle8::new(k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]));
    let law = |_: f64, q: &SVector<f64, 18>, qd: &SVector<f64, 18>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[k::THETA]) - 0.6 * qd[k::THETA];
        out[1] = -3.0 * (q[k::U] - 0.6) - 0.5 * qd[k::U];
    };
    let mut sys = Dynamics::new(&model, law);
    let mut q0 = SVector::<f64, 18>::zeros();
    q0[k::U] = 0.2499;
    let start = State::new(0.0, q0, SVector::zeros());
    let t_end = 0.01;
    let rtol = 1e-6;
    let mut radau = Radau::new(start, rtol, rtol / 100.0, None)
        .unwrap()
        .with_structure(model.mass_structure());
    while radau.state().t < t_end {
        radau.step(&mut sys, t_end).unwrap();
    }
    let mut dopri = flexlink::integrate::Dopri5::new(start, 1e-12, 1e-14, None).unwrap();
    while dopri.state().t < t_end {
        dopri.step(&mut sys, t_end).unwrap();
    }
    let (a, b) = (radau.state(), dopri.state());
    let stats = radau.stats();
    let error = (a.q - b.q).amax() / b.q.amax();
    eprintln!("{stats:?}; u = {}, error {error:e}", a.q[k::U]);
    assert!(a.q[k::U] > 0.25, "the particle stayed at u = {}", a.q[k::U]);
    assert_eq!(stats.landings, 1, "{stats:?}");
    assert!(error < 10.0 * rtol, "error {error:e}");
}

/// Twelve unit masses in a line, at absolute positions near `X0 = 1e3`, joined by springs of
/// stiffness `1e10` to each other and the first to a wall at `X0`: the forces are differences of
/// large coordinates, as on a mesh, so they carry the coordinates' rounding times the stiffness.
struct AnchoredChain;

const X0: f64 = 1e3;
const STIFF: f64 = 1e10;

impl AnchoredChain {
    fn force(q: &SVector<f64, 12>, out: &mut SVector<f64, 12>) {
        for k in 0..12 {
            let left = if k == 0 { X0 } else { q[k - 1] };
            let right = if k == 11 {
                0.0
            } else {
                STIFF * (q[k + 1] - q[k])
            };
            out[k] = right - STIFF * (q[k] - left);
        }
    }
}

impl SecondOrderSystem<Const<12>> for AnchoredChain {
    fn mass_and_force(
        &mut self,
        _: f64,
        q: &SVector<f64, 12>,
        _: &SVector<f64, 12>,
        mass: &mut SMatrix<f64, 12, 12>,
        force: &mut SVector<f64, 12>,
    ) -> Result<(), DynamicsError> {
        mass.fill_with_identity();
        Self::force(q, force);
        Ok(())
    }

    fn acceleration(
        &mut self,
        _: f64,
        q: &SVector<f64, 12>,
        _: &SVector<f64, 12>,
        out: &mut SVector<f64, 12>,
    ) -> Result<(), DynamicsError> {
        Self::force(q, out);
        Ok(())
    }
}

#[test]
fn radau_holds_velocities_to_their_rounding_where_atol_is_below_it() {
    // The anchored chain (top frequency 2e5 rad/s) swinging in its slow mode with amplitude
    // 1e-3 about coordinates of 1e3: a velocity is computed no better than about eps |q| w
    // (3e-8 here), and eight units of it are above `atol' + rtol' |q'|` at `rtol = 1e-11`
    // (4.6e-13 + 6e-8 at most): no step size meets that tolerance. The velocities' scales are
    // lifted to their rounding (and counted), Newton converges without rejections, and the
    // slow mode, `q(t) = X0 + A cos(w1 t)` exactly, is followed as closely as without the lift
    // (5.7e-10 of its amplitude, against 6.8e-10 unlifted in 147 steps instead of 53).
    let chain = ChainN::<12>::new(1.0, STIFF);
    let (w1, amplitude) = (chain.frequency(1), 1e-3);
    let rest = SVector::<f64, 12>::repeat(X0);
    let start = State::new(0.0, rest + chain.mode(1) * amplitude, SVector::zeros());
    let (rtol, t_end) = (1e-11, 2e-4);
    let mut radau = Radau::new(start, rtol, rtol / 100.0, None).unwrap();
    while radau.state().t < t_end {
        radau.step(&mut AnchoredChain, t_end).unwrap();
    }
    let stats = radau.stats();
    let exact = rest + chain.mode(1) * (amplitude * (w1 * t_end).cos());
    let error = (radau.state().q - exact).amax() / amplitude;
    eprintln!("{stats:?}; error {error:e} of the amplitude");
    assert!(stats.velocity_tolerance_lifted > 0, "{stats:?}");
    let newton = stats.rejections.newton_slow + stats.rejections.newton_diverged;
    assert!(newton * 10 < stats.accepted, "{stats:?}");
    assert!(error < 2e-9, "error {error:e}");
}
