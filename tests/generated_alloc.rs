//! A counting global allocator proves that the kernels, their runtime adapters and the DAG
//! interpreter allocate nothing per call, Jacobian kernels and fused accelerations included.
//! This binary holds a single test so that no other test thread allocates while it counts.
#![allow(missing_docs, unreachable_pub)] // test support code, not an API
#![allow(unsafe_code)] // a counting GlobalAlloc is unsafe by definition; it only forwards to System

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use flexlink::kernels::{BeamParticle, BeamParticle8, InterpretedModel};
use flexlink::model::Jacobians;
use flexlink::model::{Const, Dyn, Evaluation, Model};
use flexlink_codegen::EquationsOfMotion;
use flexlink_kernels::beam_particle as k;
use nalgebra::{DVector, SVector};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    f();
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

#[test]
fn kernels_adapters_and_interpreter_do_not_allocate() {
    let text = include_str!("../model/beam_particle.flex");
    let eom = match EquationsOfMotion::from_source(text) {
        Ok(eom) => eom,
        Err(d) => panic!("{}", d.render("model/beam_particle.flex", text)),
    };
    let values = [1.2, 3.4, 1.1, 0.7, 9.81];
    let p = k::Params::from_array(values);
    let mut compiled = BeamParticle::new(p);
    let mut interpreted = match InterpretedModel::<Const<4>>::new(&eom) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert!(compiled.set_parameters(&values).is_ok());
    assert!(interpreted.set_parameters(&values).is_ok());
    let mut out = k::Output::ZERO;
    let mut mass = [[0.0; k::N]; k::N];
    let mut forces = [0.0; k::N];
    let mut eval = Evaluation::<Const<4>>::zeros();
    let mut q = SVector::<f64, 4>::new(0.01, 0.02, 0.5, 0.3);
    let qd = SVector::<f64, 4>::new(0.1, -0.2, 0.3, 1.0);
    let mut f = SVector::<f64, 4>::zeros();
    let mut o = [0.0; 2];
    let mut jac = k::Jacobians::ZERO;
    let mut model_jac = Jacobians::<Const<4>>::with_dimension(Const::<4>, 2);
    let qdd = SVector::<f64, 4>::new(0.3, -0.1, 0.2, 0.5);
    let mut checksum = 0.0;
    let n = allocations_during(|| {
        for step in 0..1000 {
            q[2] = 0.1 + 0.001 * step as f64;
            let qa: [f64; 4] = q.into();
            k::jacobians(&p, &qa, &qd.into(), &[1.0, -0.5], &qdd.into(), &mut jac);
            checksum += jac.rhs_position[3][2] + jac.mass_position[3][2];
            k::eval(&p, &qa, &qd.into(), &[1.0, -0.5], &mut out);
            k::mass_matrix(&p, &qa, &mut mass);
            k::generalized_forces(&p, &qa, &qd.into(), &[1.0, -0.5], &mut forces);
            let mut acc = [0.0; k::N];
            assert!(k::accelerations(&p, &qa, &qd.into(), &[1.0, -0.5], &mut acc).is_ok());
            checksum += acc[3];
            for model in [&compiled as &dyn Model<Const<4>>, &interpreted] {
                model.eval(&q, &qd, &[1.0, -0.5], &mut eval).unwrap();
                model
                    .generalized_forces(&q, &qd, &[1.0, -0.5], &mut f)
                    .unwrap();
                model.eval_outputs(&q, &qd, &mut o).unwrap();
                assert!(model
                    .eval_jacobians(&q, &qd, &[1.0, -0.5], &qdd, &mut model_jac)
                    .unwrap());
                checksum += eval.mass[(2, 2)] + f[3] + o[1] + model_jac.rhs_velocity[(3, 3)];
                if model.accelerations(&q, &qd, &[1.0, -0.5], &mut f).unwrap() {
                    checksum += f[2];
                }
            }
            checksum += out.rhs[0] + mass[3][3] + forces[3];
        }
    });
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations in 1000 evaluations");
    // The same interpreter at a dimension chosen at run time, on heap buffers sized once.
    let mut dynamic = match InterpretedModel::<Dyn>::new(&eom) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert!(dynamic.set_parameters(&values).is_ok());
    let mut eval = Evaluation::with_dimension(Dyn(4));
    let mut q = DVector::from_vec(vec![0.01, 0.02, 0.5, 0.3]);
    let qd = DVector::from_vec(vec![0.1, -0.2, 0.3, 1.0]);
    let mut f = DVector::zeros(4);
    let n = allocations_during(|| {
        for step in 0..1000 {
            q[2] = 0.1 + 0.001 * step as f64;
            dynamic.eval(&q, &qd, &[1.0, -0.5], &mut eval).unwrap();
            dynamic
                .eval_dynamics(&q, &qd, &[1.0, -0.5], &mut eval)
                .unwrap();
            dynamic
                .generalized_forces(&q, &qd, &[1.0, -0.5], &mut f)
                .unwrap();
            dynamic.eval_outputs(&q, &qd, &mut o).unwrap();
            checksum += eval.mass[(2, 2)] + f[3] + o[1];
        }
    });
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations in 1000 evaluations at Dyn");
    // The counter works: building a model allocates.
    assert!(allocations_during(|| drop(InterpretedModel::<Const<4>>::new(&eom))) > 0);
    mesh_jacobians_do_not_allocate();
    mesh_right_hand_sides_do_not_allocate();
}

/// The assembled Jacobians of the eight-element mesh, direct and through the adapter.
fn mesh_jacobians_do_not_allocate() {
    use flexlink_kernels::beam_particle_8 as k8;
    let values = [0.5, 20.0, 1.0, 0.1, 9.81];
    let p = k8::Params::from_array(values);
    let mut compiled = BeamParticle8::new(p);
    assert!(compiled.set_parameters(&values).is_ok());
    let mut jac = k8::Jacobians::ZERO;
    let mut model_jac = Jacobians::<Const<18>>::with_dimension(Const::<18>, 2);
    let mut q = SVector::<f64, 18>::from_fn(|i, _| 0.01 * i as f64);
    let qd = SVector::<f64, 18>::from_fn(|i, _| 0.1 - 0.01 * i as f64);
    let qdd = SVector::<f64, 18>::from_fn(|i, _| 0.3 - 0.02 * i as f64);
    let mut checksum = 0.0;
    let n = allocations_during(|| {
        for step in 0..1000 {
            // The particle crosses every element.
            q[k8::U] = 0.001 * step as f64;
            let qa: [f64; 18] = q.into();
            k8::jacobians(&p, &qa, &qd.into(), &[1.0, -0.5], &qdd.into(), &mut jac);
            checksum += jac.rhs_position[k8::THETA][k8::U] + jac.mass_position[3][2];
            assert!(compiled
                .eval_jacobians(&q, &qd, &[1.0, -0.5], &qdd, &mut model_jac)
                .unwrap());
            checksum += model_jac.rhs_velocity[(17, 16)];
        }
    });
    assert!(checksum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations in 1000 mesh Jacobians");
}

/// One right-hand side of a 64-element beam assembled from the element kernels, with the fixed
/// part of M factored once (`WindowLdl`) and with M assembled whole (`ArrowLdl`).
fn mesh_right_hand_sides_do_not_allocate() {
    use flexlink_kernels::beam_particle_8 as k8;
    let p = k8::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let model = flexlink::kernels::BeamParticle8Mesh::with_elements(64, p).unwrap();
    let n = model.coordinates().len();
    let mut q = nalgebra::DVector::from_fn(n, |i, _| 0.01 * (i as f64).sin());
    let qd = nalgebra::DVector::from_fn(n, |i, _| 0.02 * (i as f64).cos());
    q[n - 2] = 0.61;
    let mut out = nalgebra::DVector::zeros(n);
    let x = nalgebra::DVector::from_fn(n, |i, _| 0.1 * (i as f64).cos());
    let mut lu = flexlink::linalg::ArrowLu::new(&model.mass_structure().unwrap());
    let mut rhs_input = vec![0.0; 2 * n];
    // The first call evaluates K and factors the fixed part of M, once.
    model
        .accelerations(&q, &qd, &[0.4, -0.2], &mut out)
        .unwrap();
    let mut checksum = 0.0;
    let count = allocations_during(|| {
        for step in 0..200 {
            // The particle crosses every element.
            q[n - 2] = 0.005 * step as f64;
            assert!(model
                .accelerations(&q, &qd, &[0.4, -0.2], &mut out)
                .unwrap());
            checksum += out[n - 1];
            model
                .mesh()
                .assembled_accelerations(
                    q.as_slice(),
                    qd.as_slice(),
                    &[0.4, -0.2],
                    out.as_mut_slice(),
                )
                .unwrap();
            checksum += out[n - 1];
            assert!(model
                .mesh_residual((&q, &qd, &[0.4, -0.2]), &x, &mut out)
                .unwrap());
            checksum += out[n - 1];
            assert!(model
                .mesh_newton_matrix(
                    (&q, &qd, &[0.4, -0.2]),
                    &x,
                    (1e-7, 1e-3),
                    &mut lu,
                    &mut rhs_input
                )
                .unwrap());
            checksum += rhs_input[n - 1];
        }
    });
    assert!(checksum.is_finite());
    assert_eq!(
        count, 0,
        "{count} heap allocations in 200 steps of mesh right-hand sides, residuals and Newton matrices"
    );
}
