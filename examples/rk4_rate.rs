//! RK4 right-hand sides per second on `beam_particle` through the runtime (`Dynamics` with the
//! input law of `benches/throughput.rs`, the fused kernel, `Rk4`), as the fastest of many short
//! runs. On a shared host the fastest run is the least disturbed one, so two builds measured
//! this way in turn differ by what they do rather than by their neighbours; criterion's means
//! are the figures to quote on a quiet host.
//!
//! Run: `cargo run --release --example rk4_rate -- [runs]` (2000 runs of 1000 steps by
//! default, about a second).

use std::hint::black_box;
use std::time::Instant;

use flexlink::dynamics::Dynamics;
use flexlink::integrate::{Rk4, State, Stepper};
use flexlink::model::{Const, Model};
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
    let mut fastest = f64::INFINITY;
    let mut deflection = 0.0;
    for _ in 0..runs.max(1) {
        let t = Instant::now();
        deflection = run(&model)?;
        fastest = fastest.min(t.elapsed().as_secs_f64());
    }
    let evaluations = (4 * STEPS) as f64;
    println!(
        "fastest of {runs} runs of {STEPS} RK4 steps: {:.1} us, {:.2} ns a right-hand side, \
         {:.2} million right-hand sides per second (final q1 {deflection:.6e})",
        fastest * 1e6,
        fastest * 1e9 / evaluations,
        evaluations / fastest / 1e6
    );
    Ok(())
}
