//! The kernels compiled at run time against the kernels compiled into the binary, pair by
//! pair, through the same `Model` calls the runtime makes: M + r (`eval_dynamics`) and the
//! fused accelerations of `beam_particle` and `two_link_flexible`, and the eight-element mesh
//! `beam_particle_8` (the compiled element kernels assembled by the runtime, what `simulate`
//! runs for it, against the element programs compiled at run time and assembled by the same
//! runtime): `eval_dynamics` (on a mesh M, K, r, T and V assembled into dense matrices) and the
//! accelerations a time step calls (assembled and solved in arrow storage). The goal of each
//! ratio is at most 1.5 (docs/jit.md). Last, the compile times of `beam_particle`,
//! `two_link_flexible` and the 64-element mesh's element programs (goals 5, 30 and 30 ms).
//!
//! The two sides of a pair run in turn, A B A B, many short runs each, and each side's figure
//! is its fastest run: on a shared host the fastest run is the least disturbed one, and
//! alternating keeps both sides under the same neighbours. Each side is built once (the
//! compiled code of one process), as the runtime builds it.
//!
//! Run: `cargo run --release --example jit_ratio -- [runs]` (400 runs a side by default, a
//! few seconds).

use std::hint::black_box;
use std::time::Instant;

use flexlink::kernels::{
    BeamParticle, BeamParticle8Mesh, InterpretedModel, JitModel, LoweredModel, TwoLinkFlexible,
};
use flexlink::model::{Allocator, Const, DefaultAllocator, Dim, Dyn, Evaluation, Model, Vector};
use flexlink_codegen::EquationsOfMotion;

/// Calls of one run.
const CALLS: usize = 2000;
/// States each pair cycles through.
const TABLE: usize = 16;

/// A table of states `(q, q', inputs)` of `n` coordinates: small deflections, every angle
/// and the particle's position spread over their range (`fix` sets those by index).
fn table<D: Dim>(
    dim: D,
    inputs: usize,
    fix: impl Fn(&mut Vector<D>, f64),
) -> Vec<(Vector<D>, Vector<D>, Vec<f64>)>
where
    DefaultAllocator: Allocator<D>,
{
    (0..TABLE)
        .map(|i| {
            let s = i as f64 / TABLE as f64;
            let mut q = Vector::<D>::from_fn_generic(dim, Const::<1>, |j, _| {
                0.03 * ((j + 1) as f64 * (s + 0.1)).sin()
            });
            let qd = Vector::<D>::from_fn_generic(dim, Const::<1>, |j, _| {
                0.3 * ((j + 2) as f64 * s).cos()
            });
            fix(&mut q, s);
            (
                q,
                qd,
                (0..inputs).map(|k| 0.3 - s + 0.1 * k as f64).collect(),
            )
        })
        .collect()
}

/// What one side of a pair does `CALLS` times.
#[derive(Clone, Copy)]
enum Call {
    /// M + r (`eval_dynamics`).
    MassRhs,
    /// The fused accelerations (`accelerations`).
    Accelerations,
}

/// One run: `CALLS` calls of `call` on `model` over the table; its time in seconds.
fn run<D: Dim, M: Model<D> + ?Sized>(
    model: &M,
    states: &[(Vector<D>, Vector<D>, Vec<f64>)],
    call: Call,
    out: &mut Evaluation<D>,
    qdd: &mut Vector<D>,
) -> Result<f64, String>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let start = Instant::now();
    for i in 0..CALLS {
        let (q, qd, u) = &states[i % TABLE];
        match call {
            Call::MassRhs => model
                .eval_dynamics(black_box(q), black_box(qd), black_box(u), out)
                .map_err(|e| e.to_string())?,
            Call::Accelerations => {
                model
                    .accelerations(black_box(q), black_box(qd), black_box(u), qdd)
                    .map_err(|e| e.to_string())?;
            }
        }
        black_box((&*out, &*qdd));
    }
    Ok(start.elapsed().as_secs_f64())
}

/// The fastest of `runs` runs of each side, taken in turn; nanoseconds a call.
fn pair<D: Dim>(
    runs: usize,
    compiled: &dyn Model<D>,
    jit: &dyn Model<D>,
    states: &[(Vector<D>, Vector<D>, Vec<f64>)],
    call: Call,
) -> Result<(f64, f64), String>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let dim = compiled.dimension();
    let mut out = Evaluation::with_dimension(dim);
    let mut qdd = Vector::<D>::zeros_generic(dim, Const::<1>);
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..runs.max(1) {
        a = a.min(run(compiled, states, call, &mut out, &mut qdd)?);
        b = b.min(run(jit, states, call, &mut out, &mut qdd)?);
    }
    let ns = |t: f64| t * 1e9 / CALLS as f64;
    Ok((ns(a), ns(b)))
}

fn print(what: &str, (compiled, jit): (f64, f64)) {
    println!(
        "{what:<34} compiled {compiled:>8.1} ns   jit {jit:>8.1} ns   jit / compiled {:.2}",
        jit / compiled
    );
}

fn derive(text: &str) -> Result<EquationsOfMotion, String> {
    EquationsOfMotion::from_source_for_kernels(text).map_err(|e| e.to_string())
}

fn main() -> Result<(), String> {
    let runs: usize = match std::env::args().nth(1) {
        Some(s) => s
            .parse()
            .map_err(|_| format!("runs must be a count, not `{s}`"))?,
        None => 400,
    };
    let fail = |e: &dyn std::fmt::Display| e.to_string();

    // beam_particle: q = [q1, q2, u, theta], the harness's parameters.
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    let mut compiled = BeamParticle::new(Default::default());
    compiled.set_parameters(&params).map_err(|e| fail(&e))?;
    let eom = derive(include_str!("../model/beam_particle.flex"))?;
    let lowered = LoweredModel::new(&eom).map_err(|e| fail(&e))?;
    let mut jit = JitModel::<Const<4>>::from_lowered(&lowered).map_err(|e| fail(&e))?;
    jit.set_parameters(&params).map_err(|e| fail(&e))?;
    let states = table(Const::<4>, 2, |q, s| {
        q[2] = 0.05 + 0.9 * s;
        q[3] = -3.0 + 6.0 * s;
    });
    print(
        "beam_particle M + r",
        pair(runs, &compiled, &jit, &states, Call::MassRhs)?,
    );
    print(
        "beam_particle accelerations",
        pair(runs, &compiled, &jit, &states, Call::Accelerations)?,
    );

    // two_link_flexible: ten coordinates, twelve parameters.
    let mut compiled = TwoLinkFlexible::new(Default::default());
    let params: Vec<f64> = (0..compiled.parameters().len())
        .map(|i| 0.5 + 0.1 * i as f64)
        .collect();
    compiled.set_parameters(&params).map_err(|e| fail(&e))?;
    let eom = derive(include_str!("../model/two_link_flexible.flex"))?;
    let lowered = LoweredModel::new(&eom).map_err(|e| fail(&e))?;
    let mut jit = JitModel::<Const<10>>::from_lowered(&lowered).map_err(|e| fail(&e))?;
    jit.set_parameters(&params).map_err(|e| fail(&e))?;
    let states = table(Const::<10>, 2, |_, _| {});
    print(
        "two_link_flexible M + r",
        pair(runs, &compiled, &jit, &states, Call::MassRhs)?,
    );
    print(
        "two_link_flexible accelerations",
        pair(runs, &compiled, &jit, &states, Call::Accelerations)?,
    );

    // beam_particle_8: the element kernels assembled in arrow storage, compiled into the binary
    // against compiled at run time.
    let params = [0.5, 20.0, 1.0, 0.1, 9.81];
    let mut compiled = BeamParticle8Mesh::new(Default::default());
    compiled.set_parameters(&params).map_err(|e| fail(&e))?;
    let eom = derive(include_str!("../model/beam_particle_8.flex"))?;
    let mut jit = InterpretedModel::<Dyn>::new(&eom).map_err(|e| fail(&e))?;
    jit.compile_mesh().map_err(|e| fail(&e))?;
    jit.set_parameters(&params).map_err(|e| fail(&e))?;
    let n = jit.dimension().value();
    let (u, theta) = (n - 2, n - 1);
    let states = table(Dyn(n), 2, |q, s| {
        q[u] = 0.02 + 0.96 * s;
        q[theta] = -3.0 + 6.0 * s;
    });
    print(
        "beam_particle_8 M, K, r, T, V",
        pair(runs, &compiled, &jit, &states, Call::MassRhs)?,
    );
    print(
        "beam_particle_8 accelerations",
        pair(runs, &compiled, &jit, &states, Call::Accelerations)?,
    );

    // Compile time, lowered programs to callable functions (derivation and lowering done
    // once before), the fastest of a few compilations.
    let compiles = (runs / 20).max(3);
    let fastest = |f: &mut dyn FnMut() -> Result<(), String>| -> Result<f64, String> {
        let mut best = f64::INFINITY;
        for _ in 0..compiles {
            let start = Instant::now();
            f()?;
            best = best.min(start.elapsed().as_secs_f64());
        }
        Ok(best * 1e3)
    };
    for (name, text) in [
        ("beam_particle", include_str!("../model/beam_particle.flex")),
        (
            "two_link_flexible",
            include_str!("../model/two_link_flexible.flex"),
        ),
    ] {
        let lowered = LoweredModel::new(&derive(text)?).map_err(|e| fail(&e))?;
        let ms = fastest(&mut || {
            JitModel::<Dyn>::from_lowered(&lowered)
                .map(drop)
                .map_err(|e| fail(&e))
        })?;
        println!("compile {name:<28} {ms:>8.2} ms (fastest of {compiles})");
    }
    let eom = derive(include_str!("../scenarios/beam_particle_64.flex"))?;
    let model = InterpretedModel::<Dyn>::new(&eom).map_err(|e| fail(&e))?;
    let ms = fastest(&mut || {
        let mut m = model.clone();
        m.compile_mesh().map(drop).map_err(|e| fail(&e))
    })?;
    println!(
        "compile {:<28} {ms:>8.2} ms (fastest of {compiles})",
        "beam_particle_64 (mesh)"
    );
    Ok(())
}
