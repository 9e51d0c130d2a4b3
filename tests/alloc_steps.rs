//! No integrator allocates inside a step: a counting global allocator watches the heap while
//! each method advances hand-written models (the allocator counts this thread only, so the
//! test harness's own threads cannot disturb it).
#![allow(missing_docs, unreachable_pub)] // test support code, not an API
#![allow(unsafe_code)] // a counting GlobalAlloc is unsafe by definition; it only forwards to System

#[path = "it/simulate/models.rs"]
mod models;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use flexlink::codegen::EquationsOfMotion;
use flexlink::dynamics::{Dynamics, SecondOrderSystem};
use flexlink::integrate::{Dopri5, Hht, Radau, Rk4, State, Stepper};
use flexlink::kernels::{InterpretedModel, JitModel};
use flexlink::model::{Allocator, DefaultAllocator, Dim, Dyn, Model};
use models::{BeadBar, Cantilever};
use nalgebra::{DVector, SVector, Vector2};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|c| c.get())
}

/// Steps until `t_end` and returns the heap allocations made meanwhile, and the steps taken.
fn count<D: Dim, S: SecondOrderSystem<D>, I: Stepper<D>>(
    st: &mut I,
    sys: &mut S,
    t_end: f64,
) -> (u64, u64)
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    st.step(sys, t_end).expect("first step"); // warm-up outside the count
    let mut dense = st.state().clone();
    let before = allocations();
    while st.state().t < t_end {
        st.step(sys, t_end).expect("step");
        st.interpolate_into(0.5 * (st.previous_time() + st.state().t), &mut dense);
    }
    (
        allocations() - before,
        st.stats().accepted + st.stats().rejected,
    )
}

#[test]
fn steps_do_not_allocate() {
    // A driven bead on a bar: torque and axial force laws read the state.
    let bar = BeadBar::new(0.05, 0.2);
    let law = |t: f64, q: &SVector<f64, 2>, qd: &SVector<f64, 2>, out: &mut [f64]| {
        out[0] = -2.0 * (q[1] - 1.0) - 0.5 * qd[1] + 0.1 * t.sin();
        out[1] = -5.0 * (q[0] - 0.4);
    };
    let start = State::new(0.0, Vector2::new(0.3, 0.0), Vector2::new(0.0, 0.0));
    let mut sys = Dynamics::new(&bar, law);

    let (n, steps) = count(&mut Rk4::new(start, 1e-3).unwrap(), &mut sys, 2.0);
    assert!(steps > 1000);
    assert_eq!(n, 0, "rk4 allocated {n} times in {steps} steps");

    let mut dp = Dopri5::new(start, 1e-10, 1e-12, None).unwrap();
    let (n, steps) = count(&mut dp, &mut sys, 2.0);
    assert!(steps > 20);
    assert_eq!(n, 0, "dopri5 allocated {n} times in {steps} steps");

    let (n, steps) = count(
        &mut Hht::new(start, 1e-2, -0.1, 1e-10, 1e-12).unwrap(),
        &mut sys,
        2.0,
    );
    assert!(steps > 100);
    assert_eq!(n, 0, "hht allocated {n} times in {steps} steps");

    let mut radau = Radau::new(start, 1e-8, 1e-10, None).unwrap();
    let (n, steps) = count(&mut radau, &mut sys, 2.0);
    assert!(steps > 20);
    assert_eq!(n, 0, "radau allocated {n} times in {steps} steps");

    let beam = Cantilever::new(0.5, 20.0, 1.0);
    let mut sys = Dynamics::new(
        &beam,
        |_: f64, _: &SVector<f64, 2>, _: &SVector<f64, 2>, _: &mut [f64]| {},
    );
    let start = State::new(0.0, Vector2::new(0.01, 0.0), Vector2::zeros());
    let (n, _) = count(
        &mut Hht::new(start, 1e-3, 0.0, 1e-12, 1e-15).unwrap(),
        &mut sys,
        1.0,
    );
    assert_eq!(n, 0, "hht on the cantilever allocated {n} times");

    // The compiled beam with a particle: every explicit stage through its fused
    // `accelerations` kernel, straight into the stepper's vectors.
    let mut kernel = flexlink::kernels::BeamParticle::new(Default::default());
    kernel.set_parameters(&[0.5, 20.0, 1.0, 0.1, 9.81]).unwrap();
    let law = |t: f64, q: &SVector<f64, 4>, qd: &SVector<f64, 4>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[3]) - 0.6 * qd[3] + 0.1 * t.sin();
        out[1] = -3.0 * (q[2] - 0.6) - 0.5 * qd[2];
    };
    let start = State::new(
        0.0,
        SVector::<f64, 4>::new(-0.03, -0.04, 0.3, 0.1),
        SVector::<f64, 4>::new(0.01, 0.0, 0.2, 0.5),
    );
    let mut qdd = SVector::<f64, 4>::zeros();
    assert!(kernel
        .accelerations(&start.q, &start.qd, &[0.0, 0.0], &mut qdd)
        .unwrap());
    let mut sys = Dynamics::new(&kernel, law);
    let (n, steps) = count(&mut Rk4::new(start, 1e-3).unwrap(), &mut sys, 0.5);
    assert!(steps > 400);
    assert_eq!(
        n, 0,
        "rk4 on the fused kernel allocated {n} times in {steps} steps"
    );
    let mut dp = Dopri5::new(start, 1e-9, 1e-12, None).unwrap();
    let (n, steps) = count(&mut dp, &mut sys, 0.5);
    assert!(steps > 5);
    assert_eq!(
        n, 0,
        "dopri5 on the fused kernel allocated {n} times in {steps} steps"
    );
    assert!(sys.evaluations() > 2000);

    // The counter does see allocations (the test can fail).
    let before = allocations();
    let v: Vec<u64> = (0..64).collect();
    assert!(allocations() > before && v.len() == 64);
}

#[test]
fn steps_on_a_model_sized_at_run_time_do_not_allocate() {
    // The interpreter of a derived model runs at `Dyn`: every buffer is on the heap, sized
    // once when the model, the system and the stepper are built.
    let text = include_str!("../model/beam_particle.flex");
    let eom = EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("model/beam_particle.flex", text)));
    let mut model = InterpretedModel::<Dyn>::new(&eom).unwrap();
    model.set_parameters(&[0.5, 20.0, 1.0, 0.1, 9.81]).unwrap();
    let law = |t: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[3]) - 0.6 * qd[3] + 0.1 * t.sin();
        out[1] = -3.0 * (q[2] - 0.6) - 0.5 * qd[2];
    };
    let start = State::new(
        0.0,
        DVector::from_vec(vec![-0.03, -0.04, 0.3, 0.1]),
        DVector::from_vec(vec![0.01, 0.0, 0.2, 0.5]),
    );
    let mut sys = Dynamics::new(&model, law);

    let (n, steps) = count(&mut Rk4::new(start.clone(), 1e-3).unwrap(), &mut sys, 0.3);
    assert!(steps > 100);
    assert_eq!(n, 0, "rk4 allocated {n} times in {steps} steps at Dyn");

    let mut dp = Dopri5::new(start.clone(), 1e-9, 1e-12, None).unwrap();
    let (n, steps) = count(&mut dp, &mut sys, 0.3);
    assert!(steps > 5);
    assert_eq!(n, 0, "dopri5 allocated {n} times in {steps} steps at Dyn");

    let mut radau = Radau::new(start.clone(), 1e-8, 1e-10, None).unwrap();
    let (n, steps) = count(&mut radau, &mut sys, 0.3);
    assert!(steps > 5);
    assert_eq!(n, 0, "radau allocated {n} times in {steps} steps at Dyn");

    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10).unwrap();
    let (n, steps) = count(&mut hht, &mut sys, 0.3);
    assert!(steps > 100);
    assert_eq!(n, 0, "hht allocated {n} times in {steps} steps at Dyn");
}

/// The same model compiled at run time: no step of any method allocates either.
#[test]
fn steps_on_kernels_compiled_at_run_time_do_not_allocate() {
    let text = include_str!("../model/beam_particle.flex");
    let eom = EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("model/beam_particle.flex", text)));
    let mut model = JitModel::<Dyn>::new(&eom).unwrap();
    model.set_parameters(&[0.5, 20.0, 1.0, 0.1, 9.81]).unwrap();
    let law = |t: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[3]) - 0.6 * qd[3] + 0.1 * t.sin();
        out[1] = -3.0 * (q[2] - 0.6) - 0.5 * qd[2];
    };
    let start = State::new(
        0.0,
        DVector::from_vec(vec![-0.03, -0.04, 0.3, 0.1]),
        DVector::from_vec(vec![0.01, 0.0, 0.2, 0.5]),
    );
    let mut sys = Dynamics::new(&model, law);
    let (n, steps) = count(&mut Rk4::new(start.clone(), 1e-3).unwrap(), &mut sys, 0.3);
    assert!(steps > 100);
    assert_eq!(n, 0, "rk4 allocated {n} times in {steps} steps on the jit");
    let mut dp = Dopri5::new(start.clone(), 1e-9, 1e-12, None).unwrap();
    let (n, steps) = count(&mut dp, &mut sys, 0.3);
    assert!(steps > 5);
    assert_eq!(
        n, 0,
        "dopri5 allocated {n} times in {steps} steps on the jit"
    );
    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10).unwrap();
    let (n, steps) = count(&mut hht, &mut sys, 0.3);
    assert!(steps > 100);
    assert_eq!(n, 0, "hht allocated {n} times in {steps} steps on the jit");
}

#[test]
fn compiled_input_laws_do_not_allocate() {
    use flexlink::codegen::language::Ast;
    use flexlink::simulate::compile;
    // The scenario machinery's input laws: expressions compiled to closures over a slot array.
    let names = ["t", "u", "theta", "u_dot", "theta_dot", "i", "m"];
    let slot = |n: &str| names.iter().position(|x| *x == n);
    let tau = compile(
        &Ast::parse_str("-2*(theta - 1) - 0.5*theta_dot + 0.1*sin(3*t)").unwrap(),
        &slot,
    )
    .unwrap();
    let f = compile(
        &Ast::parse_str("-50*(u - 0.4)^1 - max(u_dot, -1)*m/2").unwrap(),
        &slot,
    )
    .unwrap();
    let mut slots = vec![0.0; names.len()];
    slots[5] = 0.05;
    slots[6] = 0.2;
    let law = move |t: f64, q: &SVector<f64, 2>, qd: &SVector<f64, 2>, out: &mut [f64]| {
        slots[0] = t;
        slots[1..3].copy_from_slice(q.as_slice());
        slots[3..5].copy_from_slice(qd.as_slice());
        out[0] = tau(&slots);
        out[1] = f(&slots);
    };
    let bar = BeadBar::new(0.05, 0.2);
    let mut sys = Dynamics::new(&bar, law);
    let start = State::new(0.0, Vector2::new(0.3, 0.0), Vector2::zeros());
    let (n, steps) = count(
        &mut Dopri5::new(start, 1e-10, 1e-12, None).unwrap(),
        &mut sys,
        2.0,
    );
    assert!(steps > 20);
    assert_eq!(n, 0, "allocated {n} times in {steps} steps");
}

#[test]
fn prescribed_coordinates_and_adaptive_hht_on_a_mesh_do_not_allocate() {
    use flexlink::rheonomic::Rheonomic;
    // The eight-element beam interpreted at `Dyn`, its hub angle following a law and the
    // particle pushed outward across element nodes: the reduced system, the exact Newton
    // matrix with prescribed rows, HHT-alpha's error control and its node landings.
    let text = include_str!("../model/beam_particle_8.flex");
    let eom = EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("model/beam_particle_8.flex", text)));
    let mut model = InterpretedModel::<Dyn>::new(&eom).unwrap();
    let values: Vec<f64> = model
        .parameters()
        .iter()
        .map(|p| match p.as_str() {
            "rho_a" => 0.5,
            "ei" => 20.0,
            "l" => 1.0,
            "m" => 0.1,
            "g" => 9.81,
            other => panic!("parameter `{other}`"),
        })
        .collect();
    model.set_parameters(&values).unwrap();
    let coords = model.coordinates().to_vec();
    let at = |name: &str| coords.iter().position(|c| c == name).unwrap();
    let (theta, u) = (at("theta"), at("u"));
    let inputs = model.inputs().to_vec();
    let f = inputs.iter().position(|n| n == "f").unwrap();
    let law = move |_: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
        out.iter_mut().for_each(|x| *x = 0.0);
        out[f] = -3.0 * (q[u] - 0.7) - 0.2 * qd[u];
    };
    let motion = |t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]| {
        q[0] = 0.4 * (1.0 - (3.0 * t).cos());
        v[0] = 1.2 * (3.0 * t).sin();
        a[0] = 3.6 * (3.0 * t).cos();
    };
    let n = coords.len();
    let mut q0 = DVector::zeros(n);
    q0[u] = 0.2;
    let start = State::new(0.0, q0, DVector::zeros(n));
    let dim = model.dimension();
    let mut sys = Rheonomic::new(
        Dynamics::new(&model, law),
        motion,
        vec![theta],
        dim,
        model.mass_structure(),
    );
    let (k, steps) = count(&mut Rk4::new(start.clone(), 1e-4).unwrap(), &mut sys, 0.05);
    assert_eq!(k, 0, "rk4 allocated {k} times in {steps} steps");
    // Newton's systems in the arrow pattern (the prescribed rows keep it).
    let mut hht = Hht::new(start.clone(), 1e-3, -0.1, 1e-8, 1e-10)
        .unwrap()
        .with_structure(model.mass_structure());
    let (k, steps) = count(&mut hht, &mut sys, 0.3);
    assert!(hht.last_solve_was_structured() && hht.stats().dense_newton == 0);
    assert_eq!(k, 0, "hht allocated {k} times in {steps} steps");
    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10)
        .unwrap()
        .with_error_control(1e-5, 1e-7, f64::INFINITY)
        .unwrap()
        .with_structure(model.mass_structure());
    let (k, steps) = count(&mut hht, &mut sys, 1.0);
    assert!(
        hht.stats().rejected > 0 && hht.stats().landings > 0,
        "{:?}",
        hht.stats()
    );
    assert!(hht.is_structured() && hht.stats().dense_newton == 0);
    assert!(
        hht.state().q[u] > 0.3,
        "the particle crossed nodes: u = {}",
        hht.state().q[u]
    );
    assert_eq!(k, 0, "adaptive hht allocated {k} times in {steps} steps");
}

#[test]
fn hht_on_a_compiled_mesh_kernel_with_its_arrow_structure_does_not_allocate() {
    use flexlink::kernels::BeamParticle8;
    use flexlink_kernels::beam_particle_8 as k;
    // The compiled eight-element beam at `Const<18>`: M solved in the arrow pattern the kernel
    // reports, Newton's matrix by finite differences factored in it too.
    let model = BeamParticle8::new(k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]));
    let law = |_: f64, q: &SVector<f64, 18>, qd: &SVector<f64, 18>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[k::THETA]) - 0.6 * qd[k::THETA];
        out[1] = -3.0 * (q[k::U] - 0.6) - 0.5 * qd[k::U];
    };
    let mut sys = Dynamics::new(&model, law);
    let mut q0 = SVector::<f64, 18>::zeros();
    q0[k::U] = 0.2;
    let start = State::new(0.0, q0, SVector::zeros());
    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10)
        .unwrap()
        .with_structure(model.mass_structure());
    let (n, steps) = count(&mut hht, &mut sys, 0.1);
    assert!(steps > 50);
    assert!(hht.is_structured() && hht.last_solve_was_structured());
    assert_eq!(hht.stats().dense_newton, 0);
    assert_eq!(
        n, 0,
        "hht allocated {n} times in {steps} steps at Const<18>"
    );
}

#[test]
fn radau_on_a_compiled_mesh_kernel_with_its_arrow_structure_does_not_allocate() {
    use flexlink::kernels::BeamParticle8;
    use flexlink_kernels::beam_particle_8 as k;
    // The same beam under Radau IIA: its real and complex Newton matrices both factored in
    // the arrow pattern (the complex one as 2 x 2 real blocks).
    let model = BeamParticle8::new(k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]));
    let law = |_: f64, q: &SVector<f64, 18>, qd: &SVector<f64, 18>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[k::THETA]) - 0.6 * qd[k::THETA];
        out[1] = -3.0 * (q[k::U] - 0.6) - 0.5 * qd[k::U];
    };
    let mut sys = Dynamics::new(&model, law);
    let mut q0 = SVector::<f64, 18>::zeros();
    q0[k::U] = 0.2;
    let start = State::new(0.0, q0, SVector::zeros());
    let mut radau = Radau::new(start, 1e-6, 1e-8, None)
        .unwrap()
        .with_structure(model.mass_structure());
    let (n, steps) = count(&mut radau, &mut sys, 0.02);
    assert!(steps > 50);
    assert!(radau.stats().factorizations > 0);
    assert_eq!(radau.stats().dense_newton, 0);
    assert_eq!(
        n, 0,
        "radau allocated {n} times in {steps} steps at Const<18>"
    );
}

#[test]
fn steps_on_mesh_element_programs_compiled_at_run_time_do_not_allocate() {
    // The eight-element beam as `simulate` runs a mesh model file by default: the element
    // programs compiled at run time, written into the element's terms in place, the fixed part
    // of M factored once and the changing part native (RK4), Newton's matrix assembled (HHT).
    let text = include_str!("../model/beam_particle_8.flex");
    let eom = EquationsOfMotion::from_source_for_kernels(text)
        .unwrap_or_else(|d| panic!("{}", d.render("model/beam_particle_8.flex", text)));
    let mut model = InterpretedModel::<Dyn>::new(&eom).unwrap();
    assert!(model.compile_mesh().unwrap());
    model.set_parameters(&[0.5, 20.0, 1.0, 0.1, 9.81]).unwrap();
    let n = model.coordinates().len();
    let at = |name: &str| model.coordinates().iter().position(|c| c == name).unwrap();
    let (u, theta) = (at("u"), at("theta"));
    let law = move |_: f64, q: &DVector<f64>, qd: &DVector<f64>, out: &mut [f64]| {
        out[0] = 0.8 * (0.8 - q[theta]) - 0.6 * qd[theta];
        out[1] = -3.0 * (q[u] - 0.6) - 0.5 * qd[u];
    };
    let mut q = DVector::zeros(n);
    q[u] = 0.3;
    let mut qd = DVector::zeros(n);
    qd[theta] = 0.5;
    let start = State::new(0.0, q, qd);
    let mut sys = Dynamics::new(&model, law);
    let (n, steps) = count(&mut Rk4::new(start.clone(), 2e-5).unwrap(), &mut sys, 0.004);
    assert!(steps > 100);
    assert_eq!(
        n, 0,
        "rk4 allocated {n} times in {steps} steps on the native mesh"
    );
    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10).unwrap();
    let (n, steps) = count(&mut hht, &mut sys, 0.2);
    assert!(steps > 100);
    assert_eq!(
        n, 0,
        "hht allocated {n} times in {steps} steps on the native mesh"
    );
}
