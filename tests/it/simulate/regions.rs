//! Simulation of a particle on a multi-element beam: the equations on the element that holds the
//! particle (`EquationsOfMotion::regions`) are the ones integrated, energy is conserved while the
//! particle crosses element nodes, and a particle that leaves the mesh ends the run with a clear
//! error and the rows so far.

use std::path::{Path, PathBuf};

use flexlink::codegen::EquationsOfMotion;
use flexlink::linalg::cholesky_solve;
use flexlink::model::{Const, Evaluation, Model};
use flexlink::simulate::{self, DerivedModel, Report, Scenario};
use nalgebra::{DMatrix, DVector, SVector};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn five_elements() -> EquationsOfMotion {
    let text = std::fs::read_to_string(root().join("scenarios/beam_5_elements.flex")).unwrap();
    EquationsOfMotion::from_source(&text).unwrap()
}

/// Deterministic pseudo-random numbers in `[-0.5, 0.5)`.
fn rng(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

const PARAMS: [(&str, f64); 5] = [
    ("rho_a", 0.5),
    ("ei", 20.0),
    ("l", 1.0),
    ("m", 0.3),
    ("g", 9.81),
];

#[test]
fn derived_accelerations_match_the_evaluated_equations_in_every_element_and_at_nodes() {
    let eom = five_elements();
    let regions = eom.regions().cloned().expect("a mesh model");
    let names: Vec<String> = eom
        .coordinate_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let iu = names.iter().position(|n| n == "u").unwrap();
    assert_eq!(regions.coordinate, iu);
    let mut model = DerivedModel::<Const<12>>::new(eom.clone()).unwrap();
    let order: Vec<f64> = model
        .parameters()
        .iter()
        .map(|p| PARAMS.iter().find(|(n, _)| n == p).unwrap().1)
        .collect();
    model.set_parameters(&order).unwrap();
    let mut next = rng(7);
    let mut out = Evaluation::<Const<12>>::zeros();
    let mut elements_seen = [false; 5];
    // Interior points of every element, then every node (both ends included).
    let mut us: Vec<f64> = (0..40).map(|k| (k as f64 + 0.5 + next()) / 40.0).collect();
    us.extend((0..=5).map(|k| k as f64 / 5.0));
    for &u in &us {
        let mut q = SVector::<f64, 12>::from_fn(|_, _| 0.05 * next());
        let qd = SVector::<f64, 12>::from_fn(|_, _| next());
        q[iu] = u;
        let inputs = [next(), next()];
        let env = |name: &str| -> Option<f64> {
            if let Some(i) = names.iter().position(|n| n == name) {
                return Some(q[i]);
            }
            if let Some(i) = names.iter().position(|n| format!("{n}_dot") == name) {
                return Some(qd[i]);
            }
            if let Some((_, v)) = PARAMS.iter().find(|(n, _)| *n == name) {
                return Some(*v);
            }
            ["tau", "f"]
                .iter()
                .position(|n| *n == name)
                .map(|i| inputs[i])
        };
        elements_seen[eom.element(&regions, &env).unwrap()] = true;
        let reference = eom.evaluate(&env).unwrap();
        let m = DMatrix::from_fn(12, 12, |i, j| reference.mass[i][j]);
        let k = DMatrix::from_fn(12, 12, |i, j| reference.stiffness[i][j]);
        let r = DVector::from_fn(12, |i, _| reference.rhs[i]);
        let qv = DVector::from_fn(12, |i, _| q[i]);
        let expected = m.cholesky().unwrap().solve(&(r - k * qv));

        model.eval(&q, &qd, &inputs, &mut out).unwrap();
        let got = cholesky_solve(&out.mass, &(out.rhs - out.stiffness * q)).unwrap();
        let scale = expected.amax().max(1.0);
        for i in 0..12 {
            assert!(
                (got[i] - expected[i]).abs() < 1e-10 * scale,
                "u = {u}, q''[{i}]: {} vs {}",
                got[i],
                expected[i]
            );
        }
        let energy = reference.kinetic + reference.potential;
        assert!((out.energy() - energy).abs() < 1e-12 * energy.abs().max(1.0));
        assert_eq!(model.check_state(&q), Ok(()), "u = {u}");
    }
    assert_eq!(elements_seen, [true; 5]);
}

#[test]
fn outside_the_mesh_the_end_element_extrapolates_and_the_state_is_reported() {
    let eom = five_elements();
    let regions = eom.regions().cloned().unwrap();
    let mut model = DerivedModel::<Const<12>>::new(eom.clone()).unwrap();
    let order: Vec<f64> = model
        .parameters()
        .iter()
        .map(|p| PARAMS.iter().find(|(n, _)| n == p).unwrap().1)
        .collect();
    model.set_parameters(&order).unwrap();
    let iu = regions.coordinate;
    for (u, element) in [(1.02, 4), (-0.01, 0)] {
        let mut q = SVector::<f64, 12>::from_fn(|i, _| 0.01 * i as f64);
        q[iu] = u;
        let qd = SVector::<f64, 12>::from_fn(|i, _| 0.1 * i as f64);
        let message = model
            .check_state(&q)
            .expect_err("outside the mesh")
            .to_string();
        assert!(
            message.contains(&format!(
                "coordinate `u` = {u} lies outside the mesh [0, 1]"
            )),
            "{message}"
        );
        let mut out = Evaluation::<Const<12>>::zeros();
        model.eval(&q, &qd, &[0.0, 0.0], &mut out).unwrap();
        // The end element's polynomial continued past the node.
        let names = eom.coordinate_names();
        let env = |name: &str| -> Option<f64> {
            if let Some(i) = names.iter().position(|n| *n == name) {
                return Some(q[i]);
            }
            if let Some(i) = names.iter().position(|n| format!("{n}_dot") == name) {
                return Some(qd[i]);
            }
            PARAMS
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| *v)
                .or(Some(0.0))
        };
        let piece = &regions.pieces[element];
        for i in 0..12 {
            let expected = eom.rhs[i].eval(&env).unwrap() + piece.rhs[i].eval(&env).unwrap();
            assert!((out.rhs[i] - expected).abs() < 1e-12 * expected.abs().max(1.0));
            for j in 0..12 {
                let expected =
                    eom.mass[i][j].eval(&env).unwrap() + piece.mass[i][j].eval(&env).unwrap();
                assert!((out.mass[(i, j)] - expected).abs() < 1e-12 * expected.abs().max(1.0));
            }
        }
    }
}

/// A beam of three elements (softer than the shipped five, so an explicit method crosses it
/// quickly) carrying a particle, exact kinematics.
const THREE_ELEMENTS: &str = "
model beam3;
param rho_a: \"kg/m\";
param ei: \"N m^2\";
param l: \"m\";
param m: \"kg\";
param g: \"m/s^2\";
coord u: \"m\";
coord theta: \"rad\";
input tau: \"N m\" -> theta;
input f: \"N\" -> u;
space x in 0..l elements 3;
field w = hermite(x, q);
let p = rot(theta) * [x, w];
let particle = at(p, x, u);
kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
output tip_deflection: \"m\" = at(w, x, l);
";

fn scenario_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-regions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("beam3.flex"), THREE_ELEMENTS).unwrap();
    dir
}

fn scenario(body: &str) -> Scenario {
    let dir = scenario_dir();
    let text = format!(
        "model = \"beam3.flex\"\n{body}\n[params]\nrho_a = 0.5\nei = 2.0\nl = 1.0\nm = 0.2\ng = 9.81\n"
    );
    Scenario::parse(&text, "regions.toml", &dir).unwrap()
}

fn column(r: &Report, name: &str) -> usize {
    r.columns.iter().position(|c| c == name).unwrap()
}

#[test]
fn energy_is_conserved_while_the_particle_crosses_element_nodes() {
    // No inputs: T + V is conserved. The particle starts in the first element with an outward
    // speed and crosses both interior nodes before it reaches the tip.
    let s = scenario(
        "t_end = 2.0\noutput_interval = 0.002\nstop_when = [\"u > 0.95\"]\n\
         [initial]\nu = 0.1\n[initial_velocity]\nu = 1.2\n\
         [integrator]\nmethod = \"dopri5\"\nrtol = 1e-11\natol = 1e-13\n",
    );
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    assert_eq!(r.events.len(), 1, "the particle reaches u = 0.95");
    let (cu, ck, ce) = (column(&r, "u"), column(&r, "kinetic"), column(&r, "energy"));
    let crossed = [1.0 / 3.0, 2.0 / 3.0]
        .iter()
        .filter(|node| r.rows.iter().any(|row| row[cu] > **node))
        .count();
    assert_eq!(crossed, 2);
    let peak = r.rows.iter().map(|row| row[ck]).fold(0.0_f64, f64::max);
    let worst = r
        .rows
        .iter()
        .map(|row| (row[ce] - r.energy_initial).abs())
        .fold(0.0_f64, f64::max);
    println!(
        "energy drift over {} steps: {:.2e} of the peak kinetic energy {peak:.3} J",
        r.stats.accepted,
        worst / peak
    );
    assert!(worst < 1e-9 * peak, "drift {:e} of {peak}", worst / peak);
}

#[test]
fn leaving_the_mesh_without_an_event_is_an_error_and_keeps_the_rows() {
    let body = "t_end = 1.0\noutput_interval = 0.01\n\
                [initial]\nu = 0.5\n[initial_velocity]\nu = 3.0\n\
                [integrator]\nmethod = \"dopri5\"\n";
    let r = simulate::run(&scenario(body), &simulate::load_model, &mut |_| {}).unwrap();
    let error = r.error.clone().expect("the particle leaves the beam");
    assert!(error.starts_with("t = "), "{error}");
    assert!(
        error.contains("coordinate `u` = ")
            && error.contains("lies outside the mesh [0, 1]")
            && error.ends_with("(has the particle left the beam?)"),
        "{error}"
    );
    assert_eq!(error.matches("left the beam").count(), 1, "{error}");
    // About 1/6 s at 3 m/s (gravity and the beam's swing change it a little).
    assert!(r.t_final > 0.1 && r.t_final < 0.3, "t = {}", r.t_final);
    let cu = column(&r, "u");
    let last = r.rows.last().unwrap();
    assert!(r.rows.len() > 10, "{} rows", r.rows.len());
    assert!((last[cu] - 1.0).abs() < 1e-9, "last u = {}", last[cu]);
    assert!(r.rows.iter().all(|row| row[cu] <= 1.0 + 1e-9));

    // With an event on the same boundary the event ends the run first and there is no error.
    let with_event = format!("stop_when = [\"u > l\"]\n{body}");
    let r = simulate::run(&scenario(&with_event), &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    assert_eq!(r.events.len(), 1);
}

#[test]
fn a_start_outside_the_mesh_is_an_error() {
    let body = "t_end = 1.0\n[initial]\nu = 1.5\n";
    let r = simulate::run(&scenario(body), &simulate::load_model, &mut |_| {}).unwrap();
    let error = r.error.expect("outside");
    assert!(
        error.starts_with("t = 0: coordinate `u` = 1.5 lies outside the mesh [0, 1]"),
        "{error}"
    );
    assert_eq!(r.stats.accepted, 0);
}

/// The same fixed steps on both evaluators, so that the trajectories differ only by the
/// evaluations' rounding: with step control, a difference of 1e-14 in `r` where the particle's
/// force has a kink (the node) changes which trial steps are rejected, and the two step
/// sequences then differ by the method's own error (1e-9 here at `rtol = 1e-10`).
#[test]
fn interpreter_and_reference_evaluation_agree_while_the_particle_crosses_a_node() {
    let s = scenario(
        "t_end = 0.08\noutput_interval = 0.01\n\
         [initial]\nu = 0.3\n[initial_velocity]\nu = 1.0\n\
         [inputs]\ntau = \"0.3*sin(20*t)\"\n\
         [integrator]\nmethod = \"rk4\"\nstep = 1e-4\n",
    );
    let interpreter = |path: &std::path::Path, text: &str| {
        simulate::load_model_with(path, text, flexlink::Evaluator::Interpreter)
    };
    let fast = simulate::run(&s, &interpreter, &mut |_| {}).unwrap();
    let reference = simulate::run(&s, &simulate::load_derived, &mut |_| {}).unwrap();
    assert!(fast.evaluator.contains("interpreted"), "{}", fast.evaluator);
    assert!(fast.error.is_none() && reference.error.is_none());
    let cu = column(&fast, "u");
    assert!(fast.rows[0][cu] < 1.0 / 3.0 && fast.rows.last().unwrap()[cu] > 1.0 / 3.0);
    assert_eq!(fast.rows.len(), reference.rows.len());
    for (a, b) in fast.rows.iter().zip(&reference.rows) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-9 * y.abs().max(1.0), "{x} vs {y}");
        }
    }
}

/// The interpreter assembles a mesh model from its element programs; at interior points of
/// every element and at every node (both ends included) its M, K, r and energies (and the M,
/// K and r of a time step) equal the exact evaluation of the term-by-term derivation
/// (rational arithmetic at the state's binary values: the `f64` reference itself loses digits
/// where its expansions in `u` cancel), and it finds the element the reference does.
#[test]
fn the_interpreter_on_element_programs_equals_the_exact_equations_in_every_element_and_at_nodes() {
    use flexlink::codegen::Rational;
    use flexlink::kernels::InterpretedModel;
    let eom = five_elements();
    let names: Vec<String> = eom
        .coordinate_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let iu = names.iter().position(|n| n == "u").unwrap();
    let mut reference = DerivedModel::<Const<12>>::new(eom.clone()).unwrap();
    let mut fast = InterpretedModel::<Const<12>>::new(&eom).unwrap();
    let order: Vec<f64> = reference
        .parameters()
        .iter()
        .map(|p| PARAMS.iter().find(|(n, _)| n == p).unwrap().1)
        .collect();
    reference.set_parameters(&order).unwrap();
    fast.set_parameters(&order).unwrap();
    let mut next = rng(11);
    // Interior points, then the nodes `k / 5`: `r` jumps there (the curvature under the
    // particle), so the exact side takes the node itself, not the binary value of `k / 5.0`
    // just beside it, which would select the element above.
    let mut us: Vec<(f64, Option<Rational>)> = (0..20)
        .map(|k| ((k as f64 + 0.5 + next()) / 20.0, None))
        .collect();
    us.extend((0..=5).map(|k| (k as f64 / 5.0, Rational::new(k, 5))));
    for &(u, ref node) in &us {
        let mut q = SVector::<f64, 12>::from_fn(|_, _| 0.05 * next());
        let qd = SVector::<f64, 12>::from_fn(|_, _| next());
        q[iu] = u;
        let inputs = [next(), next()];
        let env = |name: &str| -> Option<Rational> {
            if name == "u" && node.is_some() {
                return node.clone();
            }
            let value = if let Some(i) = names.iter().position(|n| n == name) {
                q[i]
            } else if let Some(i) = names.iter().position(|n| format!("{n}_dot") == name) {
                qd[i]
            } else if let Some((_, v)) = PARAMS.iter().find(|(n, _)| *n == name) {
                *v
            } else {
                inputs[["tau", "f"].iter().position(|n| *n == name)?]
            };
            Rational::from_f64(value)
        };
        let exact = eom.evaluate_exact(&env).unwrap();
        let mut a = Evaluation::zeros();
        fast.eval(&q, &qd, &inputs, &mut a).unwrap();
        let expected = exact
            .mass
            .iter()
            .flatten()
            .chain(exact.stiffness.iter().flatten())
            .chain(&exact.rhs)
            .map(Rational::to_f64);
        let got = a
            .mass
            .transpose()
            .iter()
            .chain(a.stiffness.transpose().iter())
            .chain(a.rhs.iter())
            .copied()
            .collect::<Vec<f64>>();
        let expected: Vec<f64> = expected.collect();
        let scale = expected.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        for (x, y) in got.iter().zip(&expected) {
            assert!((x - y).abs() <= 1e-13 * scale, "u = {u}: {x} vs {y}");
        }
        for (x, y) in [(a.kinetic, &exact.kinetic), (a.potential, &exact.potential)] {
            let y = y.to_f64();
            assert!(
                (x - y).abs() <= 1e-13 * y.abs().max(1.0),
                "u = {u}: {x} vs {y}"
            );
        }
        assert_eq!(fast.element(&q), reference.element(&q), "u = {u}");
        // What a time step evaluates: M and r from their own element programs, K kept from the
        // first evaluation at these parameters (so the second call takes the other path).
        for _ in 0..2 {
            let mut d = Evaluation::zeros();
            fast.eval_dynamics(&q, &qd, &inputs, &mut d).unwrap();
            let pairs = d.mass.iter().zip(a.mass.iter());
            let pairs = pairs.chain(d.stiffness.iter().zip(a.stiffness.iter()));
            for (x, y) in pairs.chain(d.rhs.iter().zip(a.rhs.iter())) {
                assert!((x - y).abs() <= 1e-13 * scale, "u = {u}: {x} vs {y}");
            }
        }
    }
}
