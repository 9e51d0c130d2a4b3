//! The fused `accelerations` kernels against the exact equations: the residual of the kernel's
//! `q''` in the exact `M q'' = r - K q`, computed in rational arithmetic, at random states;
//! the trait's forwarding, its refusal of bad slices, the failure value of a mass matrix that
//! is not positive definite, and the runtime's fast path.
//!
//! Tolerance: the kernel evaluates each entry of M and F = r - K q to within 1e-13 of the sum
//! of the absolute values of its terms (`kernels.rs`), and an `L D L^T` solve without pivoting
//! of a positive definite matrix is backward stable. So the exact residual is bounded by a small
//! multiple of those term scales times the solution: `|M x - F|_inf <= 1e-12 (|S_M|_inf |x|_inf
//! + |S_F|_inf)`, with `S` the term scales. A wrong solve leaves a residual of the size of F.

use flexlink::dynamics::{Dynamics, DynamicsError, SecondOrderSystem, ZeroInputs};
use flexlink::kernels::BeamParticle;
use flexlink::model::{Const, EvalError, Model};
use flexlink_codegen::{EquationsOfMotion, Expr, Rational};
use flexlink_kernel_api::{Kernel, KernelError, NotPositiveDefinite};
use nalgebra::SVector;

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

fn source(file: &str) -> EquationsOfMotion {
    let path = format!("{}/model/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render(file, &text)))
}

/// Symbol values of one state: parameters, coordinates, `<coord>_dot`, inputs.
fn bind<'a>(
    eom: &'a EquationsOfMotion,
    values: &'a [Vec<f64>; 4],
) -> impl Fn(&str) -> Option<f64> + 'a {
    move |name: &str| {
        let pos = |list: Vec<&str>| list.iter().position(|n| *n == name);
        if let Some(i) = pos(eom.parameter_names()) {
            return Some(values[0][i]);
        }
        if let Some(i) = pos(eom.coordinate_names()) {
            return Some(values[1][i]);
        }
        if let Some(c) = name.strip_suffix("_dot") {
            if let Some(i) = eom.coordinate_names().iter().position(|n| *n == c) {
                return Some(values[2][i]);
            }
        }
        pos(eom.input_names()).map(|i| values[3][i])
    }
}

/// Sum of the absolute values of the terms of `e` at the state.
fn scale(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
    e.terms()
        .map(|(m, c)| {
            let term = Expr::monomial(m.clone(), c.clone());
            term.eval(env).map_or(f64::NAN, f64::abs)
        })
        .sum()
}

/// Checks `x` against the exact equations at the state: the residual `M x - (r - K q)` in
/// rationals, bounded as the module documentation says.
fn check_residual(eom: &EquationsOfMotion, values: &[Vec<f64>; 4], x: &[f64]) {
    let env = bind(eom, values);
    let exact_env = |name: &str| env(name).and_then(Rational::from_f64);
    let exact = eom.evaluate_exact(&exact_env).expect("the state evaluates");
    let n = x.len();
    let xr: Vec<Rational> = x
        .iter()
        .map(|v| Rational::from_f64(*v).expect("finite"))
        .collect();
    let q: Vec<Rational> = values[1]
        .iter()
        .map(|v| Rational::from_f64(*v).expect("finite"))
        .collect();
    let (mut residual, mut mass_scale, mut force_scale) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..n {
        let mut r = -&exact.rhs[i];
        let mut force = scale(&eom.rhs[i], &env);
        let mut row = 0.0;
        for j in 0..n {
            r = &r + &(&exact.mass[i][j] * &xr[j]);
            r = &r + &(&exact.stiffness[i][j] * &q[j]);
            row += scale(&eom.mass[i][j], &env);
            force += scale(&eom.stiffness[i][j], &env) * values[1][j].abs();
        }
        residual = residual.max(r.to_f64().abs());
        mass_scale = mass_scale.max(row);
        force_scale = force_scale.max(force);
    }
    let x_max = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let bound = 1e-12 * (mass_scale * x_max + force_scale);
    assert!(
        residual <= bound,
        "residual {residual:e} above {bound:e} at {values:?}: {x:?}"
    );
}

macro_rules! accelerations_test {
    ($test:ident, $module:ident, $file:literal, $states:literal, $min_solved:literal) => {
        #[test]
        fn $test() {
            use flexlink_kernels::$module as k;
            let eom = source($file);
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
            let mut solved = 0;
            for _ in 0..$states {
                let values = [
                    (0..k::NP).map(|_| rng.range(0.5, 2.0)).collect::<Vec<_>>(),
                    (0..k::N).map(|_| rng.range(-1.0, 1.0)).collect(),
                    (0..k::N).map(|_| rng.range(-2.0, 2.0)).collect(),
                    (0..k::NU).map(|_| rng.range(-5.0, 5.0)).collect(),
                ];
                let p = k::Params::from_array(std::array::from_fn(|i| values[0][i]));
                let q: [f64; k::N] = std::array::from_fn(|i| values[1][i]);
                let qd: [f64; k::N] = std::array::from_fn(|i| values[2][i]);
                let u: [f64; k::NU] = std::array::from_fn(|i| values[3][i]);
                let mut x = [f64::NAN; k::N];
                match k::accelerations(&p, &q, &qd, &u, &mut x) {
                    Ok(()) => {
                        check_residual(&eom, &values, &x);
                        solved += 1;
                    }
                    // Random parameters may leave a model's validity (the assumed-modes link
                    // with a random coupling `gamma`); then M must really fail to be positive
                    // definite, exactly.
                    Err(e) => {
                        let env = bind(&eom, &values);
                        let exact_env = |name: &str| env(name).and_then(Rational::from_f64);
                        let exact = eom.evaluate_exact(&exact_env).expect("evaluates");
                        let zero = vec![Rational::ZERO; k::N];
                        assert!(
                            flexlink_codegen::equations::solve_positive_definite(
                                &exact.mass,
                                &zero
                            )
                            .is_none(),
                            "{e} at {values:?}"
                        );
                        assert!(x.iter().all(|v| v.is_nan()), "qdd written on failure");
                    }
                }
                // The trait forwards to the same function.
                let mut y = [0.0; k::N];
                let trait_result = k::Kernel::accelerations(&p, &q, &qd, &u, &mut y);
                if trait_result == Ok(true) {
                    assert_eq!(x, y);
                }
                // Prepared once, as the runtime keeps them: the same result, bit for bit.
                let prepared = <k::Kernel as Kernel<{ k::N }>>::prepare(&p);
                assert_eq!(prepared.params(), &p);
                let mut z = [f64::NAN; k::N];
                let prepared_result =
                    k::Kernel::accelerations_prepared(&prepared, &q, &qd, &u, &mut z);
                assert_eq!(prepared_result, trait_result);
                assert_eq!(x.map(f64::to_bits), z.map(f64::to_bits));
            }
            assert!(
                solved >= $min_solved,
                "only {solved} of {} random states solved",
                $states
            );
        }
    };
}

accelerations_test!(
    beam_particle_accelerations_solve_the_exact_equations,
    beam_particle,
    "beam_particle.flex",
    24,
    16
);
accelerations_test!(
    beam_particle_seed_accelerations_solve_the_exact_equations,
    beam_particle_seed,
    "beam_particle_seed.flex",
    24,
    16
);
accelerations_test!(
    two_link_flexible_accelerations_solve_the_exact_equations,
    two_link_flexible,
    "two_link_flexible.flex",
    6,
    4
);
accelerations_test!(
    spatial_arm_accelerations_solve_the_exact_equations,
    spatial_arm,
    "spatial_arm.flex",
    6,
    4
);
accelerations_test!(
    flexible_link_accelerations_solve_the_exact_equations,
    flexible_link,
    "flexible_link.flex",
    24,
    3
);

#[test]
fn a_mass_matrix_without_mass_is_the_failure_value_and_a_runtime_error() {
    use flexlink_kernels::beam_particle as k;
    // No beam density, no particle mass: M = 0, so the first pivot is zero.
    let p = k::Params::from_array([0.0, 20.0, 1.0, 0.0, 9.81]);
    let (q, qd) = ([0.01, 0.02, 0.5, 0.3], [0.1, -0.2, 0.3, 1.0]);
    let mut x = [7.0; k::N];
    let got = k::accelerations(&p, &q, &qd, &[0.0, 0.0], &mut x);
    assert_eq!(
        got,
        Err(NotPositiveDefinite {
            pivot: k::Q1,
            value: 0.0
        })
    );
    assert_eq!(x, [7.0; k::N], "qdd untouched on failure");
    assert_eq!(
        k::Kernel::accelerations(&p, &q, &qd, &[0.0, 0.0], &mut x),
        Err(KernelError::NotPositiveDefinite(NotPositiveDefinite {
            pivot: k::Q1,
            value: 0.0
        }))
    );
    let model = BeamParticle::new(p);
    let mut out = SVector::<f64, 4>::zeros();
    let (sq, sqd) = (SVector::from(q), SVector::from(qd));
    assert!(matches!(
        model.accelerations(&sq, &sqd, &[0.0, 0.0], &mut out),
        Err(EvalError::NotPositiveDefinite { pivot: 0, .. })
    ));
    let mut sys = Dynamics::new(&model, ZeroInputs);
    let err = sys.acceleration(0.25, &sq, &sqd, &mut out).unwrap_err();
    assert!(
        matches!(&err, DynamicsError::NotPositiveDefinite { t, .. } if *t == 0.25),
        "{err}"
    );
    assert!(err.to_string().contains("u = 0.5"), "{err}");
}

#[test]
fn new_parameters_reach_the_fused_kernel_through_the_prepared_values() {
    use flexlink_kernels::beam_particle as k;
    let (first, second) = ([0.5, 20.0, 1.0, 0.1, 9.81], [0.7, 12.0, 1.4, 0.3, 9.81]);
    let mut model = BeamParticle::new(k::Params::from_array(first));
    model.set_parameters(&second).expect("five parameters");
    let fresh = BeamParticle::new(k::Params::from_array(second));
    let old = BeamParticle::new(k::Params::from_array(first));
    let q = SVector::from([0.01, -0.02, 0.6, 0.3]);
    let qd = SVector::from([0.1, 0.2, -0.3, 0.5]);
    let solve = |m: &BeamParticle| {
        let mut out = SVector::<f64, 4>::zeros();
        assert_eq!(m.accelerations(&q, &qd, &[0.3, -0.2], &mut out), Ok(true));
        out
    };
    let (changed, expected, before) = (solve(&model), solve(&fresh), solve(&old));
    assert_eq!(changed, expected);
    // A length of 1.4 instead of 1: the prepared `1 / l` alone changes every acceleration.
    assert!(
        (0..4).all(|i| changed[i] != before[i]),
        "{changed} vs {before}"
    );
    let mut direct = [0.0; 4];
    k::accelerations(
        &k::Params::from_array(second),
        &q.into(),
        &qd.into(),
        &[0.3, -0.2],
        &mut direct,
    )
    .expect("solves");
    assert_eq!(direct, <[f64; 4]>::from(changed));
}

#[test]
fn slices_of_the_wrong_length_are_refused_and_mesh_kernels_have_no_fused_solve() {
    use flexlink_kernels::{beam_particle as k, beam_particle_8 as k8};
    let p = k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let mut x = [0.0; k::N];
    assert_eq!(
        k::Kernel::accelerations(&p, &[0.0; 4], &[0.0; 4], &[1.0], &mut x),
        Err(KernelError::InputLength {
            expected: 2,
            got: 1
        })
    );
    let p8 = k8::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let mut x8 = [0.0; k8::N];
    let (q8, qd8) = ([0.0; k8::N], [0.0; k8::N]);
    assert_eq!(
        k8::Kernel::accelerations(&p8, &q8, &qd8, &[0.0, 0.0], &mut x8),
        Ok(false)
    );
    // A mesh kernel prepares nothing and leaves the solve to the runtime.
    let () = <k8::Kernel as Kernel<{ k8::N }>>::prepare(&p8);
    assert_eq!(
        k8::Kernel::accelerations_prepared(&(), &q8, &qd8, &[0.0, 0.0], &mut x8),
        Ok(false)
    );
}

#[test]
fn the_runtime_fast_path_agrees_with_factoring_the_mass_matrix() {
    // The same model through the fused kernel and through `eval_dynamics` plus the runtime's
    // own L D L^T (a model that hides its fused kernel).
    struct Unfused(BeamParticle);
    impl Model<Const<4>> for Unfused {
        fn name(&self) -> &str {
            self.0.name()
        }
        fn coordinates(&self) -> &[String] {
            self.0.coordinates()
        }
        fn parameters(&self) -> &[String] {
            self.0.parameters()
        }
        fn inputs(&self) -> &[String] {
            self.0.inputs()
        }
        fn set_parameters(&mut self, values: &[f64]) -> Result<(), flexlink::model::ModelError> {
            self.0.set_parameters(values)
        }
        fn eval(
            &self,
            q: &SVector<f64, 4>,
            qd: &SVector<f64, 4>,
            inputs: &[f64],
            out: &mut flexlink::model::Evaluation<Const<4>>,
        ) -> Result<(), EvalError> {
            self.0.eval(q, qd, inputs, out)
        }
        fn generalized_forces(
            &self,
            q: &SVector<f64, 4>,
            qd: &SVector<f64, 4>,
            inputs: &[f64],
            out: &mut SVector<f64, 4>,
        ) -> Result<(), EvalError> {
            self.0.generalized_forces(q, qd, inputs, out)
        }
    }
    let p = flexlink_kernels::beam_particle::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let fused = BeamParticle::new(p);
    let unfused = Unfused(BeamParticle::new(p));
    let law = |t: f64, q: &SVector<f64, 4>, _: &SVector<f64, 4>, out: &mut [f64]| {
        out[0] = 0.3 * t.cos();
        out[1] = -q[2];
    };
    let mut a = Dynamics::new(&fused, law);
    let mut b = Dynamics::new(&unfused, law);
    let mut rng = Rng(5);
    for _ in 0..50 {
        let q = SVector::<f64, 4>::from_fn(|i, _| {
            if i == 2 {
                rng.range(0.1, 1.0)
            } else {
                rng.range(-0.1, 0.1)
            }
        });
        let qd = SVector::<f64, 4>::from_fn(|_, _| rng.range(-1.0, 1.0));
        let t = rng.range(0.0, 3.0);
        let (mut x, mut y) = (SVector::zeros(), SVector::zeros());
        a.acceleration(t, &q, &qd, &mut x).unwrap();
        b.acceleration(t, &q, &qd, &mut y).unwrap();
        assert!((x - y).amax() <= 1e-10 * (1.0 + y.amax()), "{x} vs {y}");
    }
    assert_eq!((a.evaluations(), b.evaluations()), (50, 50));
}

/// `accelerations_batch` against the scalar kernel, lane by lane and bit for bit, on batches of
/// `L` random states (the failure value included: the first lane whose scalar solve fails).
macro_rules! batch_test {
    ($test:ident, $module:ident, $lanes:literal) => {
        #[test]
        fn $test() {
            use flexlink_kernels::$module as k;
            const L: usize = $lanes;
            let mut rng = Rng(0x2545_f491_4f6c_dd1d);
            for _ in 0..12 {
                let p = k::Params::from_array(std::array::from_fn(|_| rng.range(0.5, 2.0)));
                let states: Vec<([f64; k::N], [f64; k::N], [f64; k::NU])> = (0..L)
                    .map(|_| {
                        (
                            std::array::from_fn(|_| rng.range(-1.0, 1.0)),
                            std::array::from_fn(|_| rng.range(-2.0, 2.0)),
                            std::array::from_fn(|_| rng.range(-5.0, 5.0)),
                        )
                    })
                    .collect();
                let q: [[f64; L]; k::N] =
                    std::array::from_fn(|i| std::array::from_fn(|l| states[l].0[i]));
                let qd: [[f64; L]; k::N] =
                    std::array::from_fn(|i| std::array::from_fn(|l| states[l].1[i]));
                let u: [[f64; L]; k::NU] =
                    std::array::from_fn(|i| std::array::from_fn(|l| states[l].2[i]));
                let mut batch = [[7.0; L]; k::N];
                let got = k::accelerations_batch(&p, &q, &qd, &u, &mut batch);
                let mut prepared = [[7.0; L]; k::N];
                let prepared_got = k::accelerations_batch_prepared(
                    &k::Prepared::new(&p),
                    &q,
                    &qd,
                    &u,
                    &mut prepared,
                );
                assert_eq!(prepared_got, got);
                assert_eq!(
                    prepared.map(|l| l.map(f64::to_bits)),
                    batch.map(|l| l.map(f64::to_bits))
                );
                let scalar: Vec<_> = states
                    .iter()
                    .map(|(q, qd, u)| {
                        let mut x = [0.0; k::N];
                        k::accelerations(&p, q, qd, u, &mut x).map(|()| x)
                    })
                    .collect();
                match scalar.iter().position(|r| r.is_err()) {
                    None => {
                        assert_eq!(got, Ok(()));
                        for (lane, x) in scalar.iter().enumerate() {
                            let x = x.as_ref().expect("solved");
                            for i in 0..k::N {
                                assert_eq!(
                                    batch[i][lane].to_bits(),
                                    x[i].to_bits(),
                                    "lane {lane}, q''[{i}]"
                                );
                            }
                        }
                    }
                    Some(lane) => {
                        let Err(e) = scalar[lane] else { unreachable!() };
                        let Err(b) = got else {
                            panic!("batch solved where lane {lane} fails: {e}")
                        };
                        assert_eq!((b.lane, b.error.pivot), (lane, e.pivot));
                        assert_eq!(b.error.value.to_bits(), e.value.to_bits());
                        assert_eq!(batch, [[7.0; L]; k::N], "qdd untouched on failure");
                    }
                }
            }
        }
    };
}

batch_test!(
    beam_particle_batch_of_four_is_the_scalar_kernel_bit_for_bit,
    beam_particle,
    4
);
batch_test!(
    beam_particle_batch_of_three_is_the_scalar_kernel_bit_for_bit,
    beam_particle,
    3
);
batch_test!(
    beam_particle_seed_batch_is_the_scalar_kernel_bit_for_bit,
    beam_particle_seed,
    8
);
batch_test!(
    flexible_link_batch_is_the_scalar_kernel_bit_for_bit,
    flexible_link,
    4
);
batch_test!(
    two_link_flexible_batch_is_the_scalar_kernel_bit_for_bit,
    two_link_flexible,
    2
);

#[test]
fn a_batch_reports_the_first_state_whose_mass_matrix_fails() {
    use flexlink_kernels::beam_particle as k;
    let p = k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    // Lanes 0 and 1 are good states; lane 2 holds NaN; lane 3 is good again.
    let mut states = [[0.01, 0.02, 0.5, 0.3]; 4];
    states[2][1] = f64::NAN;
    let q: [[f64; 4]; k::N] = std::array::from_fn(|i| std::array::from_fn(|l| states[l][i]));
    let qd = [[0.1; 4]; k::N];
    let u = [[0.0; 4]; k::NU];
    let mut qdd = [[3.0; 4]; k::N];
    let err = k::accelerations_batch(&p, &q, &qd, &u, &mut qdd).unwrap_err();
    // The scalar kernel's failure at lane 2's state: the first pivot that reads `q2`.
    let scalar = k::accelerations(
        &p,
        &states[2],
        &[0.1; k::N],
        &[0.0; k::NU],
        &mut [0.0; k::N],
    );
    let pivot = scalar.expect_err("NaN fails").pivot;
    assert_eq!((err.lane, err.error.pivot), (2, pivot));
    assert!(err.error.value.is_nan(), "{err}");
    assert_eq!(qdd, [[3.0; 4]; k::N], "qdd untouched on failure");
    assert!(err.to_string().starts_with("state 2 of the batch"), "{err}");
}
