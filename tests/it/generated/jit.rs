//! The kernels compiled at run time ([`JitModel`]) against the Rust kernels compiled into the
//! binary, at random states: every function the runtime calls, on every shipped model without
//! a mesh. Both run the same lowered programs with the same operations in the same order, so
//! each entry agrees to 1e-13 relative (in practice bit for bit).

use flexlink::kernels::{
    BeamParticle, BeamParticle8, BeamParticleSeed, FlexibleLink, InterpretedModel, JitModel,
    SpatialArm, TwoLinkFlexible,
};
use flexlink::model::{Const, Dyn, Evaluation, Jacobians, Model};
use flexlink_codegen::EquationsOfMotion;
use nalgebra::{DVector, SVector};

const TOL: f64 = 1e-13;

/// A small deterministic generator (xorshift), so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn model_file(name: &str) -> EquationsOfMotion {
    let path = format!("{}/model/{name}.flex", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    EquationsOfMotion::from_source_for_kernels(&text)
        .unwrap_or_else(|d| panic!("{}", d.render(&path, &text)))
}

fn same(what: &str, jit: &[f64], compiled: &[f64]) {
    assert_eq!(jit.len(), compiled.len(), "{what}: lengths");
    for (k, (a, b)) in jit.iter().zip(compiled).enumerate() {
        let scale = a.abs().max(b.abs());
        assert!(
            (a - b).abs() <= TOL * scale || a == b,
            "{what}[{k}]: jit {a:e}, compiled {b:e}"
        );
    }
}

/// Every kernel function of `jit` against `compiled` at 40 random states.
fn agree<const N: usize>(jit: &mut impl Model<Const<N>>, compiled: &mut impl Model<Const<N>>) {
    agree_on(jit, compiled, None)
}

/// [`agree`]; on a mesh, `particle` (the particle's coordinate and the parameter of the
/// mesh's length) places the particle on the beam, where the kernels are defined.
fn agree_on<const N: usize>(
    jit: &mut impl Model<Const<N>>,
    compiled: &mut impl Model<Const<N>>,
    particle: Option<(usize, usize)>,
) {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ N as u64);
    let nu = compiled.inputs().len();
    assert_eq!(jit.coordinates(), compiled.coordinates());
    assert_eq!(jit.parameters(), compiled.parameters());
    assert_eq!(jit.outputs(), compiled.outputs());
    assert_eq!(jit.shapes(), compiled.shapes());
    for round in 0..40 {
        // Parameters in [0.5, 2] (a mass matrix positive definite), state in a box.
        let params: Vec<f64> = (0..jit.parameters().len())
            .map(|_| rng.range(0.5, 2.0))
            .collect();
        jit.set_parameters(&params).expect("parameters");
        compiled.set_parameters(&params).expect("parameters");
        let mut q = SVector::<f64, N>::from_fn(|_, _| rng.range(-0.5, 0.5));
        if let Some((coordinate, length)) = particle {
            q[coordinate] = rng.range(0.05, 0.95) * params[length];
        }
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.range(-2.0, 2.0));
        let qdd = SVector::<f64, N>::from_fn(|_, _| rng.range(-2.0, 2.0));
        let u: Vec<f64> = (0..nu).map(|_| rng.range(-5.0, 5.0)).collect();
        let what = |f: &str| format!("{} {f} (round {round})", jit.name());

        let (mut a, mut b) = (Evaluation::zeros(), Evaluation::zeros());
        jit.eval(&q, &qd, &u, &mut a).expect("eval");
        compiled.eval(&q, &qd, &u, &mut b).expect("eval");
        same(&what("mass"), a.mass.as_slice(), b.mass.as_slice());
        same(
            &what("stiffness"),
            a.stiffness.as_slice(),
            b.stiffness.as_slice(),
        );
        same(&what("rhs"), a.rhs.as_slice(), b.rhs.as_slice());
        same(
            &what("energies"),
            &[a.kinetic, a.potential],
            &[b.kinetic, b.potential],
        );

        let (mut a, mut b) = (Evaluation::zeros(), Evaluation::zeros());
        jit.eval_dynamics(&q, &qd, &u, &mut a).expect("dynamics");
        compiled
            .eval_dynamics(&q, &qd, &u, &mut b)
            .expect("dynamics");
        same(
            &what("mass_and_rhs M"),
            a.mass.as_slice(),
            b.mass.as_slice(),
        );
        same(&what("mass_and_rhs r"), a.rhs.as_slice(), b.rhs.as_slice());
        same(
            &what("cached K"),
            a.stiffness.as_slice(),
            b.stiffness.as_slice(),
        );

        let (mut a, mut b) = (SVector::<f64, N>::zeros(), SVector::<f64, N>::zeros());
        let ra = jit.accelerations(&q, &qd, &u, &mut a);
        let rb = compiled.accelerations(&q, &qd, &u, &mut b);
        assert_eq!(
            ra.is_ok(),
            rb.is_ok(),
            "{}: {ra:?} {rb:?}",
            what("accelerations")
        );
        // `Ok(false)`: no fused kernel (the caller factors M); compared where both have one.
        if let (Ok(true), Ok(true)) = (&ra, &rb) {
            same(&what("accelerations"), a.as_slice(), b.as_slice());
        }

        let (mut a, mut b) = (SVector::<f64, N>::zeros(), SVector::<f64, N>::zeros());
        jit.generalized_forces(&q, &qd, &u, &mut a).expect("forces");
        compiled
            .generalized_forces(&q, &qd, &u, &mut b)
            .expect("forces");
        same(&what("forces"), a.as_slice(), b.as_slice());

        let pa = jit.dissipated_power(&q, &qd).expect("power");
        let pb = compiled.dissipated_power(&q, &qd).expect("power");
        same(&what("dissipated power"), &[pa], &[pb]);

        let no = jit.outputs().len();
        let (mut a, mut b) = (vec![0.0; no], vec![0.0; no]);
        jit.eval_outputs(&q, &qd, &mut a).expect("outputs");
        compiled.eval_outputs(&q, &qd, &mut b).expect("outputs");
        same(&what("outputs"), &a, &b);

        let ns: usize = jit.shapes().iter().map(|s| s.dimension * s.points).sum();
        let (mut a, mut b) = (vec![0.0; ns], vec![0.0; ns]);
        jit.eval_shapes(&q, &mut a).expect("shapes");
        compiled.eval_shapes(&q, &mut b).expect("shapes");
        match particle {
            None => same(&what("shapes"), &a, &b),
            // On a mesh the shapes are the element's pieces on one side and the emitted
            // module's own shape code on the other (not the same program): positions agree to
            // 1e-13 of the figure's extent.
            Some(_) => {
                let extent = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (k, (x, y)) in a.iter().zip(&b).enumerate() {
                    assert!(
                        (x - y).abs() <= TOL * extent,
                        "{}[{k}]: {x:e} against {y:e}",
                        what("shapes")
                    );
                }
            }
        }

        let mut a = Jacobians::with_dimension(Const::<N>, nu);
        let mut b = Jacobians::with_dimension(Const::<N>, nu);
        assert!(jit
            .eval_jacobians(&q, &qd, &u, &qdd, &mut a)
            .expect("jacobians"));
        assert!(compiled
            .eval_jacobians(&q, &qd, &u, &qdd, &mut b)
            .expect("jacobians"));
        same(
            &what("dr/dq"),
            a.rhs_position.as_slice(),
            b.rhs_position.as_slice(),
        );
        same(
            &what("dr/dqd"),
            a.rhs_velocity.as_slice(),
            b.rhs_velocity.as_slice(),
        );
        same(
            &what("(dM/dq) qdd"),
            a.mass_position.as_slice(),
            b.mass_position.as_slice(),
        );
        same(&what("dr/du"), &a.rhs_input, &b.rhs_input);
    }
}

macro_rules! jit_agreement {
    ($test:ident, $file:literal, $compiled:ty) => {
        #[test]
        fn $test() {
            let eom = model_file($file);
            let mut jit = JitModel::new(&eom).expect("the model compiles");
            let mut compiled = <$compiled>::new(Default::default());
            agree(&mut jit, &mut compiled);
        }
    };
}

jit_agreement!(
    jit_beam_particle_equals_its_compiled_kernel,
    "beam_particle",
    BeamParticle
);
jit_agreement!(
    jit_beam_particle_seed_equals_its_compiled_kernel,
    "beam_particle_seed",
    BeamParticleSeed
);
jit_agreement!(
    jit_flexible_link_equals_its_compiled_kernel,
    "flexible_link",
    FlexibleLink
);
jit_agreement!(
    jit_two_link_flexible_equals_its_compiled_kernel,
    "two_link_flexible",
    TwoLinkFlexible
);
jit_agreement!(
    jit_spatial_arm_equals_its_compiled_kernel,
    "spatial_arm",
    SpatialArm
);

#[test]
fn a_mass_matrix_that_is_not_positive_definite_is_the_error_of_the_compiled_kernel() {
    // Every parameter zero: M vanishes, the first pivot fails in both.
    let eom = model_file("beam_particle");
    let jit = JitModel::<Const<4>>::new(&eom).expect("the model compiles");
    let compiled = BeamParticle::new(Default::default());
    let q = SVector::<f64, 4>::zeros();
    let (mut a, mut b) = (
        SVector::<f64, 4>::repeat(7.0),
        SVector::<f64, 4>::repeat(7.0),
    );
    let ea = jit.accelerations(&q, &q, &[0.0, 0.0], &mut a);
    let mut compiled = compiled;
    compiled
        .set_parameters(&[0.0; 5])
        .expect("zero parameters are accepted");
    let eb = compiled.accelerations(&q, &q, &[0.0, 0.0], &mut b);
    assert!(ea.is_err(), "{ea:?}");
    assert_eq!(format!("{ea:?}"), format!("{eb:?}"));
    assert_eq!(a, SVector::<f64, 4>::repeat(7.0), "qdd untouched");
}

#[test]
fn jit_beam_particle_8_element_kernels_equal_its_compiled_kernel() {
    let eom = model_file("beam_particle_8");
    let mut native = InterpretedModel::new(&eom).expect("the model interprets");
    assert!(native.compile_mesh().expect("the element programs compile"));
    assert!(native.mesh_is_native());
    let mut compiled = BeamParticle8::new(Default::default());
    let iu = compiled
        .coordinates()
        .iter()
        .position(|c| c == "u")
        .expect("the particle's coordinate");
    let il = compiled
        .parameters()
        .iter()
        .position(|p| p == "l")
        .expect("the beam's length");
    agree_on(&mut native, &mut compiled, Some((iu, il)));
    // The accelerations in arrow storage: natively by the factors of the fixed part of M and
    // the element's changing part, as the compiled mesh runs them (the same element
    // programs: to 1e-13), and against the interpreter's, which assembles and factors M whole
    // (another order of the same operations: to 1e-12, as the assembly's own tests compare
    // the two solves).
    let mut native = InterpretedModel::<Dyn>::new(&eom).expect("the model interprets");
    assert!(native.compile_mesh().expect("the element programs compile"));
    let mut mesh = InterpretedModel::<Dyn>::new(&eom).expect("the model interprets");
    assert!(!mesh.mesh_is_native());
    let mut compiled_mesh = flexlink::kernels::BeamParticle8Mesh::new(Default::default());
    let mut rng = Rng(0x51ed_2701_f00d_cafe);
    let n = mesh.coordinates().len();
    for round in 0..40 {
        let params: Vec<f64> = (0..5).map(|_| rng.range(0.5, 2.0)).collect();
        native.set_parameters(&params).expect("parameters");
        mesh.set_parameters(&params).expect("parameters");
        compiled_mesh.set_parameters(&params).expect("parameters");
        let mut q = DVector::from_fn(n, |_, _| rng.range(-0.1, 0.1));
        // The particle on the beam: `u` in (0, l).
        q[iu] = rng.range(0.05, 0.95) * params[il];
        let qd = DVector::from_fn(n, |_, _| rng.range(-2.0, 2.0));
        let u = [rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)];
        let (mut a, mut b, mut c) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
        assert!(native.accelerations(&q, &qd, &u, &mut a).expect("solves"));
        assert!(mesh.accelerations(&q, &qd, &u, &mut b).expect("solves"));
        assert!(compiled_mesh
            .accelerations(&q, &qd, &u, &mut c)
            .expect("solves"));
        same(
            &format!("accelerations against the compiled mesh (round {round})"),
            a.as_slice(),
            c.as_slice(),
        );
        let scale = b.amax();
        for (k, (x, y)) in a.iter().zip(b.iter()).enumerate() {
            assert!(
                (x - y).abs() <= 1e-12 * scale,
                "accelerations against the interpreter (round {round})[{k}]: {x:e}, {y:e}"
            );
        }
    }
}

#[test]
fn a_model_on_a_mesh_is_refused_by_name() {
    let eom = model_file("beam_particle_8");
    let err = JitModel::<flexlink::model::Dyn>::new(&eom).unwrap_err();
    assert!(err.to_string().contains("`beam_particle_8`"), "{err}");
}

#[test]
fn wrong_input_lengths_are_errors_not_panics() {
    let eom = model_file("beam_particle");
    let jit = JitModel::<Const<4>>::new(&eom).expect("the model compiles");
    let q = SVector::<f64, 4>::zeros();
    let mut out = Evaluation::zeros();
    assert!(jit.eval(&q, &q, &[0.0], &mut out).is_err());
    assert!(jit.eval_outputs(&q, &q, &mut [0.0; 9]).is_err());
    assert!(jit.eval_shapes(&q, &mut [0.0; 1]).is_err());
}

#[test]
fn the_compiled_model_runs_on_several_threads_at_once() {
    fn shared<T: Send + Sync>(_: &T) {}
    let eom = model_file("two_link_flexible");
    let mut jit = JitModel::<Const<10>>::new(&eom).expect("the model compiles");
    jit.set_parameters(&vec![1.0; jit.parameters().len()])
        .expect("parameters");
    shared(&jit);
    let q = SVector::<f64, 10>::repeat(0.1);
    let u = vec![0.5; jit.inputs().len()];
    let mut want = SVector::<f64, 10>::zeros();
    jit.accelerations(&q, &q, &u, &mut want).expect("solves");
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                let mut got = SVector::<f64, 10>::zeros();
                for _ in 0..1000 {
                    jit.accelerations(&q, &q, &u, &mut got).expect("solves");
                    assert_eq!(got, want);
                }
            });
        }
    });
    // The code outlives the model it came from while a clone holds it.
    let copy = jit.clone();
    drop(jit);
    let mut got = SVector::<f64, 10>::zeros();
    copy.accelerations(&q, &q, &u, &mut got).expect("solves");
    assert_eq!(got, want);
}

#[test]
fn the_loader_runs_each_evaluator_asked_for_and_falls_back_with_one_line() {
    use flexlink::simulate::load_model_with;
    use flexlink::Evaluator;
    let read = |name: &str| {
        let path =
            std::path::PathBuf::from(format!("{}/model/{name}.flex", env!("CARGO_MANIFEST_DIR")));
        let text = std::fs::read_to_string(&path).expect("model file");
        (path, text)
    };
    let (path, text) = read("two_link_flexible");
    for (asked, ran) in [
        (Evaluator::Jit, Evaluator::Jit),
        (Evaluator::Interpreter, Evaluator::Interpreter),
        (Evaluator::Compiled, Evaluator::Compiled),
    ] {
        let loaded = load_model_with(&path, &text, asked).expect("loads");
        assert_eq!((loaded.kind, loaded.fallback.as_deref()), (ran, None));
        assert_eq!(loaded.model.dimension(), 10);
    }
    // A mesh: its element kernels compiled at run time, nothing to note.
    let (path, text) = read("beam_particle_8");
    let text = format!("{text}\n// a comment: no longer the text the kernel was built from\n");
    let loaded = load_model_with(&path, &text, Evaluator::Jit).expect("loads");
    assert_eq!(
        (loaded.kind, loaded.fallback.as_deref()),
        (Evaluator::Jit, None)
    );
    assert_eq!(loaded.model.dimension(), 18);
    // `compiled` for a model the binary was not built from: compiled at run time, noted.
    let (path, text) = read("beam_particle");
    let text = format!("{text}\n// edited\n");
    let loaded = load_model_with(&path, &text, Evaluator::Compiled).expect("loads");
    assert_eq!(loaded.kind, Evaluator::Jit);
    assert!(loaded.fallback.is_some());
    assert_eq!("jit".parse::<Evaluator>(), Ok(Evaluator::Jit));
    assert_eq!(Evaluator::Interpreter.as_str(), "interpreter");
    let err = "llvm".parse::<Evaluator>().unwrap_err();
    assert_eq!(
        err.to_string(),
        "unknown evaluator `llvm`: expected `jit`, `interpreter` or `compiled`"
    );
}

#[test]
fn a_dynamic_model_is_built_for_each_evaluator() {
    use flexlink::evaluator::{dynamic_model, DynamicModelError};
    use flexlink::Evaluator;
    let eom = model_file("beam_particle");
    let mut jit = dynamic_model(&eom, Evaluator::Jit).expect("builds");
    let mut interpreted = dynamic_model(&eom, Evaluator::Interpreter).expect("builds");
    assert_eq!(
        (jit.evaluator, interpreted.evaluator),
        (Evaluator::Jit, Evaluator::Interpreter)
    );
    let p = [0.5, 20.0, 1.0, 0.1, 9.81];
    jit.model.set_parameters(&p).expect("parameters");
    interpreted.model.set_parameters(&p).expect("parameters");
    let q = nalgebra::DVector::from_vec(vec![0.01, 0.02, 0.5, 0.3]);
    let qd = nalgebra::DVector::from_vec(vec![0.1, -0.2, 0.3, 1.0]);
    let dim = flexlink::model::Dyn(4);
    let (mut a, mut b) = (
        Evaluation::with_dimension(dim),
        Evaluation::with_dimension(dim),
    );
    jit.model.eval(&q, &qd, &[1.0, 0.5], &mut a).expect("eval");
    interpreted
        .model
        .eval(&q, &qd, &[1.0, 0.5], &mut b)
        .expect("eval");
    same("rhs", a.rhs.as_slice(), b.rhs.as_slice());
    same("mass", a.mass.as_slice(), b.mass.as_slice());
    assert!(matches!(
        dynamic_model(&eom, Evaluator::Compiled),
        Err(DynamicModelError::NotCompiledIn { .. })
    ));
}
