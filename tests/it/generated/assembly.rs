//! The product path of compiled meshes (`flexlink::kernels::BeamParticle8Mesh`: the element
//! kernels of the eight-element model assembled in arrow storage, what `simulate` runs and
//! `benches/mesh.rs` measures) equals the emitted dense `eval` at eight elements, its O(N)
//! solves equal the dense solve at every size, and its residual and arrow Newton matrix equal
//! the dense ones formed from the same model.

use flexlink::integrate::newton_matrix;
use flexlink::kernels::BeamParticle8Mesh;
use flexlink::linalg::cholesky_solve;
use flexlink::linalg::ArrowLu;
use flexlink::model::Jacobians;
use flexlink::model::{Dyn, Evaluation, Model};
use flexlink_kernels::beam_particle_8 as k;
use nalgebra::{DMatrix, DVector};

const PARAMS: [f64; 5] = [0.5, 20.0, 1.0, 0.1, 9.81];

/// The state the term-by-term check evaluates, shared with the mesh benchmark.
pub(crate) use super::term_by_term::term_by_term_check::state;

#[test]
fn run_time_assembly_of_eight_elements_equals_the_emitted_kernel() {
    let p = k::Params::from_array(PARAMS);
    let model = BeamParticle8Mesh::new(p);
    assert_eq!(model.coordinates().len(), k::N);
    // The particle inside elements 0, 3 and 7, and on the node between elements 4 and 5.
    for u in [0.07, 0.4, 0.625, 0.93] {
        let (q, qd) = state(k::N, u, 0.3);
        let inputs = [0.4, -0.2];
        let mut ev = Evaluation::with_dimension(Dyn(k::N));
        model.eval(&q, &qd, &inputs, &mut ev).expect("evaluates");
        let (qa, qda): ([f64; k::N], [f64; k::N]) = (
            q.as_slice().try_into().unwrap(),
            qd.as_slice().try_into().unwrap(),
        );
        let mut dense = k::Output::ZERO;
        k::eval(&p, &qa, &qda, &inputs, &mut dense);
        let scale = dense
            .mass
            .iter()
            .flatten()
            .fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..k::N {
            for j in 0..k::N {
                for (name, a, b) in [
                    ("M", ev.mass[(i, j)], dense.mass[i][j]),
                    ("K", ev.stiffness[(i, j)], dense.stiffness[i][j]),
                ] {
                    assert!(
                        (a - b).abs() <= 1e-13 * scale.max(b.abs()),
                        "u = {u}: {name}[{i}][{j}] {a} vs {b}"
                    );
                }
            }
            assert!(
                (ev.rhs[i] - dense.rhs[i]).abs() <= 1e-12 * dense.rhs[i].abs().max(1.0),
                "u = {u}: r[{i}] {} vs {}",
                ev.rhs[i],
                dense.rhs[i]
            );
        }
        let energy = model.energies(&q, &qd).expect("evaluates").expect("a mesh");
        assert!((energy.0 - dense.kinetic).abs() <= 1e-13 * dense.kinetic.abs().max(1.0));
        assert!((energy.1 - dense.potential).abs() <= 1e-13 * dense.potential.abs().max(1.0));
    }
}

#[test]
fn arrow_and_window_solves_of_the_assembled_beam_equal_the_dense_solve() {
    let p = k::Params::from_array(PARAMS);
    for elements in [1, 2, 3, 8, 64] {
        let model = BeamParticle8Mesh::with_elements(elements, p).expect("re-meshable");
        let n = model.coordinates().len();
        assert_eq!(n, 2 * elements + 2);
        let step = 1.0 / elements as f64;
        // Inside the first and the last element, at a node, inside a middle element.
        for u in [
            0.3 * step,
            1.0 - 0.4 * step,
            step * (elements / 2) as f64,
            0.61,
        ] {
            let (q, qd) = state(n, u, 0.3);
            let inputs = [0.4, -0.2];
            let (mut arrow, mut window) = (DVector::zeros(n), DVector::zeros(n));
            model
                .mesh()
                .assembled_accelerations(q.as_slice(), qd.as_slice(), &inputs, arrow.as_mut_slice())
                .expect("positive definite");
            assert!(model
                .accelerations(&q, &qd, &inputs, &mut window)
                .expect("solves"));
            let mut ev = Evaluation::with_dimension(Dyn(n));
            model.eval(&q, &qd, &inputs, &mut ev).expect("evaluates");
            let f = &ev.rhs - &ev.stiffness * &q;
            // The beam's stiff modes make M badly conditioned at 64 elements (the
            // accelerations reach 3e8): the solves are held to a normwise backward error at
            // round-off, `|M x - F| <= 4 n eps (|M| |x| + |F|)` in the largest entries, against
            // the dense M and F the same model forms independently.
            let dense = cholesky_solve(&ev.mass, &f).expect("positive definite");
            let norm_m = ev.mass.abs().row_sum().amax();
            for (name, x) in [("arrow", &arrow), ("window", &window), ("dense", &dense)] {
                let r = (&ev.mass * x - &f).amax();
                let bound = 4.0 * n as f64 * f64::EPSILON * (norm_m * x.amax() + f.amax());
                assert!(
                    r <= bound,
                    "N = {elements}, u = {u}, {name}: residual {r:e} above {bound:e}"
                );
            }
            // The residual of an implicit step and Newton's matrix, in arrow storage, against
            // the dense ones of the same model.
            let x = DVector::from_fn(n, |i, _| 0.3 * (i as f64).sin());
            let mut residual = DVector::zeros(n);
            assert!(model
                .mesh_residual((&q, &qd, &inputs), &x, &mut residual)
                .expect("evaluates"));
            let expected = &ev.mass * &x - &f;
            // Round-off of the sums it is made of: `M x`, `K q` (the beam's stiffness is
            // EI N^3) and `r`.
            let scale =
                norm_m * x.amax() + ev.stiffness.abs().row_sum().amax() * q.amax() + ev.rhs.amax();
            let d = (&residual - &expected).amax();
            assert!(
                d <= 4.0 * n as f64 * f64::EPSILON * scale,
                "residual, N = {elements}: {d:e} of {scale:e}"
            );
            let (c_q, c_v) = (2.5e-7, 1e-3);
            let mut lu = ArrowLu::new(&model.mass_structure().expect("a mesh"));
            let mut rhs_input = vec![0.0; 2 * n];
            assert!(model
                .mesh_newton_matrix((&q, &qd, &inputs), &x, (c_q, c_v), &mut lu, &mut rhs_input)
                .expect("evaluates"));
            let mut j = Jacobians::with_dimension(Dyn(n), 2);
            assert!(model
                .eval_jacobians(&q, &qd, &inputs, &x, &mut j)
                .expect("evaluates"));
            assert_eq!(rhs_input, j.rhs_input);
            let mut a = DMatrix::zeros(n, n);
            newton_matrix(&ev.mass, &ev.stiffness, &j, c_q, c_v, &mut a);
            let b = DVector::from_fn(n, |i, _| (i as f64 * 0.7).cos());
            let norm = lu.norm().expect("inside the pattern");
            lu.factor(norm).expect("regular");
            let mut y = b.clone();
            lu.solve_in_place(y.as_mut_slice());
            // Held to a normwise backward error at round-off against the dense Newton
            // matrix (its condition number reaches 1e7 at 64 elements).
            let r = (&a * &y - &b).amax();
            let bound =
                4.0 * n as f64 * f64::EPSILON * (a.abs().row_sum().amax() * y.amax() + b.amax());
            assert!(
                r <= bound,
                "Newton solve, N = {elements}: residual {r:e} above {bound:e}"
            );
        }
    }
}

#[test]
fn a_kernel_off_its_own_mesh_names_the_field_anew_and_rejects_no_elements() {
    let p = k::Params::from_array(PARAMS);
    let model = BeamParticle8Mesh::with_elements(3, p).expect("re-meshable");
    assert_eq!(
        model.coordinates(),
        ["q1", "q2", "q3", "q4", "q5", "q6", "u", "theta"]
    );
    let e = BeamParticle8Mesh::with_elements(0, p).expect_err("no elements");
    assert_eq!(
        e.to_string(),
        "a mesh of model `beam_particle_8` needs at least one element"
    );
}

#[test]
fn the_changing_part_of_an_element_equals_the_whole_element_kernel() {
    let p = k::Params::from_array(PARAMS);
    let mut seed = 3u64;
    let mut random = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    // The hub angle's mass entry changes with the deflection; nothing else does.
    assert_eq!(k::ELEMENT_MASS_CHANGING, [(5, 5)]);
    for _ in 0..20 {
        let (x_e, h_e) = (random() + 0.5, 0.1 + 0.2 * (random() + 0.5));
        let qe: [f64; k::NE] = std::array::from_fn(|_| random());
        let qde: [f64; k::NE] = std::array::from_fn(|_| random());
        let mut whole = k::ElementTerms::ZERO;
        k::mass_and_rhs_element(&p, x_e, h_e, &qe, &qde, &mut whole);
        let mut shared = [0.0; k::ELEMENT_SHARED];
        k::element_shared(&p, &qe, &qde, &mut shared);
        // Written, not added: a buffer holding the last element's values is overwritten.
        let mut change = k::ElementChange {
            rhs: [1e3; k::NE],
            mass: [1e3; k::ELEMENT_MASS_CHANGES],
        };
        k::rhs_and_changing_mass_element(&p, x_e, h_e, &qe, &qde, &shared, &mut change);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-13 * a.abs().max(b.abs()).max(1e-300);
        for i in 0..k::NE {
            assert!(
                close(change.rhs[i], whole.rhs[i]),
                "r[{i}] {} vs {}",
                change.rhs[i],
                whole.rhs[i]
            );
        }
        for (&(i, j), v) in k::ELEMENT_MASS_CHANGING.iter().zip(&change.mass) {
            assert!(
                close(*v, whole.mass[i][j]),
                "M[{i}][{j}] {v} vs {}",
                whole.mass[i][j]
            );
        }
    }
}
