//! The arrow structure of mesh models in the implicit solve: compiled mesh kernels report it,
//! the arrow `L U` solves real Newton matrices of 8 and 64 elements as the dense LU does, and
//! HHT-alpha's trajectories with the structured and the dense solves agree.

use flexlink::codegen::EquationsOfMotion;
use flexlink::dynamics::{Dynamics, SecondOrderSystem};
use flexlink::integrate::{Hht, State, Stepper};
use flexlink::kernels::{BeamParticle8, FlexibleLink, InterpretedModel};
use flexlink::linalg::{ArrowLu, ArrowShape};
use flexlink::model::{Dyn, Model};
use flexlink_kernels::beam_particle_8 as k;
use nalgebra::{DMatrix, DVector, SVector};

use crate::generated::assembly::state;
use flexlink::kernels::BeamParticle8Mesh;

const PARAMS: [f64; 5] = [0.5, 20.0, 1.0, 0.1, 9.81];

/// HHT-alpha's `c_q`, `c_v` (`dq/dx`, `dq'/dx`) at step `h` and `alpha = -0.1`.
fn coefficients(h: f64) -> (f64, f64) {
    let alpha = -0.1;
    let beta = (1.0f64 - alpha).powi(2) / 4.0;
    let gamma = 0.5 - alpha;
    ((1.0 + alpha) * beta * h * h, (1.0 + alpha) * gamma * h)
}

/// Solves `a x = b` by the arrow `L U` of `shape` and by nalgebra's dense LU (partial
/// pivoting); the largest difference relative to the largest entry of the solution. The arrow
/// solve's backward error (its residual relative to `|a| |x|`) is asserted to be at round-off
/// level.
fn structured_vs_dense(a: &DMatrix<f64>, shape: &ArrowShape) -> f64 {
    let n = a.nrows();
    let b = DVector::from_fn(n, |i, _| (0.7 * i as f64 + 0.3).sin());
    let mut lu = ArrowLu::new(shape);
    let norm = lu.load(|i, j| a[(i, j)]).expect("inside the arrow pattern");
    lu.factor(norm).expect("regular");
    let mut x = b.clone();
    lu.solve_in_place(x.as_mut_slice());
    let y = a.clone().lu().solve(&b).expect("regular");
    let backward = (a * &x - &b).amax() / (a.amax() * x.amax());
    assert!(backward <= 1e-15, "backward error {backward:e}");
    (&x - &y).amax() / y.amax()
}

/// Whether a matrix is not symmetric (the reason for an `L U` rather than `L D L^T`).
fn asymmetry(a: &DMatrix<f64>) -> f64 {
    (a - a.transpose()).amax() / a.amax()
}

/// Newton's matrix `dR/dx` of `R(x) = M(q(x)) x - F(q(x), q'(x))` by forward differences,
/// `q(x) = q + c_q (x - x0)`, `q'(x) = q' + c_v (x - x0)`: what HHT-alpha forms for a model
/// without exact derivatives.
fn finite_difference_newton(
    residual: &mut dyn FnMut(&DVector<f64>) -> DVector<f64>,
    x0: &DVector<f64>,
) -> DMatrix<f64> {
    let n = x0.len();
    let r0 = residual(x0);
    let mut a = DMatrix::zeros(n, n);
    for j in 0..n {
        let delta = f64::EPSILON.sqrt() * x0[j].abs().max(1.0);
        let mut x = x0.clone();
        x[j] += delta;
        let r = residual(&x);
        a.set_column(j, &((r - &r0) / delta));
    }
    a
}

fn interpreted_eight() -> InterpretedModel<Dyn> {
    let text = include_str!("../../../model/beam_particle_8.flex");
    let eom = EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("model/beam_particle_8.flex", text)));
    let mut model = InterpretedModel::<Dyn>::new(&eom).unwrap();
    model.set_parameters(&PARAMS).unwrap();
    model
}

/// The default slew's laws: PD hub torque and the servo spring on the particle.
fn law(q: &[f64], qd: &[f64], out: &mut [f64]) {
    let n = q.len();
    out[0] = 0.8 * (0.8 - q[n - 1]) - 0.6 * qd[n - 1];
    out[1] = -3.0 * (q[n - 2] - 0.6) - 0.5 * qd[n - 2];
}

#[test]
fn compiled_mesh_kernels_report_their_arrow_structure() {
    let model = BeamParticle8::new(k::Params::from_array(PARAMS));
    assert_eq!(
        model.mass_structure(),
        Some(ArrowShape::hermite(k::N, k::FIELD_START, k::ELEMENTS))
    );
    assert_eq!(interpreted_eight().mass_structure(), model.mass_structure());
    assert_eq!(FlexibleLink::new(Default::default()).mass_structure(), None);
    // A structure that does not describe the kernel's coordinates is refused, not used.
    let bad = flexlink_kernel_api::ArrowStructure {
        band_start: 0,
        band_len: 16,
        bandwidth: 3,
        border: &[17],
    };
    assert_eq!(ArrowShape::from_kernel(&bad, 18), None);
    let long = flexlink_kernel_api::ArrowStructure {
        band_len: 18,
        ..bad
    };
    assert_eq!(ArrowShape::from_kernel(&long, 18), None);
}

#[test]
fn the_arrow_lu_solves_real_newton_matrices_of_eight_elements_as_the_dense_lu_does() {
    let shape = ArrowShape::hermite(k::N, k::FIELD_START, k::ELEMENTS);
    let (c_q, c_v) = coefficients(1e-3);
    for u in [0.07, 0.61, 0.625] {
        let (q, qd) = state(k::N, u, 0.3);
        // Exact: the interpreted model's derivatives, the input laws' columns included.
        let model = interpreted_eight();
        let mut sys = Dynamics::new(
            &model,
            |_: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
                law(q.as_slice(), qd.as_slice(), out)
            },
        );
        let mut x = DVector::zeros(k::N);
        sys.acceleration(0.0, &q, &qd, &mut x).unwrap();
        let mut a = DMatrix::zeros(k::N, k::N);
        assert!(sys
            .newton_matrix(0.0, &q, &qd, &x, c_q, c_v, &mut a)
            .unwrap());
        assert!(asymmetry(&a) > 1e-9, "u = {u}: symmetric?");
        let d = structured_vs_dense(&a, &shape);
        assert!(d <= 1e-12, "u = {u}: exact Newton matrix, {d:e}");
        // By finite differences on the compiled kernel (no exact derivatives emitted yet).
        let compiled = BeamParticle8::new(k::Params::from_array(PARAMS));
        let mut csys = Dynamics::new(
            &compiled,
            |_: f64, q: &SVector<f64, 18>, qd: &SVector<f64, 18>, out: &mut [f64]| {
                law(q.as_slice(), qd.as_slice(), out)
            },
        );
        let (qs, qds) = (
            SVector::<f64, 18>::from_column_slice(q.as_slice()),
            SVector::<f64, 18>::from_column_slice(qd.as_slice()),
        );
        let mut residual = |xt: &DVector<f64>| {
            let dx = SVector::<f64, 18>::from_column_slice((xt - &x).as_slice());
            let (q1, v1) = (qs + dx * c_q, qds + dx * c_v);
            let (mut m, mut f) = (nalgebra::SMatrix::<f64, 18, 18>::zeros(), SVector::zeros());
            csys.mass_and_force(0.0, &q1, &v1, &mut m, &mut f).unwrap();
            let r = m * SVector::<f64, 18>::from_column_slice(xt.as_slice()) - f;
            DVector::from_column_slice(r.as_slice())
        };
        let a = finite_difference_newton(&mut residual, &x);
        let d = structured_vs_dense(&a, &shape);
        assert!(
            d <= 1e-12,
            "u = {u}: finite-difference Newton matrix, {d:e}"
        );
    }
}

#[test]
fn the_arrow_lu_solves_the_newton_matrix_of_64_elements_as_the_dense_lu_does() {
    // The eight-element model's element kernels assembled for 64 elements (130 coordinates),
    // Newton's matrix by finite differences of the assembled residual.
    let model = BeamParticle8Mesh::with_elements(64, k::Params::from_array(PARAMS)).unwrap();
    let n = model.coordinates().len();
    let shape = model.mass_structure().unwrap();
    let (c_q, c_v) = coefficients(1e-3);
    for u in [0.61, 0.625] {
        let (q, qd) = state(n, u, 0.3);
        let mut inputs = [0.0; 2];
        law(q.as_slice(), qd.as_slice(), &mut inputs);
        let mut x0 = DVector::zeros(n);
        assert!(model.accelerations(&q, &qd, &inputs, &mut x0).unwrap());
        let mut residual = |xt: &DVector<f64>| {
            let q1 = &q + (xt - &x0) * c_q;
            let v1 = &qd + (xt - &x0) * c_v;
            let mut u = [0.0; 2];
            law(q1.as_slice(), v1.as_slice(), &mut u);
            let mut r = DVector::zeros(n);
            assert!(model.mesh_residual((&q1, &v1, &u), xt, &mut r).unwrap());
            r
        };
        let a = finite_difference_newton(&mut residual, &x0);
        assert!(asymmetry(&a) > 1e-9, "u = {u}: symmetric?");
        // This matrix's condition number is 1.3e7: any two backward-stable solves differ by
        // up to cond * eps = 3e-9 relative, and how close they come depends on the rounding
        // in the difference matrix itself. So the arrow solve is held to what two dense LUs
        // achieve on the same matrix (partial against full pivoting), and to 1e-10, thirty
        // times below the bound. Measured with the element programs: arrow / dense 1.1e-11,
        // dense / dense 1.5e-11 at u = 0.61 (3.8e-12 and 3.5e-12 with the expanded particle
        // programs, whose difference matrix rounds otherwise). The backward error (asserted
        // in `structured_vs_dense`) is at round-off, 4e-17.
        let d = structured_vs_dense(&a, &shape);
        let pivots = {
            let b = DVector::from_fn(n, |i, _| (0.7 * i as f64 + 0.3).sin());
            let y = a.clone().lu().solve(&b).unwrap();
            let z = a.clone().full_piv_lu().solve(&b).unwrap();
            (&y - &z).amax() / y.amax()
        };
        assert!(
            d <= 1e-10 && d <= 4.0 * pivots.max(1e-13),
            "u = {u}: {d:e}, dense LUs {pivots:e}"
        );
    }
}

/// HHT-alpha on the compiled eight-element beam from the static sag of `default_8_elements`
/// (Newton's matrix by finite differences), with or without the arrow structure.
fn slew(structured: bool) -> (State<nalgebra::Const<18>>, flexlink::integrate::Stats, bool) {
    let model = BeamParticle8::new(k::Params::from_array(PARAMS));
    let mut sys = Dynamics::new(
        &model,
        |_: f64, q: &SVector<f64, 18>, qd: &SVector<f64, 18>, out: &mut [f64]| {
            law(q.as_slice(), qd.as_slice(), out)
        },
    );
    let mut q0 = SVector::<f64, 18>::zeros();
    for node in 1..=k::ELEMENTS {
        let x = node as f64 / k::ELEMENTS as f64;
        let w = 0.5 * 9.81 / 20.0;
        q0[2 * node - 2] = -w * x * x * (6.0 - 4.0 * x + x * x) / 24.0;
        q0[2 * node - 1] = -w * x * (3.0 - 3.0 * x + x * x) / 6.0;
    }
    q0[k::U] = 0.2;
    let start = State::new(0.0, q0, SVector::zeros());
    let shape = structured.then(|| model.mass_structure()).flatten();
    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-10, 1e-12)
        .unwrap()
        .with_structure(shape);
    while hht.state().t < 0.3 {
        hht.step(&mut sys, 0.3).unwrap();
    }
    (*hht.state(), hht.stats(), hht.last_solve_was_structured())
}

#[test]
fn hht_trajectories_with_the_structured_and_the_dense_solve_agree() {
    let (s, s_stats, used) = slew(true);
    let (d, d_stats, dense_used) = slew(false);
    assert!(used && !dense_used);
    assert_eq!(s_stats.dense_newton, 0);
    assert_eq!(s_stats.accepted, d_stats.accepted);
    assert_eq!(s.t, d.t);
    let dq = (s.q - d.q).amax();
    let dv = (s.qd - d.qd).amax();
    // Newton stops at increments of 1e-10 relative; the two runs differ by far less.
    assert!(dq <= 1e-10 * s.q.amax(), "q differs by {dq:e}");
    assert!(dv <= 1e-8 * s.qd.amax(), "q' differs by {dv:e}");
}
