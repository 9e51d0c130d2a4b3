//! Free vibration of the derived flexible beam (the generated kernel of
//! `model/beam_particle.flex`) against the eigenvalues of `(K, M)` at a fixed configuration.
//!
//! Without gravity and at rest, `q1 = q2 = 0` is an equilibrium for any particle position `u`
//! and hub angle `theta`; the centrifugal and Coriolis terms of `r` are quadratic in the
//! velocities, so the linearised motion is `M(q0) q'' + K q = 0`. Its nonzero generalized
//! eigenvalues are the squared flexible frequencies of the beam on its free hub with the
//! particle at `u`. Started in the first eigenvector at a tiny amplitude, the simulated
//! period must equal `2 pi / w1`.

use std::path::Path;

use flexlink::dynamics::{Dynamics, ZeroInputs};
use flexlink::integrate::{Dopri5, State, Stepper};
use flexlink::model::{Const, Evaluation, Model};
use flexlink::simulate;
use nalgebra::{DMatrix, SVector, SymmetricEigen};

fn first_mode(model: &dyn Model<Const<4>>, q0: &SVector<f64, 4>) -> (f64, SVector<f64, 4>, f64) {
    let mut e = Evaluation::zeros();
    model
        .eval(q0, &SVector::zeros(), &[0.0, 0.0], &mut e)
        .unwrap();
    let m = DMatrix::from_fn(4, 4, |i, j| e.mass[(i, j)]);
    let k = DMatrix::from_fn(4, 4, |i, j| e.stiffness[(i, j)]);
    let l = m.clone().cholesky().unwrap().l();
    let l_inv = l.clone().try_inverse().unwrap();
    let a = &l_inv * &k * l_inv.transpose();
    let eig = SymmetricEigen::new((&a + a.transpose()) * 0.5);
    let mut order: Vec<usize> = (0..4).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    // Two rigid-body modes (u, theta) at zero, then the two flexible ones.
    assert!(eig.eigenvalues[order[1]].abs() < 1e-9 * eig.eigenvalues[order[3]]);
    let (lambda1, lambda2) = (eig.eigenvalues[order[2]], eig.eigenvalues[order[3]]);
    let v = eig.eigenvectors.column(order[2]);
    let x = l_inv.transpose() * v;
    let x = SVector::<f64, 4>::from_iterator(x.iter().copied());
    (lambda1.sqrt(), x / x.amax(), lambda2.sqrt())
}

#[test]
fn free_vibration_matches_the_eigenfrequency_of_k_and_m() {
    // What `simulate` loads for this model file: its generated kernel.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("model/beam_particle.flex");
    let loaded = simulate::load_model(&path, &std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!(loaded.evaluator.contains("generated kernel") && loaded.model.dimension() == 4);
    let mut model = flexlink::kernels::BeamParticle::new(Default::default());
    model.set_parameters(&[0.5, 20.0, 1.0, 0.1, 0.0]).unwrap(); // g = 0
    for u in [0.3, 0.8] {
        let q0 = SVector::<f64, 4>::new(0.0, 0.0, u, 0.4);
        let (w1, mode, w2) = first_mode(&model, &q0);
        assert!(w2 > 3.0 * w1 && w1 > 10.0, "w1 = {w1}, w2 = {w2}");
        let start = State::new(0.0, q0 + mode * 1e-6, SVector::zeros());
        let mut sys = Dynamics::new(&model, ZeroInputs);
        let period = 2.0 * std::f64::consts::PI / w1;
        let t_end = 10.5 * period;
        let mut st = Dopri5::new(start, 1e-12, 1e-18, None).unwrap();
        let g = |s: &State<Const<4>>| s.q[0];
        let mut crossings = Vec::new();
        let mut prev = g(st.state());
        while st.state().t < t_end {
            st.step(&mut sys, t_end).unwrap();
            let now = g(st.state());
            if prev > 0.0 && now <= 0.0 {
                let (mut a, mut b) = (st.previous_time(), st.state().t);
                for _ in 0..60 {
                    let mid = 0.5 * (a + b);
                    if g(&st.interpolate(mid)) > 0.0 {
                        a = mid
                    } else {
                        b = mid
                    }
                }
                crossings.push(a);
            }
            prev = now;
        }
        assert!(crossings.len() >= 10, "{crossings:?}");
        let measured =
            (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        let rel = (measured - period).abs() / period;
        assert!(
            rel < 1e-8,
            "u = {u}: period {measured} vs 2 pi / w1 = {period} ({rel:e})"
        );
        // The other coordinates stay in the mode shape: the second mode was not excited.
        let s = st.state();
        assert!(
            (s.q - q0).amax() < 2e-6,
            "amplitude grew: {}",
            (s.q - q0).amax()
        );
    }
}
