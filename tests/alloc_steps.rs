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
use flexlink::integrate::{Dopri5, Hht, Rk4, State, Stepper};
use flexlink::kernels::InterpretedModel;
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

    let mut hht = Hht::new(start, 1e-3, -0.1, 1e-8, 1e-10).unwrap();
    let (n, steps) = count(&mut hht, &mut sys, 0.3);
    assert!(steps > 100);
    assert_eq!(n, 0, "hht allocated {n} times in {steps} steps at Dyn");
}

#[test]
fn compiled_input_laws_do_not_allocate() {
    use flexlink::codegen::Ast;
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
