//! Every evaluator of a mesh assembles the same equations as the term-by-term derivation of
//! the whole model (every element's piece over every coordinate): the interpreted element
//! programs, the same programs compiled at run time and the compiled element kernel of
//! `model/beam_particle_8.flex` re-meshed, with the particle in the first element, a middle
//! one, on a node and in the last.
//!
//! The reference is the term-by-term equations evaluated in exact rational arithmetic at the
//! exact binary values of the state (sin and cos rounded once, [`EquationsOfMotion::evaluate_exact`]),
//! so it carries no rounding of its own: an `f64` evaluation of the expanded terms does (at 8
//! elements `M[6][6]` differs from the exact value by 1e-10 of itself, its terms cancelling).
//! What an evaluator may differ by is its own rounding, which follows the size of the terms it
//! sums, not of their sum: an entry `p = sum_k t_k` of products of parameters, coordinates and
//! sines, computed by any grouping of sums and products of its terms, is off by at most
//! `gamma_d * S` with `S = sum_k |t_k|` (every term and factor in absolute value: a grouping
//! such as `(a + b) (c + d)` never exceeds it) and `gamma_d = d u / (1 - d u)` for `d` rounded
//! operations along the longest path (Higham, Accuracy and Stability of Numerical Algorithms,
//! 2nd ed., sections 3.1 and 5.1). The evaluators group the terms by element, in `x_e` and
//! `h_e`, which the term-by-term expression folds into its coefficients, so `S` is the size of
//! the term-by-term expression's terms plus that of the element terms assembled over the mesh
//! (both are sums of the same `p`). An assembled entry is a chain of at most `N` element sums,
//! each element's value at most [`ELEMENT_DEPTH`] operations deep, so `d = N + ELEMENT_DEPTH`;
//! the rounded inputs (`h_e = l / N`, the nodes, sin and cos) perturb each term by a few units
//! of roundoff relative to itself, inside the same count. Measured (2026-12-25), the worst entry
//! is off by 1.4 units of roundoff of its `S` on 1 to 8 elements and 1.3 on 64, against
//! `gamma_d / u` = 65 to 72 and 128; with the term-by-term expression's `S` alone it fails at 3 elements (`r[3]`, 1 440
//! units: the element grouping's own terms are larger there).

use flexlink::kernels::{BeamParticle8Mesh, InterpretedModel};
use flexlink::model::{Dyn, Evaluation, Model};
use flexlink_codegen::symbolic::Atom;
use flexlink_codegen::{EquationsOfMotion, Expr, Rational};
use flexlink_kernels::beam_particle_8 as k;

const PARAMS: [(&str, f64); 5] = [
    ("rho_a", 0.5),
    ("ei", 20.0),
    ("l", 1.0),
    ("m", 0.1),
    ("g", 9.81),
];
const INPUTS: [(&str, f64); 2] = [("tau", 0.4), ("f", -0.2)];

/// The longest chain of rounded operations in one element's (or the particle's, or the hub's)
/// value of an entry: the element kernels' entries are sums of at most a few dozen products of
/// at most a handful of factors, scaled by the element's constants.
const ELEMENT_DEPTH: usize = 64;

/// `model/beam_particle_8.flex` on `elements` elements.
fn mesh(elements: usize) -> String {
    include_str!("../../model/beam_particle_8.flex")
        .replace("elements 8;", &format!("elements {elements};"))
}

#[path = "mesh_state.rs"]
mod mesh_state;
pub(crate) use mesh_state::state;

/// `S = sum_k |t_k|`: every term of `e` with its coefficient and factors in absolute value.
fn magnitude(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
    e.terms()
        .map(|(monomial, c)| {
            monomial
                .factors()
                .iter()
                .fold(c.abs().to_f64(), |acc, (atom, power)| {
                    let x = match atom {
                        Atom::Symbol(n) => env(n).unwrap_or(f64::NAN),
                        Atom::Sin(n) => env(n).unwrap_or(f64::NAN).sin(),
                        Atom::Cos(n) => env(n).unwrap_or(f64::NAN).cos(),
                    };
                    acc * x.abs().powi(*power)
                })
        })
        .sum()
}

/// The exact values and the magnitudes of the term-by-term equations at one state: M, K by
/// rows, then r, T, V, each as `(value, S)`.
struct Reference {
    mass: Vec<Vec<(f64, f64)>>,
    stiffness: Vec<Vec<(f64, f64)>>,
    rhs: Vec<(f64, f64)>,
    energies: [(f64, f64); 2],
}

/// The exact term-by-term equations of `whole` at `env`, each entry with the size of the terms
/// an evaluator sums for it: those of the term-by-term expression and those of the element
/// terms of `lean` assembled over the mesh (`ElementEquations::assemble_by`), whose grouping
/// in `x_e` and `h_e` the expanded expression folds into its coefficients.
fn reference(
    whole: &EquationsOfMotion,
    lean: &EquationsOfMotion,
    env: &dyn Fn(&str) -> Option<f64>,
) -> Reference {
    let exact_env = |name: &str| env(name).and_then(Rational::from_f64);
    let exact = whole.evaluate_exact(&exact_env).expect("evaluates exactly");
    let piece = whole.regions().map(|regions| {
        let e = whole.element(regions, env).expect("on the mesh");
        &regions.pieces[e]
    });
    let elements = lean
        .elements()
        .expect("the model has element equations")
        .assemble_by(&lean.coordinate_names(), env, &|e, env| {
            Ok(magnitude(e, env))
        })
        .expect("the element terms evaluate");
    let size = |shared: &Expr, extra: Option<&Expr>, assembled: f64| {
        magnitude(shared, env) + extra.map_or(0.0, |x| magnitude(x, env)) + assembled
    };
    let matrix = |exact: &[Vec<Rational>],
                  shared: &[Vec<Expr>],
                  extra: Option<&Vec<Vec<Expr>>>,
                  assembled: &[Vec<f64>]| {
        exact
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .map(|(j, v)| {
                        let s = size(&shared[i][j], extra.map(|m| &m[i][j]), assembled[i][j]);
                        (v.to_f64(), s)
                    })
                    .collect()
            })
            .collect()
    };
    Reference {
        mass: matrix(
            &exact.mass,
            &whole.mass,
            piece.map(|p| &p.mass),
            &elements.mass,
        ),
        stiffness: matrix(
            &exact.stiffness,
            &whole.stiffness,
            piece.map(|p| &p.stiffness),
            &elements.stiffness,
        ),
        rhs: exact
            .rhs
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let s = size(&whole.rhs[i], piece.map(|p| &p.rhs[i]), elements.rhs[i]);
                (v.to_f64(), s)
            })
            .collect(),
        energies: [
            (
                exact.kinetic.to_f64(),
                size(&whole.kinetic, piece.map(|p| &p.kinetic), elements.kinetic),
            ),
            (
                exact.potential.to_f64(),
                size(
                    &whole.potential,
                    piece.map(|p| &p.potential),
                    elements.potential,
                ),
            ),
        ],
    }
}

/// `gamma_d = d u / (1 - d u)`, `u` the unit roundoff.
fn gamma(d: usize) -> f64 {
    let du = d as f64 * f64::EPSILON / 2.0;
    du / (1.0 - du)
}

/// Compares one evaluation with the reference entry by entry within `gamma_d * S`; returns
/// the largest `|got - exact| / (u S)` seen.
fn check(what: &str, got: &Evaluation<Dyn>, want: &Reference, d: usize) -> f64 {
    let bound = gamma(d);
    let mut worst = 0.0f64;
    let mut one = |name: String, got: f64, (exact, size): (f64, f64)| {
        let error = (got - exact).abs();
        assert!(
            error <= bound * size,
            "{what}: {name} = {got:e} against the exact {exact:e}: off by {error:e}, \
             more than gamma_{d} times its terms' size {size:e}"
        );
        if size > 0.0 {
            worst = worst.max(error / (size * f64::EPSILON / 2.0));
        }
    };
    let n = want.rhs.len();
    for i in 0..n {
        for j in 0..n {
            one(format!("M[{i}][{j}]"), got.mass[(i, j)], want.mass[i][j]);
            one(
                format!("K[{i}][{j}]"),
                got.stiffness[(i, j)],
                want.stiffness[i][j],
            );
        }
        one(format!("r[{i}]"), got.rhs[i], want.rhs[i]);
    }
    one("T".into(), got.kinetic, want.energies[0]);
    one("V".into(), got.potential, want.energies[1]);
    worst
}

/// Checks the three evaluators on `elements` elements at four positions of the particle and
/// returns the largest error seen in units of roundoff of the terms' size.
pub fn every_evaluator_assembles_the_term_by_term_equations(elements: usize) -> f64 {
    let params: Vec<f64> = PARAMS.iter().map(|(_, v)| *v).collect();
    let inputs: Vec<f64> = INPUTS.iter().map(|(_, v)| *v).collect();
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
        k::Params::from_array(params.clone().try_into().expect("five parameters")),
    )
    .expect("re-meshable");
    let n = 2 * elements + 2;
    assert_eq!(whole.coordinates.len(), n);
    let h = 1.0 / elements as f64;
    let last = elements.saturating_sub(1) as f64;
    let middle = (elements / 2) as f64;
    let depth = elements + ELEMENT_DEPTH;
    let mut worst = 0.0f64;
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
        let want = reference(&whole, &lean, &env);
        let models: [(&str, &dyn Model<Dyn>); 3] = [
            ("interpreter", &interpreted),
            ("jit", &jit),
            ("compiled", &compiled),
        ];
        for (name, model) in models {
            let mut got = Evaluation::with_dimension(Dyn(n));
            model.eval(&q, &qd, &inputs, &mut got).expect("evaluates");
            let what = format!("{name}, N = {elements}, u = {u}");
            worst = worst.max(check(&what, &got, &want, depth));
        }
    }
    worst
}
