//! RK4 right-hand sides per second on `beam_particle` through the runtime (`Dynamics` with the
//! input law of `benches/throughput.rs`, the fused kernel, `Rk4`), and the fused kernel alone on
//! prepared parameters, as the runtime calls it, calls independent and each call's state from
//! the last one's result (`beam_particle/accel_prepared` and `accel_dependent` of
//! `benches/kernels.rs`), each as the fastest of many short runs. On a shared host the fastest
//! run is the least disturbed one, so two builds measured this way in turn differ by what they
//! do rather than by their neighbours; criterion's means are the figures to quote on a quiet
//! host.
//!
//! Run: `cargo run --release --example rk4_rate -- [runs]` (2000 runs of 1000 steps by
//! default, about a second).

use std::hint::black_box;
use std::time::Instant;

use flexlink::dynamics::Dynamics;
use flexlink::integrate::{Rk4, State, Stepper};
use flexlink::model::{Const, Model};
use flexlink_kernels::beam_particle as k;
use nalgebra::{SVector, Vector4};

/// Steps of one run.
const STEPS: usize = 1000;

/// The input law of the throughput bench: a hub torque with a `sin` and a spring on the
/// particle.
fn law(t: f64, q: &SVector<f64, 4>, qd: &SVector<f64, 4>, out: &mut [f64]) {
    out[0] = 0.8 * (0.8 - q[3]) - 0.6 * qd[3] + 0.1 * t.sin();
    out[1] = -3.0 * (q[2] - 0.6) - 0.5 * qd[2];
}

/// One run of `STEPS` steps from the bench's start; the final deflection, so nothing is
/// optimised away.
fn run<M: Model<Const<4>>>(model: &M) -> Result<f64, String> {
    let start = State::new(
        0.0,
        Vector4::new(-0.03, -0.04, 0.3, 0.1),
        Vector4::new(0.01, 0.0, 0.2, 0.5),
    );
    let mut sys = Dynamics::new(model, law);
    let mut rk = Rk4::new(black_box(start), 1e-4).map_err(|e| e.to_string())?;
    for _ in 0..STEPS {
        rk.step(&mut sys, f64::INFINITY)
            .map_err(|e| e.to_string())?;
    }
    Ok(rk.state().q[0])
}

/// Calls of the fused kernel in one run.
const CALLS: usize = 4000;

/// `CALLS` calls of the fused kernel on prepared parameters (what the runtime calls), each at a
/// state of its own that no call's result feeds.
fn independent(p: &k::Prepared) -> f64 {
    let mut qdd = [0.0; 4];
    let mut sum = 0.0;
    for i in 0..CALLS {
        // Opaque, as states read from memory are: nothing of the kernel folds to constants.
        let (qd, u) = black_box(([0.1, 0.2, -0.3, 0.5], [0.3, -0.2]));
        let q = [0.01, -0.02, 0.4, 0.3 + i as f64 * 1e-9];
        if k::accelerations_prepared(p, &q, &qd, &u, &mut qdd).is_ok() {
            sum += qdd[0];
        }
    }
    sum
}

/// `CALLS` calls of the fused kernel on prepared parameters, each call's state from the last
/// one's accelerations (a tiny explicit step), so that calls cannot overlap.
fn dependent(p: &k::Prepared) -> f64 {
    let (mut q, mut qd) = ([0.01, -0.02, 0.4, 0.3], [0.1, 0.2, -0.3, 0.5]);
    let mut qdd = [0.0; 4];
    for _ in 0..CALLS {
        if k::accelerations_prepared(p, &q, &qd, black_box(&[0.3, -0.2]), &mut qdd).is_err() {
            break;
        }
        for i in 0..4 {
            qd[i] += 1e-9 * qdd[i];
            q[i] += 1e-12 * qd[i];
        }
    }
    q[0]
}

/// The fastest of `runs` runs of `f`, in seconds.
fn fastest(runs: usize, mut f: impl FnMut() -> Result<f64, String>) -> Result<f64, String> {
    let mut best = f64::INFINITY;
    for _ in 0..runs.max(1) {
        let t = Instant::now();
        black_box(f()?);
        best = best.min(t.elapsed().as_secs_f64());
    }
    Ok(best)
}

fn main() -> Result<(), String> {
    let runs: usize = match std::env::args().nth(1) {
        Some(s) => s
            .parse()
            .map_err(|_| format!("runs must be a count, not `{s}`"))?,
        None => 2000,
    };
    let mut model = flexlink::kernels::BeamParticle::new(Default::default());
    model
        .set_parameters(&[0.5, 20.0, 1.0, 0.1, 9.81])
        .map_err(|e| e.to_string())?;
    let rk4 = fastest(runs, || run(&model))?;
    let evaluations = (4 * STEPS) as f64;
    println!(
        "RK4, fastest of {runs} runs of {STEPS} steps: {:.1} us, {:.2} ns a right-hand side, \
         {:.2} million right-hand sides per second",
        rk4 * 1e6,
        rk4 * 1e9 / evaluations,
        evaluations / rk4 / 1e6
    );
    let p = k::Prepared::new(&k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]));
    let calls = CALLS as f64;
    let apart = fastest(runs, || Ok(independent(black_box(&p))))?;
    let chained = fastest(runs, || Ok(dependent(black_box(&p))))?;
    println!(
        "fused accelerations on prepared parameters, fastest of {runs} runs of {CALLS} calls: {:.2} ns a call \
         independent, {:.2} ns each from the last one's result",
        apart * 1e9 / calls,
        chained * 1e9 / calls
    );
    Ok(())
}
