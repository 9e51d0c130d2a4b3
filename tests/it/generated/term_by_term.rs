//! Every evaluator of a mesh assembles the same equations as the term-by-term derivation of
//! the whole model (every element's piece over every coordinate, evaluated densely): the
//! interpreted element programs, the same programs compiled at run time and, where one
//! exists, the compiled element kernel re-meshed, on 1, 2, 3, 8 and 64 elements with the
//! particle in the first element, a middle one, on a node and in the last.

use flexlink::kernels::{BeamParticle8Mesh, InterpretedModel};
use flexlink::model::{Dyn, Evaluation, Model};
use flexlink_codegen::EquationsOfMotion;
use flexlink_kernels::beam_particle_8 as k;

use super::assembly::state;

const PARAMS: [(&str, f64); 5] = [
    ("rho_a", 0.5),
    ("ei", 20.0),
    ("l", 1.0),
    ("m", 0.1),
    ("g", 9.81),
];
const INPUTS: [(&str, f64); 2] = [("tau", 0.4), ("f", -0.2)];

/// `model/beam_particle_8.flex` on `elements` elements.
fn mesh(elements: usize) -> String {
    include_str!("../../../model/beam_particle_8.flex")
        .replace("elements 8;", &format!("elements {elements};"))
}

/// Compares one evaluation with the term-by-term reference, entry by entry, relative to the
/// largest entry of each matrix (the stiff beam's entries span many decades).
fn check(what: &str, got: &Evaluation<Dyn>, want: &flexlink_codegen::NumericEquations) {
    let n = want.rhs.len();
    let largest = |m: &[Vec<f64>]| m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    let (sm, sk) = (largest(&want.mass), largest(&want.stiffness));
    let sr = want.rhs.iter().fold(1.0f64, |a, x| a.max(x.abs()));
    for i in 0..n {
        for j in 0..n {
            let (m, k) = (got.mass[(i, j)], got.stiffness[(i, j)]);
            assert!(
                (m - want.mass[i][j]).abs() <= 1e-12 * sm,
                "{what}: M[{i}][{j}] {m} vs {}",
                want.mass[i][j]
            );
            assert!(
                (k - want.stiffness[i][j]).abs() <= 1e-12 * sk,
                "{what}: K[{i}][{j}] {k} vs {}",
                want.stiffness[i][j]
            );
        }
        assert!(
            (got.rhs[i] - want.rhs[i]).abs() <= 1e-11 * sr,
            "{what}: r[{i}] {} vs {}",
            got.rhs[i],
            want.rhs[i]
        );
    }
    let se = want.kinetic.abs().max(want.potential.abs()).max(1.0);
    assert!(
        (got.kinetic - want.kinetic).abs() <= 1e-12 * se,
        "{what}: T"
    );
    assert!(
        (got.potential - want.potential).abs() <= 1e-12 * se,
        "{what}: V"
    );
}

#[test]
fn every_evaluator_assembles_the_term_by_term_equations_on_1_2_3_8_and_64_elements() {
    let params: Vec<f64> = PARAMS.iter().map(|(_, v)| *v).collect();
    let inputs: Vec<f64> = INPUTS.iter().map(|(_, v)| *v).collect();
    for elements in [1, 2, 3, 8, 64] {
        let text = mesh(elements);
        let whole = EquationsOfMotion::from_source(&text).expect("derives term by term");
        let lean = EquationsOfMotion::from_source_for_kernels(&text).expect("derives");
        let mut interpreted = InterpretedModel::<Dyn>::new(&lean).expect("interprets");
        interpreted.set_parameters(&params).expect("parameters");
        let mut jit = InterpretedModel::<Dyn>::new(&lean).expect("interprets");
        assert!(jit.compile_mesh().expect("the element programs compile"));
        jit.set_parameters(&params).expect("parameters");
        let compiled = BeamParticle8Mesh::with_elements(
            elements,
            k::Params::from_array(params.clone().try_into().unwrap()),
        )
        .expect("re-meshable");
        let n = 2 * elements + 2;
        assert_eq!(whole.coordinates.len(), n);
        let h = 1.0 / elements as f64;
        let last = elements.saturating_sub(1) as f64;
        let middle = (elements / 2) as f64;
        for u in [0.3 * h, (middle + 0.6) * h, middle * h, (last + 0.9) * h] {
            let (q, qd) = state(n, u, 0.3);
            let names = whole.coordinate_names();
            let env = |name: &str| -> Option<f64> {
                if let Some((_, v)) = PARAMS.iter().chain(&INPUTS).find(|(p, _)| *p == name) {
                    return Some(*v);
                }
                if let Some(i) = names.iter().position(|c| *c == name) {
                    return Some(q[i]);
                }
                let base = name.strip_suffix("_dot")?;
                names.iter().position(|c| *c == base).map(|i| qd[i])
            };
            let want = whole.evaluate(&env).expect("evaluates");
            let models: [(&str, &dyn Model<Dyn>); 3] = [
                ("interpreter", &interpreted),
                ("jit", &jit),
                ("compiled", &compiled),
            ];
            for (name, model) in models {
                let mut got = Evaluation::with_dimension(Dyn(n));
                model.eval(&q, &qd, &inputs, &mut got).expect("evaluates");
                check(&format!("{name}, N = {elements}, u = {u}"), &got, &want);
            }
        }
    }
}
