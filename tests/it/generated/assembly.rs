//! The run-time assembly of the eight-element model's element kernels into arrow storage
//! (`benches/common/mesh_beam.rs`, what `benches/mesh.rs` measures) equals the emitted dense
//! `eval` at eight elements, and its O(N) solve equals the dense solve at every size.

use flexlink::dynamics::cholesky_solve;
use flexlink_kernels::beam_particle_8 as k;
use nalgebra::{DMatrix, DVector};

#[path = "../../../benches/common/mesh_beam.rs"]
#[allow(dead_code)]
pub(crate) mod mesh_beam;

use mesh_beam::{state, MeshBeam};

const PARAMS: [f64; 5] = [0.5, 20.0, 1.0, 0.1, 9.81];

#[test]
fn run_time_assembly_of_eight_elements_equals_the_emitted_kernel() {
    let p = k::Params::from_array(PARAMS);
    let mut beam = MeshBeam::new(k::ELEMENTS, p);
    // The particle inside elements 0, 3 and 7, and on the node between elements 4 and 5.
    for u in [0.07, 0.4, 0.625, 0.93] {
        let (q, qd) = state(k::N, u, 0.3);
        let inputs = [0.4, -0.2];
        beam.assemble(&q, &qd, &inputs);
        assert!(!beam.mass.has_outside());
        let (qa, qda): ([f64; k::N], [f64; k::N]) = (
            q.clone().try_into().unwrap(),
            qd.clone().try_into().unwrap(),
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
                let d = (beam.mass.get(i, j) - dense.mass[i][j]).abs();
                assert!(
                    d <= 1e-13 * scale,
                    "u = {u}: M[{i}][{j}] {} vs {}",
                    beam.mass.get(i, j),
                    dense.mass[i][j]
                );
            }
            let f = dense.rhs[i] - (0..k::N).map(|j| dense.stiffness[i][j] * q[j]).sum::<f64>();
            let scale = f.abs().max(1.0);
            assert!(
                (beam.rhs[i] - f).abs() <= 1e-12 * scale,
                "u = {u}: F[{i}] {} vs {f}",
                beam.rhs[i]
            );
        }
    }
}

#[test]
fn arrow_and_window_solves_of_the_assembled_beam_equal_the_dense_solve() {
    let p = k::Params::from_array(PARAMS);
    for elements in [1, 2, 3, 8, 64] {
        let mut beam = MeshBeam::new(elements, p);
        assert!(
            beam.window.is_some(),
            "the beam's mass is fixed outside the corner"
        );
        let n = beam.dimension();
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
            let (mut arrow, mut window) = (vec![0.0; n], vec![0.0; n]);
            assert!(beam.assembled_accelerations(&q, &qd, &inputs, &mut arrow));
            assert!(beam.accelerations(&q, &qd, &inputs, &mut window));
            beam.assemble(&q, &qd, &inputs);
            let m = DMatrix::from_fn(n, n, |i, j| beam.mass.get(i, j));
            let f = DVector::from_column_slice(&beam.rhs);
            let dense = cholesky_solve(&m, &f).expect("positive definite");
            let scale = dense.amax().max(1.0);
            for i in 0..n {
                for (name, x) in [("arrow", &arrow), ("window", &window)] {
                    assert!(
                        (x[i] - dense[i]).abs() <= 1e-12 * scale,
                        "N = {elements}, u = {u}, {name}: {i}: {} vs {}",
                        x[i],
                        dense[i]
                    );
                }
            }
        }
    }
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
