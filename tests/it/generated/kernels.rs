//! The generated kernels against the interpreted exact expressions, the macro expansion against
//! the checked-in module, and the runtime adapters against both.
//!
//! Tolerance: each entry is a polynomial; evaluating it in floating point in any order (term by
//! term here, factored and shared in the kernel) errs by a small multiple of machine epsilon
//! times the sum of the absolute values of its terms. That sum is the scale used, with a bound
//! of 1e-13 relative to it, so cancellation between large terms cannot hide or fake an error.

use flexlink::kernels::{BeamParticle, BeamParticleMacro, InterpretedModel};
use flexlink::model::{Const, Evaluation, Model};
use flexlink_codegen::{EquationsOfMotion, Expr};
use nalgebra::SVector;

const TOL: f64 = 1e-13;

/// A small deterministic generator (xorshift), so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// A random state: parameters in [0.5, 2], coordinates in [-1, 1], velocities in [-2, 2],
/// inputs in [-5, 5].
struct State {
    params: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    inputs: Vec<f64>,
}

impl State {
    fn random(eom: &EquationsOfMotion, rng: &mut Rng) -> State {
        let n = eom.coordinates.len();
        State {
            params: (0..eom.parameters.len())
                .map(|_| rng.range(0.5, 2.0))
                .collect(),
            q: (0..n).map(|_| rng.range(-1.0, 1.0)).collect(),
            qd: (0..n).map(|_| rng.range(-2.0, 2.0)).collect(),
            inputs: (0..eom.inputs.len())
                .map(|_| rng.range(-5.0, 5.0))
                .collect(),
        }
    }

    fn env<'a>(&'a self, eom: &'a EquationsOfMotion) -> impl Fn(&str) -> Option<f64> + 'a {
        move |name: &str| {
            let pos = |list: Vec<&str>| list.iter().position(|n| *n == name);
            if let Some(i) = pos(eom.parameter_names()) {
                return Some(self.params[i]);
            }
            if let Some(i) = pos(eom.coordinate_names()) {
                return Some(self.q[i]);
            }
            if let Some(i) = name
                .strip_suffix("_dot")
                .and_then(|c| eom.coordinate_names().iter().position(|n| *n == c))
            {
                return Some(self.qd[i]);
            }
            pos(eom.input_names()).map(|i| self.inputs[i])
        }
    }
}

/// Sum of the absolute values of the terms of `e` at the state.
fn scale(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
    e.terms()
        .map(
            |(m, c)| match Expr::monomial(m.clone(), c.clone()).eval(env) {
                Ok(v) => v.abs(),
                Err(err) => panic!("term of `{e}` does not evaluate: {err}"),
            },
        )
        .sum()
}

fn check(what: &str, e: &Expr, env: &dyn Fn(&str) -> Option<f64>, got: f64) {
    let want = match e.eval(env) {
        Ok(v) => v,
        Err(err) => panic!("{what} does not evaluate: {err}"),
    };
    let s = scale(e, env);
    assert!(
        (got - want).abs() <= TOL * s || (s == 0.0 && got == 0.0),
        "{what}: kernel {got:e}, exact {want:e}, scale {s:e}"
    );
}

/// The kernel of a damped beam (Kelvin-Voigt and joint friction), expanded in place.
#[allow(unexpected_cfgs, missing_docs)]
mod damped_beam {
    flexlink_macros::model!("tests/data/damped_beam.flex");
}

fn source(file: &str) -> EquationsOfMotion {
    let dir = if file.contains('/') { "" } else { "model/" };
    let path = format!("{}/{dir}{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render(file, &text)))
}

macro_rules! agreement_test {
    ($test:ident, $module:ident, $file:literal) => {
        #[test]
        fn $test() {
            #[allow(unused_imports)]
            use flexlink_kernels::*;
            use $module as k;
            let eom = source($file);
            assert_eq!(eom.coordinates.len(), k::N);
            let mut rng = Rng(0x2545_f491_4f6c_dd1d);
            for _ in 0..128 {
                let s = State::random(&eom, &mut rng);
                let env = s.env(&eom);
                let p = k::Params::from_array(std::array::from_fn(|i| s.params[i]));
                let q: [f64; k::N] = std::array::from_fn(|i| s.q[i]);
                let qd: [f64; k::N] = std::array::from_fn(|i| s.qd[i]);
                let u: [f64; k::NU] = std::array::from_fn(|i| s.inputs[i]);
                let mut out = k::Output::ZERO;
                k::eval(&p, &q, &qd, &u, &mut out);
                let mut mass = [[0.0; k::N]; k::N];
                k::mass_matrix(&p, &q, &mut mass);
                let (mut m2, mut r2) = ([[0.0; k::N]; k::N], [0.0; k::N]);
                k::mass_and_rhs(&p, &q, &qd, &u, &mut m2, &mut r2);
                let mut forces = [0.0; k::N];
                k::generalized_forces(&p, &q, &qd, &u, &mut forces);
                let mut power = f64::NAN;
                k::dissipated_power(&p, &q, &qd, &mut power);
                for i in 0..k::N {
                    for j in 0..k::N {
                        check(
                            &format!("M[{i}][{j}]"),
                            &eom.mass[i][j],
                            &env,
                            out.mass[i][j],
                        );
                        check(
                            &format!("mass_matrix[{i}][{j}]"),
                            &eom.mass[i][j],
                            &env,
                            mass[i][j],
                        );
                        check(
                            &format!("K[{i}][{j}]"),
                            &eom.stiffness[i][j],
                            &env,
                            out.stiffness[i][j],
                        );
                    }
                    check(&format!("r[{i}]"), &eom.rhs[i], &env, out.rhs[i]);
                    check(&format!("mass_and_rhs r[{i}]"), &eom.rhs[i], &env, r2[i]);
                    for j in 0..k::N {
                        check(
                            &format!("mass_and_rhs M[{i}][{j}]"),
                            &eom.mass[i][j],
                            &env,
                            m2[i][j],
                        );
                    }
                    check(&format!("Q[{i}]"), &eom.forces[i], &env, forces[i]);
                }
                check("T", &eom.kinetic, &env, out.kinetic);
                check("V", &eom.potential, &env, out.potential);
                check("P", &eom.dissipated_power, &env, out.dissipated_power);
                check("dissipated_power", &eom.dissipated_power, &env, power);
                for (k, (d, e)) in eom.outputs.iter().enumerate() {
                    check(&d.name.name, e, &env, out.outputs[k]);
                }
            }
        }
    };
}

agreement_test!(
    beam_particle_agrees_with_the_exact_expressions,
    beam_particle,
    "beam_particle.flex"
);
agreement_test!(
    beam_particle_seed_agrees_with_the_exact_expressions,
    beam_particle_seed,
    "beam_particle_seed.flex"
);
agreement_test!(
    two_link_flexible_agrees_with_the_exact_expressions,
    two_link_flexible,
    "two_link_flexible.flex"
);
agreement_test!(
    spatial_arm_agrees_with_the_exact_expressions,
    spatial_arm,
    "spatial_arm.flex"
);
agreement_test!(
    damped_beam_agrees_with_the_exact_expressions,
    damped_beam,
    "tests/data/damped_beam.flex"
);
agreement_test!(
    flexible_link_agrees_with_the_exact_expressions,
    flexible_link,
    "flexible_link.flex"
);

#[test]
fn the_macro_expansion_computes_exactly_what_the_checked_in_module_does() {
    use flexlink::kernels::beam_particle_macro as m;
    use flexlink_kernels::beam_particle as k;
    assert_eq!(m::COORDINATES, k::COORDINATES);
    assert_eq!(m::PARAMETERS, k::PARAMETERS);
    let mut rng = Rng(7);
    for _ in 0..100 {
        let values: [f64; k::NP] = std::array::from_fn(|_| rng.range(0.5, 2.0));
        let q: [f64; k::N] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
        let qd: [f64; k::N] = std::array::from_fn(|_| rng.range(-2.0, 2.0));
        let u: [f64; k::NU] = std::array::from_fn(|_| rng.range(-5.0, 5.0));
        let (mut a, mut b) = (k::Output::ZERO, m::Output::ZERO);
        k::eval(&k::Params::from_array(values), &q, &qd, &u, &mut a);
        m::eval(&m::Params::from_array(values), &q, &qd, &u, &mut b);
        // Same code, so bit-for-bit the same numbers.
        assert_eq!(a.mass, b.mass);
        assert_eq!(a.stiffness, b.stiffness);
        assert_eq!(a.rhs, b.rhs);
        assert_eq!(
            (a.kinetic, a.potential, a.outputs),
            (b.kinetic, b.potential, b.outputs)
        );
    }
}

/// The same kernel split into parts of at most 60 operations (temporaries shared through an
/// array): the same operations in the same order, so the same bits.
#[allow(unexpected_cfgs)]
mod split {
    flexlink_macros::model!("model/beam_particle.flex", max_operations = 60);
}

#[test]
fn a_split_kernel_computes_exactly_what_the_whole_one_does() {
    use flexlink_kernels::beam_particle as k;
    let mut rng = Rng(13);
    for _ in 0..100 {
        let values: [f64; k::NP] = std::array::from_fn(|_| rng.range(0.5, 2.0));
        let q: [f64; k::N] = std::array::from_fn(|_| rng.range(-1.0, 1.0));
        let qd: [f64; k::N] = std::array::from_fn(|_| rng.range(-2.0, 2.0));
        let u: [f64; k::NU] = std::array::from_fn(|_| rng.range(-5.0, 5.0));
        let (mut a, mut b) = (k::Output::ZERO, split::Output::ZERO);
        k::eval(&k::Params::from_array(values), &q, &qd, &u, &mut a);
        split::eval(&split::Params::from_array(values), &q, &qd, &u, &mut b);
        assert_eq!(a.mass, b.mass);
        assert_eq!(a.rhs, b.rhs);
        assert_eq!(
            (a.kinetic, a.potential, a.outputs),
            (b.kinetic, b.potential, b.outputs)
        );
        let (mut m1, mut m2) = ([[0.0; k::N]; k::N], [[0.0; k::N]; k::N]);
        k::mass_matrix(&k::Params::from_array(values), &q, &mut m1);
        split::mass_matrix(&split::Params::from_array(values), &q, &mut m2);
        assert_eq!(m1, m2);
    }
}

/// The eight-element kernels split into parts: the particle's parts read `s_e` from their caller.
#[allow(unexpected_cfgs)]
mod split_mesh {
    flexlink_macros::model!("model/beam_particle_8.flex", max_operations = 60);
}

#[test]
fn a_split_element_kernel_computes_exactly_what_the_whole_one_does() {
    use flexlink_kernels::beam_particle_8 as k;
    let mut rng = Rng(17);
    for _ in 0..50 {
        let values = [
            rng.range(0.5, 2.0),
            rng.range(0.5, 2.0),
            2.0,
            rng.range(0.5, 2.0),
            9.81,
        ];
        let mut q: [f64; k::N] = std::array::from_fn(|_| rng.range(-0.1, 0.1));
        q[k::U] = rng.range(0.0, 2.0);
        let qd: [f64; k::N] = std::array::from_fn(|_| rng.range(-2.0, 2.0));
        let u: [f64; k::NU] = std::array::from_fn(|_| rng.range(-5.0, 5.0));
        let (mut a, mut b) = (k::Output::ZERO, split_mesh::Output::ZERO);
        k::eval(&k::Params::from_array(values), &q, &qd, &u, &mut a);
        split_mesh::eval(&split_mesh::Params::from_array(values), &q, &qd, &u, &mut b);
        assert_eq!(a.mass, b.mass);
        assert_eq!(a.rhs, b.rhs);
        assert_eq!((a.kinetic, a.potential), (b.kinetic, b.potential));
    }
}

#[test]
fn adapters_and_interpreter_agree_with_the_kernel() {
    let eom = source("beam_particle.flex");
    let values = [1.2, 3.4, 1.1, 0.7, 9.81];
    let mut compiled = BeamParticle::new(Default::default());
    let mut expanded = BeamParticleMacro::new(Default::default());
    let mut interpreted = match InterpretedModel::<Const<4>>::new(&eom) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    for model in [
        &mut compiled as &mut dyn Model<Const<4>>,
        &mut expanded,
        &mut interpreted,
    ] {
        assert!(model.set_parameters(&values).is_ok());
        assert!(model.set_parameters(&values[..4]).is_err());
    }
    let mut rng = Rng(11);
    for _ in 0..100 {
        let q = SVector::<f64, 4>::from_fn(|_, _| rng.range(-1.0, 1.0));
        let qd = SVector::<f64, 4>::from_fn(|_, _| rng.range(-2.0, 2.0));
        let u = [rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)];
        let s = State {
            params: values.to_vec(),
            q: q.iter().copied().collect(),
            qd: qd.iter().copied().collect(),
            inputs: u.to_vec(),
        };
        let env = s.env(&eom);
        for model in [&compiled as &dyn Model<Const<4>>, &expanded, &interpreted] {
            let mut e = Evaluation::<Const<4>>::zeros();
            model.eval(&q, &qd, &u, &mut e).unwrap();
            let mut f = SVector::<f64, 4>::zeros();
            model.generalized_forces(&q, &qd, &u, &mut f).unwrap();
            let mut o = [0.0; 2];
            model.eval_outputs(&q, &qd, &mut o).unwrap();
            for i in 0..4 {
                for j in 0..4 {
                    check("M", &eom.mass[i][j], &env, e.mass[(i, j)]);
                    check("K", &eom.stiffness[i][j], &env, e.stiffness[(i, j)]);
                }
                check("r", &eom.rhs[i], &env, e.rhs[i]);
                check("Q", &eom.forces[i], &env, f[i]);
            }
            check("T", &eom.kinetic, &env, e.kinetic);
            check("V", &eom.potential, &env, e.potential);
            for (k, (_, x)) in eom.outputs.iter().enumerate() {
                check("output", x, &env, o[k]);
            }
        }
    }
}

/// `M`, `K`, `r`, `T`, `V` of a model on a mesh at one state: the shared terms plus those of
/// the element `eom.evaluate` selects, each with the scale of both parts.
///
/// The compiled kernels assemble element terms whose sum is the reference; the scale of their
/// rounding errors is the size of those terms (`sizes`, the element terms' magnitudes
/// assembled the same way) as well as that of the reference's.
struct Reference<'a> {
    eom: &'a EquationsOfMotion,
    piece: &'a flexlink_codegen::equations::PieceEquations,
    sizes: flexlink_codegen::NumericEquations,
}

/// The magnitudes of the element terms of a mesh model, assembled at one state.
fn element_sizes(
    eom: &EquationsOfMotion,
    env: &dyn Fn(&str) -> Option<f64>,
) -> flexlink_codegen::NumericEquations {
    let el = eom.elements().expect("the model has element equations");
    match el.assemble_by(&eom.coordinate_names(), env, &|e, env| Ok(scale(e, env))) {
        Ok(sizes) => sizes,
        Err(err) => panic!("element terms do not evaluate: {err}"),
    }
}

impl Reference<'_> {
    fn check(
        &self,
        what: &str,
        base: &Expr,
        piece: &Expr,
        extra: f64,
        env: &dyn Fn(&str) -> Option<f64>,
        got: &[f64],
    ) {
        let value = |e: &Expr| match e.eval(env) {
            Ok(v) => v,
            Err(err) => panic!("{what} does not evaluate: {err}"),
        };
        let want = value(base) + value(piece);
        let s = scale(base, env) + scale(piece, env) + extra;
        for (k, got) in got.iter().enumerate() {
            assert!(
                (got - want).abs() <= TOL * s || (s == 0.0 && *got == 0.0),
                "{what} (value {k}) of `{}`: {got:e}, exact {want:e}, scale {s:e}",
                self.eom.name
            );
        }
    }
}

/// States of the eight-element beam with the particle in every element, exactly at every node
/// and at both ends: the compiled kernel, its adapter and the interpreter against the exact
/// per-element expressions.
#[test]
fn beam_particle_8_agrees_with_the_exact_expressions_in_every_element() {
    use flexlink::kernels::BeamParticle8;
    use flexlink_kernels::beam_particle_8 as k;
    let eom = source("beam_particle_8.flex");
    let regions = eom.regions().expect("the model has a mesh");
    assert_eq!(
        (k::N, k::ELEMENTS, k::ELEMENT_COORDINATE),
        (18, 8, Some(k::U))
    );
    assert_eq!(regions.coordinate, k::U);
    let mut interpreted = match InterpretedModel::<Const<18>>::new(&eom) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let mut rng = Rng(0x5851_f42d_4c95_7f2d);
    let mut seen = [0usize; 8];
    for sample in 0..160 {
        let mut s = State::random(&eom, &mut rng);
        let nodes: Vec<f64> = {
            let env0 = s.env(&eom);
            regions
                .breaks
                .iter()
                .map(|b| b.eval(&env0).expect("nodes evaluate"))
                .collect()
        };
        // Every fifth state sits exactly on a node, the others inside a chosen element.
        let e = sample % 8;
        s.q[k::U] = if sample % 5 == 0 {
            nodes[(sample / 5) % 9]
        } else {
            nodes[e] + (nodes[e + 1] - nodes[e]) * rng.unit()
        };
        let env = s.env(&eom);
        let element = eom.element(regions, &env).expect("on the mesh");
        seen[element] += 1;
        let r = Reference {
            eom: &eom,
            piece: &regions.pieces[element],
            sizes: element_sizes(&eom, &env),
        };
        let p = k::Params::from_array(std::array::from_fn(|i| s.params[i]));
        let q: [f64; k::N] = std::array::from_fn(|i| s.q[i]);
        let qd: [f64; k::N] = std::array::from_fn(|i| s.qd[i]);
        let u: [f64; k::NU] = std::array::from_fn(|i| s.inputs[i]);
        assert_eq!(k::element_of(&p, &q), Some(element), "u = {}", q[k::U]);
        let mut out = k::Output::ZERO;
        k::eval(&p, &q, &qd, &u, &mut out);
        let mut mass = [[0.0; k::N]; k::N];
        k::mass_matrix(&p, &q, &mut mass);
        let (mut m2, mut r2) = ([[0.0; k::N]; k::N], [0.0; k::N]);
        k::mass_and_rhs(&p, &q, &qd, &u, &mut m2, &mut r2);
        let mut adapter = BeamParticle8::new(p);
        assert!(interpreted.set_parameters(&s.params).is_ok());
        assert!(adapter.set_parameters(&s.params).is_ok());
        let (sq, sqd) = (SVector::from(q), SVector::from(qd));
        assert_eq!(adapter.check_state(&sq), Ok(()));
        assert_eq!(interpreted.check_state(&sq), Ok(()));
        let mut ie = Evaluation::<Const<18>>::zeros();
        interpreted.eval(&sq, &sqd, &u, &mut ie).unwrap();
        let mut ae = Evaluation::<Const<18>>::zeros();
        adapter.eval(&sq, &sqd, &u, &mut ae).unwrap();
        for i in 0..k::N {
            for j in 0..k::N {
                // eval, mass_matrix, mass_and_rhs, interpreter, adapter.
                let m = [
                    out.mass[i][j],
                    mass[i][j],
                    m2[i][j],
                    ie.mass[(i, j)],
                    ae.mass[(i, j)],
                ];
                let (bm, pm) = (&eom.mass[i][j], &r.piece.mass[i][j]);
                let extra = r.sizes.mass[i][j];
                r.check(&format!("M[{i}][{j}]"), bm, pm, extra, &env, &m);
                let (bk, pk) = (&eom.stiffness[i][j], &r.piece.stiffness[i][j]);
                let k2 = [out.stiffness[i][j], ie.stiffness[(i, j)]];
                let extra = r.sizes.stiffness[i][j];
                r.check(&format!("K[{i}][{j}]"), bk, pk, extra, &env, &k2);
            }
            let (br, pr) = (&eom.rhs[i], &r.piece.rhs[i]);
            let rr = [out.rhs[i], r2[i], ie.rhs[i], ae.rhs[i]];
            r.check(&format!("r[{i}]"), br, pr, r.sizes.rhs[i], &env, &rr);
        }
        let (t, v) = (&r.piece.kinetic, &r.piece.potential);
        let (st, sv) = (r.sizes.kinetic, r.sizes.potential);
        r.check("T", &eom.kinetic, t, st, &env, &[out.kinetic, ie.kinetic]);
        r.check(
            "V",
            &eom.potential,
            v,
            sv,
            &env,
            &[out.potential, ie.potential],
        );
        // The reference's own evaluation, element selection included, agrees as well.
        let numeric = eom.evaluate(&env).expect("on the mesh");
        for i in 0..k::N {
            let s = scale(&eom.rhs[i], &env) + scale(&r.piece.rhs[i], &env) + r.sizes.rhs[i];
            let (want, got) = (numeric.rhs[i], out.rhs[i]);
            assert!(
                (want - got).abs() <= TOL * s,
                "r[{i}]: {got:e} vs {want:e}, scale {s:e}"
            );
        }
        check(
            "tip",
            &eom.outputs[0].1,
            &env,
            out.outputs[k::OUT_TIP_DEFLECTION],
        );
    }
    assert!(
        seen.iter().all(|&n| n >= 10),
        "states per element: {seen:?}"
    );
}

/// Beyond either end the kernels extrapolate with the end element (finite numbers for an
/// integrator's trial stage) while `element_of` and `check_state` report the state.
#[test]
fn beam_particle_8_outside_the_mesh_extrapolates_and_is_reported() {
    use flexlink::kernels::BeamParticle8;
    use flexlink_kernels::beam_particle_8 as k;
    let eom = source("beam_particle_8.flex");
    let values = [1.2, 3.4, 1.1, 0.7, 9.81];
    let p = k::Params::from_array(values);
    let mut adapter = BeamParticle8::new(p);
    let mut interpreted = match InterpretedModel::<Const<18>>::new(&eom) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert!(interpreted.set_parameters(&values).is_ok());
    assert!(adapter.set_parameters(&values).is_ok());
    let regions = eom.regions().expect("the model has a mesh");
    for (u, end) in [(1.3, 7), (-0.2, 0)] {
        let mut q = [0.1; k::N];
        q[k::U] = u;
        let qd = [0.3; k::N];
        assert_eq!(k::element_of(&p, &q), None);
        let message = format!("coordinate `u` = {u} lies outside the mesh [0, 1.1]");
        let sq = SVector::from(q);
        assert_eq!(
            adapter
                .check_state(&sq)
                .err()
                .map(|e| e.to_string())
                .as_deref(),
            Some(message.as_str())
        );
        assert_eq!(
            interpreted
                .check_state(&sq)
                .err()
                .map(|e| e.to_string())
                .as_deref(),
            Some(message.as_str())
        );
        let mut out = k::Output::ZERO;
        k::eval(&p, &q, &qd, &[0.0; k::NU], &mut out);
        // The end element's polynomials, evaluated where they no longer hold.
        let s = State {
            params: values.to_vec(),
            q: q.to_vec(),
            qd: qd.to_vec(),
            inputs: vec![0.0; k::NU],
        };
        let env = s.env(&eom);
        let r = Reference {
            eom: &eom,
            piece: &regions.pieces[end],
            sizes: element_sizes(&eom, &env),
        };
        let mut ie = Evaluation::<Const<18>>::zeros();
        interpreted
            .eval(&sq, &SVector::from(qd), &[0.0; 2], &mut ie)
            .unwrap();
        for i in 0..k::N {
            for j in 0..k::N {
                let m = [out.mass[i][j], ie.mass[(i, j)]];
                let extra = r.sizes.mass[i][j];
                r.check("M", &eom.mass[i][j], &r.piece.mass[i][j], extra, &env, &m);
            }
            r.check(
                "r",
                &eom.rhs[i],
                &r.piece.rhs[i],
                r.sizes.rhs[i],
                &env,
                &[out.rhs[i], ie.rhs[i]],
            );
        }
    }
    // Models without a mesh accept every state.
    let compiled = BeamParticle::new(Default::default());
    assert_eq!(
        compiled.check_state(&SVector::from([0.0, 0.0, 9.0, 0.0])),
        Ok(())
    );
}

/// A generated file also works under `include!`, as a build script's output in `OUT_DIR` is
/// used: it carries no inner attributes. (Private here, so the lints that spare a crate's
/// exported API see it.)
#[allow(unexpected_cfgs, dead_code, clippy::wrong_self_convention)]
mod included {
    include!("../../../generated/src/flexible_link.rs");
}

#[test]
fn an_included_file_runs_through_the_one_adapter() {
    use flexlink::model::Model;
    let model = flexlink::Compiled::from_kernel(included::Kernel, included::Params::default());
    assert_eq!(model.coordinates(), ["q1", "q2", "q3"]);
    assert_eq!(model.name(), "flexible_link");
}
