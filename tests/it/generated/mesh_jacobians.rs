//! The emitted Jacobians of mesh models (element kernels assembled over the mesh) against
//! central differences of the emitted `mass_and_rhs` and against the model's exact
//! term-by-term Jacobian expressions, at random states with the particle on every node and
//! inside every element, on one, two and eight elements; the interpreter's on sixty-four.

use flexlink::kernels::{BeamParticle8, InterpretedModel};
use flexlink::model::Jacobians;
use flexlink::model::{Const, Dyn, Evaluation, Model};
use flexlink_codegen::equations::jacobian::JacobianBlock;
use flexlink_codegen::{EquationsOfMotion, Expr};
use nalgebra::DVector;

/// The kernels of one and two elements, expanded in place.
#[allow(unexpected_cfgs, missing_docs)]
mod one {
    flexlink_macros::model!("tests/data/beam_particle_1.flex");
}
#[allow(unexpected_cfgs, missing_docs)]
mod two {
    flexlink_macros::model!("tests/data/beam_particle_2.flex");
}

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// The sum of the absolute values of the terms of `e`: the scale of its rounding errors.
fn scale(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
    e.terms()
        .map(|(m, c)| {
            Expr::monomial(m.clone(), c.clone())
                .eval(env)
                .unwrap_or(f64::NAN)
                .abs()
        })
        .sum()
}

fn source(file: &str) -> EquationsOfMotion {
    let path = format!("{}/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render(file, &text)))
}

/// One random state: parameters, coordinates (the particle at `u`), velocities,
/// accelerations, inputs.
struct State {
    params: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    inputs: Vec<f64>,
}

impl State {
    /// State `k` of a run: the particle on node `k / 3` every third state, inside element
    /// `k % n` otherwise; `u` is coordinate `iu`.
    fn new(eom: &EquationsOfMotion, rng: &mut Rng, k: usize, iu: usize) -> State {
        let n = eom.coordinates.len();
        let elements = eom.elements().map_or(1, |el| el.elements);
        let params = vec![
            rng.range(0.3, 1.0),
            rng.range(5.0, 30.0),
            rng.range(0.5, 2.0),
            rng.range(0.05, 0.5),
            9.81,
        ];
        let l = params[2];
        let mut q: Vec<f64> = (0..n).map(|_| rng.range(-0.1, 0.1)).collect();
        q[iu] = if k % 3 == 0 {
            (k / 3 % (elements + 1)) as f64 * l / elements as f64
        } else {
            l * ((k % elements) as f64 + rng.range(0.05, 0.95)) / elements as f64
        };
        State {
            params,
            q,
            qd: (0..n).map(|_| rng.range(-2.0, 2.0)).collect(),
            qdd: (0..n).map(|_| rng.range(-5.0, 5.0)).collect(),
            inputs: (0..eom.inputs.len())
                .map(|_| rng.range(-5.0, 5.0))
                .collect(),
        }
    }

    fn env<'a>(&'a self, eom: &'a EquationsOfMotion) -> impl Fn(&str) -> Option<f64> + 'a {
        move |name: &str| {
            let names = eom.coordinate_names();
            let at = |list: &[&str], n: &str| list.iter().position(|x| *x == n);
            if let Some(i) = at(&eom.parameter_names(), name) {
                return Some(self.params[i]);
            }
            if let Some(i) = at(&eom.input_names(), name) {
                return Some(self.inputs[i]);
            }
            if let Some(i) = name.strip_suffix("_ddot").and_then(|c| at(&names, c)) {
                return Some(self.qdd[i]);
            }
            if let Some(i) = name.strip_suffix("_dot").and_then(|c| at(&names, c)) {
                return Some(self.qd[i]);
            }
            at(&names, name).map(|i| self.q[i])
        }
    }
}

/// The four blocks `[dr/dq, dr/dq', dr/du, (dM/dq) qdd]` of a kernel's `Jacobians` as rows.
type Blocks = [Vec<Vec<f64>>; 4];

/// `M qdd` or `M` (row-major) and `r` at one state.
type Pair = (Vec<f64>, Vec<f64>);

/// `M` (row-major) and `r` of a model at `(q, qd, inputs)`.
type MassAndRhs<'a> = &'a dyn Fn(&[f64], &[f64], &[f64]) -> Pair;

/// The model's term-by-term Jacobian blocks: the base terms and each element's.
type Exact = (JacobianBlock, Vec<JacobianBlock>);

/// The term-by-term blocks of `eom`.
fn exact(eom: &EquationsOfMotion) -> Exact {
    let elements = eom.regions().map_or(0, |r| r.pieces.len());
    let pieces = (0..elements)
        .map(|e| eom.element_jacobian_block(e).expect("an element block"))
        .collect();
    (eom.jacobian_block(), pieces)
}

/// Checks `jacobians` against the model's exact term-by-term blocks and central differences
/// of `mass_and_rhs` (`M qdd` and `r`); returns the worst relative errors.
fn check(
    eom: &EquationsOfMotion,
    exact: &Exact,
    s: &State,
    iu: usize,
    jacobians: &Blocks,
    mass_and_rhs: MassAndRhs<'_>,
    worst: &mut [f64; 2],
) {
    let env = s.env(eom);
    let regions = eom.regions().expect("a particle on the mesh");
    let e = eom.element(regions, &env).expect("on the mesh");
    let (base, piece) = (&exact.0, &exact.1[e]);
    let want = base.evaluate(&env).expect("evaluates");
    let extra = piece.evaluate(&env).expect("evaluates");
    let exprs = |b: &JacobianBlock, k: usize| match k {
        0 => b.rhs_position.clone(),
        1 => b.rhs_velocity.clone(),
        2 => b.rhs_input.clone(),
        _ => b.mass_position.clone(),
    };
    let what = ["dr/dq", "dr/dq'", "dr/du", "(dM/dq) qdd"];
    for block in 0..4 {
        let (be, pe) = (exprs(base, block), exprs(piece, block));
        for (i, row) in jacobians[block].iter().enumerate() {
            for (j, got) in row.iter().enumerate() {
                let w = want[block][i][j] + extra[block][i][j];
                let sc = scale(&be[i][j], &env) + scale(&pe[i][j], &env);
                worst[0] = worst[0].max((got - w).abs() / sc.max(f64::MIN_POSITIVE));
                assert!(
                    (got - w).abs() <= 1e-13 * sc || (sc == 0.0 && *got == 0.0),
                    "{}[{i}][{j}] on element {e}: emitted {got:e}, exact {w:e} (scale {sc:e})",
                    what[block]
                );
            }
        }
    }
    differences(eom, s, iu, jacobians, mass_and_rhs, &mut worst[1]);
}

/// Checks `jacobians` against differences of `mass_and_rhs` (`M qdd` and `r`): the
/// five-point central stencil, and across a node (the particle on one) the one-sided
/// fourth-order stencil in `u` from the element holding it, the lower one. (The terms of the
/// particle's `r` reach 1e7 before they cancel, so a plain central difference at a step
/// small enough for its truncation loses the comparison to rounding.)
fn differences(
    eom: &EquationsOfMotion,
    s: &State,
    iu: usize,
    jacobians: &Blocks,
    mass_and_rhs: MassAndRhs<'_>,
    worst: &mut f64,
) {
    let n = eom.coordinates.len();
    let e = {
        let env = s.env(eom);
        let regions = eom.regions().expect("a particle on the mesh");
        eom.element(regions, &env).expect("on the mesh")
    };
    // The particle's terms are polynomials in `s_e = (u - x_e) / h_e`: the step is a fixed
    // fraction of the element, so that the stencils' truncation does not grow with `N`.
    let h_e = s.params[2] / eom.elements().expect("elements").elements as f64;
    let on_node = {
        let r = s.q[iu] / h_e;
        (r - r.round()).abs() < 1e-12
    };
    let h = 1e-3 * h_e;
    let mqdd = |q: &[f64], qd: &[f64], u: &[f64]| {
        let (m, r) = mass_and_rhs(q, qd, u);
        let mq: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| m[i * n + j] * s.qdd[j]).sum())
            .collect();
        (mq, r)
    };
    let column = |c: usize, velocity: bool| -> Pair {
        let shifted = |d: f64| {
            let (mut q, mut qd) = (s.q.clone(), s.qd.clone());
            if velocity {
                qd[c] += d;
            } else {
                q[c] += d;
            }
            mqdd(&q, &qd, &s.inputs)
        };
        let stencil: &[(f64, f64)] = if !velocity && c == iu && on_node {
            &[
                (0.0, 25.0),
                (-1.0, -48.0),
                (-2.0, 36.0),
                (-3.0, -16.0),
                (-4.0, 3.0),
            ]
        } else {
            &[(2.0, -1.0), (1.0, 8.0), (-1.0, -8.0), (-2.0, 1.0)]
        };
        let values: Vec<(f64, Pair)> = stencil.iter().map(|(k, w)| (*w, shifted(k * h))).collect();
        let diff = |f: &dyn Fn(&Pair) -> &Vec<f64>| -> Vec<f64> {
            (0..n)
                .map(|i| values.iter().map(|(w, v)| w * f(v)[i]).sum::<f64>() / (12.0 * h))
                .collect()
        };
        (diff(&|x| &x.0), diff(&|x| &x.1))
    };
    let mut close = |got: f64, want: f64, what: String| {
        *worst = worst.max((got - want).abs() / (1.0 + want.abs()));
        assert!(
            (got - want).abs() <= 1e-6 * (1.0 + want.abs()),
            "{what} on element {e}: emitted {got:e}, differences {want:e}"
        );
    };
    #[allow(clippy::needless_range_loop)]
    for c in 0..n {
        let (dm, dr) = column(c, false);
        let (_, dv) = column(c, true);
        for i in 0..n {
            close(jacobians[0][i][c], dr[i], format!("dr/dq[{i}][{c}]"));
            close(jacobians[3][i][c], dm[i], format!("(dM/dq) qdd[{i}][{c}]"));
            close(jacobians[1][i][c], dv[i], format!("dr/dq'[{i}][{c}]"));
        }
    }
    for k in 0..s.inputs.len() {
        let at = |d: f64| {
            let mut u = s.inputs.clone();
            u[k] += d;
            mqdd(&s.q, &s.qd, &u).1
        };
        let (a, b, c, d) = (at(2.0 * h), at(h), at(-h), at(-2.0 * h));
        for i in 0..n {
            close(
                jacobians[2][i][k],
                (-a[i] + 8.0 * b[i] - 8.0 * c[i] + d[i]) / (12.0 * h),
                format!("dr/du[{i}][{k}]"),
            );
        }
    }
}

/// Runs [`check`] over `states` states of an emitted module `k` of model file `$file`.
macro_rules! emitted_mesh_test {
    ($test:ident, $k:path, $file:literal, $states:expr) => {
        #[test]
        fn $test() {
            use $k as k;
            let eom = source($file);
            assert_eq!(eom.coordinates.len(), k::N);
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ k::N as u64);
            let mut worst = [0.0f64; 2];
            let blocks_of = exact(&eom);
            for i in 0..$states {
                let s = State::new(&eom, &mut rng, i, k::U);
                let p = k::Params::from_array(std::array::from_fn(|i| s.params[i]));
                let arr = |v: &[f64]| -> [f64; k::N] { std::array::from_fn(|i| v[i]) };
                let inputs: [f64; k::NU] = std::array::from_fn(|i| s.inputs[i]);
                let mut j = k::Jacobians::ZERO;
                k::jacobians(&p, &arr(&s.q), &arr(&s.qd), &inputs, &arr(&s.qdd), &mut j);
                let rows = |m: &[[f64; k::N]; k::N]| m.iter().map(|r| r.to_vec()).collect();
                let blocks: Blocks = [
                    rows(&j.rhs_position),
                    rows(&j.rhs_velocity),
                    j.rhs_input.iter().map(|r| r.to_vec()).collect(),
                    rows(&j.mass_position),
                ];
                let mass_and_rhs = |q: &[f64], qd: &[f64], u: &[f64]| {
                    let (mut m, mut r) = ([[0.0; k::N]; k::N], [0.0; k::N]);
                    let u: [f64; k::NU] = std::array::from_fn(|i| u[i]);
                    k::mass_and_rhs(&p, &arr(q), &arr(qd), &u, &mut m, &mut r);
                    (m.iter().flatten().copied().collect(), r.to_vec())
                };
                check(&eom, &blocks_of, &s, k::U, &blocks, &mass_and_rhs, &mut worst);
            }
            eprintln!(
                "{}: worst |emitted - exact| / scale {:e}, |emitted - differences| / (1 + |d|) {:e}",
                $file, worst[0], worst[1]
            );
        }
    };
}

emitted_mesh_test!(
    one_element_jacobians_are_exact,
    one,
    "tests/data/beam_particle_1.flex",
    12
);
emitted_mesh_test!(
    two_element_jacobians_are_exact,
    two,
    "tests/data/beam_particle_2.flex",
    18
);
emitted_mesh_test!(
    eight_element_jacobians_are_exact,
    flexlink_kernels::beam_particle_8,
    "model/beam_particle_8.flex",
    48
);

#[test]
fn the_compiled_adapter_forwards_the_mesh_jacobians() {
    use flexlink_kernels::beam_particle_8 as k;
    let values = [0.5, 20.0, 1.0, 0.1, 9.81];
    let mut model = BeamParticle8::new(k::Params::from_array(values));
    model.set_parameters(&values).expect("parameters");
    let q: [f64; k::N] = std::array::from_fn(|i| 0.01 * i as f64 - 0.05);
    let mut q = q;
    q[k::U] = 0.43;
    let qd: [f64; k::N] = std::array::from_fn(|i| 0.3 - 0.05 * i as f64);
    let qdd: [f64; k::N] = std::array::from_fn(|i| 1.0 - 0.1 * i as f64);
    let u = [0.2, -0.1];
    let mut direct = k::Jacobians::ZERO;
    k::jacobians(
        &k::Params::from_array(values),
        &q,
        &qd,
        &u,
        &qdd,
        &mut direct,
    );
    let mut j = Jacobians::with_dimension(Const::<18>, 2);
    let v = |a: [f64; 18]| flexlink::model::Vector::<Const<18>>::from_fn(|i, _| a[i]);
    assert!(model
        .eval_jacobians(&v(q), &v(qd), &u, &v(qdd), &mut j)
        .expect("evaluates"));
    for r in 0..k::N {
        for c in 0..k::N {
            assert_eq!(j.rhs_position[(r, c)], direct.rhs_position[r][c]);
            assert_eq!(j.rhs_velocity[(r, c)], direct.rhs_velocity[r][c]);
            assert_eq!(j.mass_position[(r, c)], direct.mass_position[r][c]);
        }
        for c in 0..k::NU {
            assert_eq!(j.rhs_input[c * k::N + r], direct.rhs_input[r][c]);
        }
    }
}

#[test]
fn interpreted_jacobians_on_sixty_four_elements_match_differences_and_the_element_assembly() {
    let text = std::fs::read_to_string(format!(
        "{}/model/beam_particle_8.flex",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("model file")
    .replace("elements 8;", "elements 64;");
    let eom = EquationsOfMotion::from_source(&text).expect("derives");
    let n = eom.coordinates.len();
    let iu = eom
        .coordinate_names()
        .iter()
        .position(|c| *c == "u")
        .expect("u");
    let mut model = InterpretedModel::<Dyn>::new(&eom).expect("lowers");
    let el = eom.elements().expect("element equations");
    let rhs_blocks: Exact = (
        eom.rhs_jacobian_block(None).expect("the base block"),
        (0..64)
            .map(|e| eom.rhs_jacobian_block(Some(e)).expect("an element block"))
            .collect(),
    );
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    // Inside an element, on a node, inside another element.
    for k in [1, 6, 8] {
        let s = State::new(&eom, &mut rng, k, iu);
        model.set_parameters(&s.params).expect("parameters");
        let v = |x: &[f64]| DVector::from_column_slice(x);
        let mut j = Jacobians::with_dimension(Dyn(n), 2);
        assert!(model
            .eval_jacobians(&v(&s.q), &v(&s.qd), &s.inputs, &v(&s.qdd), &mut j)
            .expect("evaluates"));
        let env = s.env(&eom);
        let reference = el.assemble_jacobians(&eom, &env).expect("assembles");
        let blocks: Blocks = [
            (0..n)
                .map(|r| (0..n).map(|c| j.rhs_position[(r, c)]).collect())
                .collect(),
            (0..n)
                .map(|r| (0..n).map(|c| j.rhs_velocity[(r, c)]).collect())
                .collect(),
            (0..n)
                .map(|r| (0..2).map(|c| j.rhs_input[c * n + r]).collect())
                .collect(),
            (0..n)
                .map(|r| (0..n).map(|c| j.mass_position[(r, c)]).collect())
                .collect(),
        ];
        // The interpreter evaluates the term-by-term expansions: `dr/dq` and `dr/dq'` agree
        // with the element assembly to the rounding of those terms' magnitudes.
        let regions = eom.regions().expect("a particle on the mesh");
        let e = eom.element(regions, &env).expect("on the mesh");
        let (base, piece) = (&rhs_blocks.0, &rhs_blocks.1[e]);
        for b in 0..2 {
            let pick = |x: &JacobianBlock| {
                if b == 0 {
                    x.rhs_position.clone()
                } else {
                    x.rhs_velocity.clone()
                }
            };
            let (be, pe) = (pick(base), pick(piece));
            for i in 0..n {
                for c in 0..n {
                    let (got, want) = (blocks[b][i][c], reference[b][i][c]);
                    let sc = scale(&be[i][c], &env) + scale(&pe[i][c], &env);
                    assert!(
                        (got - want).abs() <= 1e-13 * sc || (sc == 0.0 && got == want),
                        "block {b} [{i}][{c}]: interpreted {got:e}, element assembly {want:e} \
                         (scale {sc:e})"
                    );
                }
            }
        }
        let mass_and_rhs = |q: &[f64], qd: &[f64], u: &[f64]| {
            let mut e = Evaluation::<Dyn>::with_dimension(Dyn(n));
            model
                .eval_dynamics(&v(q), &v(qd), u, &mut e)
                .expect("evaluates");
            let m: Vec<f64> = (0..n * n).map(|k| e.mass[(k / n, k % n)]).collect();
            (m, e.rhs.iter().copied().collect())
        };
        // On a node the one-sided difference of the interpreter's term-by-term expansions
        // (in `u` and `x_e`, not in `s_e`) is not accurate enough at this element length to
        // check against; the element assembly above is (for `dr/dq` and `dr/dq'`).
        if k % 3 == 0 {
            continue;
        }
        let mut worst = 0.0;
        differences(&eom, &s, iu, &blocks, &mass_and_rhs, &mut worst);
        eprintln!("64 elements: worst |interpreted - differences| / (1 + |d|) {worst:e}");
    }
}
