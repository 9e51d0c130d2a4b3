//! Evaluation cost of the beam-with-particle equations: the generated kernel, the runtime's
//! interpreted model of the same DAG (what `flexlink simulate` runs for a model file it has no
//! kernel of), the hand-written function, the fused accelerations (M, r and the emitted
//! straight-line L D L^T solve, `beam_particle/accel`; `accel_prepared` on the parameters
//! prepared once, as the runtime calls it), and the
//! exact Jacobians (`beam_particle/jacobians` against `beam_particle/generated`, `mass_and_rhs`).
//!
//! The states cycle through the same 16-entry table as the SymPy-C harness
//! (`benches/sympy_baseline/harness.c`), with the angle nudged on every call, so the numbers
//! compare with `benches/sympy_baseline/run.sh` run on the same machine.
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use flexlink::kernels::InterpretedModel;
use flexlink::model::{Dyn, Evaluation, Model};
use flexlink_codegen::EquationsOfMotion;
use flexlink_kernels::beam_particle as k;
use nalgebra::DVector;

#[path = "sympy_baseline/handwritten_beam_particle.rs"]
#[allow(dead_code)]
mod handwritten;

const TABLE: usize = 16;
const PARAMS: [f64; 5] = [0.5, 20.0, 1.0, 0.1, 9.81];

/// The interpreted model `flexlink simulate` runs for a model file without a kernel compiled
/// in (`flexlink::simulate::load_model`): derived for kernels and interpreted at `Dyn`, with
/// the harness's parameters.
fn interpreted_model(text: &str) -> InterpretedModel<Dyn> {
    let eom = EquationsOfMotion::from_source_for_kernels(text).expect("the model derives");
    let mut model = InterpretedModel::<Dyn>::new(&eom).expect("the model interprets");
    model.set_parameters(&PARAMS).expect("the parameters fit");
    model
}

/// The harness's table of states: `(q, qd, inputs)`.
fn states() -> Vec<([f64; 4], [f64; 4], [f64; 2])> {
    (0..TABLE)
        .map(|i| {
            let s = i as f64 / TABLE as f64;
            (
                [
                    0.05 * (7.0 * s).sin(),
                    -0.08 * (5.0 * s).cos(),
                    0.05 + 0.9 * s,
                    -3.0 + 6.0 * s,
                ],
                [
                    0.4 * (3.0 * s).cos(),
                    -0.7 * (2.0 * s).sin(),
                    1.5 - 3.0 * s,
                    2.0 * (4.0 * s).sin(),
                ],
                [0.3 - s, 0.1 * s],
            )
        })
        .collect()
}

/// The state of call `n`, as in the C harness.
fn state(table: &[([f64; 4], [f64; 4], [f64; 2])], n: usize) -> ([f64; 4], [f64; 4], [f64; 2]) {
    let (mut q, qd, u) = table[n & (TABLE - 1)];
    q[3] += 1e-9 * (n & 1023) as f64;
    (q, qd, u)
}

/// The signature every generated `mass_and_rhs` has: parameters, `q`, `q'`, inputs, then `M`
/// and `r` written in place.
type MassAndRhs<P, const N: usize, const NU: usize> =
    fn(&P, &[f64; N], &[f64; N], &[f64; NU], &mut [[f64; N]; N], &mut [f64; N]);

/// `generated`: a kernel's `M` and `r`, one state of `table` after the other.
fn bench_mass_and_rhs<P, const N: usize, const NU: usize>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    params: &P,
    table: &[([f64; N], [f64; N], [f64; NU])],
    kernel: MassAndRhs<P, N, NU>,
) {
    assert_eq!(table.len(), TABLE, "the index below masks with `TABLE - 1`");
    let mut n = 0usize;
    g.bench_function("generated", |b| {
        let (mut m, mut r) = ([[0.0; N]; N], [0.0; N]);
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = &table[n & (TABLE - 1)];
            kernel(
                black_box(params),
                black_box(q),
                black_box(qd),
                black_box(u),
                &mut m,
                &mut r,
            );
            black_box((&m, &r));
        })
    });
}

fn bench(c: &mut Criterion) {
    let table = states();
    let p = k::Params::from_array(PARAMS);
    let mut g = c.benchmark_group("beam_particle");

    let mut n = 0usize;
    g.bench_function("generated", |b| {
        let (mut m, mut r) = ([[0.0; 4]; 4], [0.0; 4]);
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            k::mass_and_rhs(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                &mut m,
                &mut r,
            );
            black_box((&m, &r));
        })
    });

    g.bench_function("jacobians", |b| {
        let mut out = k::Jacobians::ZERO;
        let qdd = [0.3, -0.2, 0.1, 0.5];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            k::jacobians(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                black_box(&qdd),
                &mut out,
            );
            black_box(&out);
        })
    });

    g.bench_function("fused", |b| {
        let mut out = k::Output::ZERO;
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            k::eval(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                &mut out,
            );
            black_box(&out);
        })
    });

    // What `flexlink simulate` runs for a model file it has no kernel of.
    let model = interpreted_model(include_str!("../model/beam_particle.flex"));
    g.bench_function("interpreted", |b| {
        let mut out = Evaluation::with_dimension(model.dimension());
        let (mut qv, mut qdv) = (DVector::zeros(k::N), DVector::zeros(k::N));
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            qv.copy_from_slice(&q);
            qdv.copy_from_slice(&qd);
            let ok = model
                .eval_dynamics(black_box(&qv), black_box(&qdv), black_box(&u), &mut out)
                .is_ok();
            black_box((ok, &out));
        })
    });

    g.bench_function("handwritten", |b| {
        let (mut m, mut r) = ([[0.0; 4]; 4], [0.0; 4]);
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            handwritten::mass_and_rhs(
                black_box(&PARAMS),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                &mut m,
                &mut r,
            );
            black_box((&m, &r));
        })
    });

    g.bench_function("accel", |b| {
        let mut qdd = [0.0; 4];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            let ok = k::accelerations(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });

    // The parameters prepared once, as the runtime keeps them (`Compiled`).
    let prepared = k::Prepared::new(&p);
    g.bench_function("accel_prepared", |b| {
        let mut qdd = [0.0; 4];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            let ok = k::accelerations_prepared(
                black_box(&prepared),
                black_box(&q),
                black_box(&qd),
                black_box(&u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });

    // Each call's state from the last one's accelerations (a tiny explicit step), so calls
    // cannot overlap: the kernel's latency, what an integrator's stages wait on; on prepared
    // parameters, as in the runtime.
    g.bench_function("accel_dependent", |b| {
        let (mut q, mut qd, u) = state(&table, 3);
        let mut qdd = [0.0; 4];
        b.iter(|| {
            let ok = k::accelerations_prepared(black_box(&prepared), &q, &qd, &u, &mut qdd);
            for i in 0..4 {
                qd[i] += 1e-9 * qdd[i];
                q[i] += 1e-12 * qd[i];
            }
            black_box(ok.is_ok())
        });
        black_box(&q);
    });
    g.finish();
}

/// The eight-element beam: the shared terms plus one element's, the particle visiting every
/// element in turn, compiled and interpreted.
fn bench_mesh(c: &mut Criterion) {
    use flexlink_kernels::beam_particle_8 as k8;
    let p = k8::Params::from_array(PARAMS);
    let table: Vec<([f64; k8::N], [f64; k8::N], [f64; 2])> = (0..TABLE)
        .map(|i| {
            let s = i as f64 / TABLE as f64;
            let mut q: [f64; k8::N] = std::array::from_fn(|j| 0.01 * ((j + 1) as f64 * s).sin());
            let qd: [f64; k8::N] = std::array::from_fn(|j| 0.1 * ((j + 2) as f64 * s).cos());
            q[k8::U] = 0.02 + 0.96 * s;
            q[k8::THETA] = -3.0 + 6.0 * s;
            (q, qd, [0.3 - s, 0.1 * s])
        })
        .collect();
    let mut g = c.benchmark_group("beam_particle_8");
    bench_mass_and_rhs(&mut g, &p, &table, k8::mass_and_rhs);
    let mut n = 0usize;
    // What `flexlink simulate` runs for a mesh model file it has no kernel of: the element
    // programs assembled, K kept from the first call.
    let model = interpreted_model(include_str!("../model/beam_particle_8.flex"));
    let mut timed = |g: &mut BenchmarkGroup<'_, WallTime>, id: &str, model: &dyn Model<Dyn>| {
        g.bench_function(id, |b| {
            let mut out = Evaluation::with_dimension(model.dimension());
            let (mut qv, mut qdv) = (DVector::zeros(k8::N), DVector::zeros(k8::N));
            b.iter(|| {
                n = n.wrapping_add(1);
                let (q, qd, u) = &table[n & (TABLE - 1)];
                qv.copy_from_slice(q);
                qdv.copy_from_slice(qd);
                let ok = model
                    .eval_dynamics(black_box(&qv), black_box(&qdv), black_box(u), &mut out)
                    .is_ok();
                black_box((ok, &out));
            })
        });
    };
    timed(&mut g, "interpreted", &model);
    // The same with the element programs compiled at run time (what `simulate` runs by
    // default), and the compiled element kernels assembled by the same runtime
    // (`kernels::BeamParticle8Mesh`, what `simulate` runs for this model file): the pair whose
    // ratio is the run-time compiler's goal on a mesh.
    let mut native = model.clone();
    if native.compile_mesh().unwrap_or(false) {
        timed(&mut g, "jit", &native);
    }
    let mut assembled = flexlink::kernels::BeamParticle8Mesh::new(Default::default());
    if assembled.set_parameters(&PARAMS).is_ok() {
        timed(&mut g, "assembled", &assembled);
    }
    g.finish();
}

/// The fused accelerations of `L` states at once (`accelerations_batch`) against one state at a
/// time, in states per second: the harness's table in batches of `L` consecutive states.
fn bench_batch(c: &mut Criterion) {
    let table = states();
    let p = k::Params::from_array(PARAMS);
    let mut g = c.benchmark_group("beam_particle_batch");
    g.throughput(Throughput::Elements(1));
    let mut n = 0usize;
    g.bench_function("scalar", |b| {
        let mut qdd = [0.0; 4];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = &table[n & (TABLE - 1)];
            let ok = k::accelerations(
                black_box(&p),
                black_box(q),
                black_box(qd),
                black_box(u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });
    bench_lanes::<4>(&mut g, &table, &p);
    bench_lanes::<8>(&mut g, &table, &p);
    g.finish();
}

/// Batches of `L` states, `lanes_L`.
fn bench_lanes<const L: usize>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    table: &[([f64; 4], [f64; 4], [f64; 2])],
    p: &k::Params,
) {
    type Batch<const L: usize> = ([[f64; L]; 4], [[f64; L]; 4], [[f64; L]; 2]);
    let batches: Vec<Batch<L>> = (0..TABLE)
        .map(|b| {
            let s = |l: usize| &table[(b * L + l) % TABLE];
            (
                std::array::from_fn(|i| std::array::from_fn(|l| s(l).0[i])),
                std::array::from_fn(|i| std::array::from_fn(|l| s(l).1[i])),
                std::array::from_fn(|i| std::array::from_fn(|l| s(l).2[i])),
            )
        })
        .collect();
    g.throughput(Throughput::Elements(L as u64));
    let mut n = 0usize;
    g.bench_function(format!("lanes_{L}"), |b| {
        let mut qdd = [[0.0; L]; 4];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = &batches[n & (TABLE - 1)];
            let ok = k::accelerations_batch(
                black_box(p),
                black_box(q),
                black_box(qd),
                black_box(u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });
}

/// The same kernels compiled at run time (`flexlink-jit`), next to the compiled ones in the
/// same run: `beam_particle/jit` (M + r, the program `beam_particle/generated` is emitted
/// from, into the same arrays), `beam_particle/jit_accel` (the fused accelerations on
/// prepared parameters through `JitModel`, what the runtime calls, against
/// `beam_particle/accel_prepared`), the group `two_link_flexible` with `accel` and
/// `jit_accel`, and the compile time `jit_compile/*` (lowered programs to callable
/// functions; derivation and lowering excluded).
fn bench_jit(c: &mut Criterion) {
    use flexlink::kernels::{JitModel, LoweredModel};
    use flexlink::model::{Const, Model};
    use flexlink_codegen::ir::Kernel;
    use flexlink_jit::{Function, Place, Store, StoreKind};
    use nalgebra::SVector;

    let table = states();
    let text = include_str!("../model/beam_particle.flex");
    let Ok(eom) = EquationsOfMotion::from_source_for_kernels(text) else {
        return;
    };
    let Ok(kernel) = Kernel::mass_rhs(&eom) else {
        return;
    };
    // M row-major into `[[f64; 4]; 4]` (both triangles) and r, as `mass_and_rhs` writes them.
    let mut stores = Vec::new();
    for (output, slot) in kernel.slots.iter().enumerate() {
        let set = |place| Store {
            output,
            place,
            kind: StoreKind::Set,
        };
        match *slot {
            flexlink_codegen::ir::Slot::Mass(i, j) => {
                stores.push(set(Place::new(0, 4 * i + j)));
                stores.push(set(Place::new(0, 4 * j + i)));
            }
            flexlink_codegen::ir::Slot::Rhs(i) => stores.push(set(Place::new(1, i))),
            _ => {}
        }
    }
    let mut count = [0usize; 4];
    let inputs = kernel
        .inputs
        .iter()
        .map(|(_, class)| {
            let a = match class {
                flexlink_codegen::ir::InputClass::Parameter => 0,
                flexlink_codegen::ir::InputClass::Coordinate => 1,
                flexlink_codegen::ir::InputClass::Velocity => 2,
                _ => 3,
            };
            count[a] += 1;
            Place::new(a, count[a] - 1)
        })
        .collect();
    let function = Function {
        name: "mass_and_rhs".into(),
        dag: &kernel.dag,
        inputs,
        stores,
        checks: Vec::new(),
    };
    let Ok(module) = flexlink_jit::compile(&[function]) else {
        return;
    };
    let mass_rhs = &module.functions()[0];
    let mut g = c.benchmark_group("beam_particle");
    let mut n = 0usize;
    g.bench_function("jit", |b| {
        let (mut m, mut r) = ([0.0; 16], [0.0; 4]);
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = state(&table, n);
            let ok = mass_rhs.call(
                &[
                    black_box(&PARAMS),
                    black_box(&q),
                    black_box(&qd),
                    black_box(&u),
                ],
                &mut [&mut m, &mut r],
            );
            black_box((ok.is_ok(), &m, &r));
        })
    });
    let lowered = LoweredModel::new(&eom).ok();
    if let Some(Ok(mut model)) = lowered.as_ref().map(JitModel::<Const<4>>::from_lowered) {
        let _ = model.set_parameters(&PARAMS);
        g.bench_function("jit_accel", |b| {
            let mut qdd = SVector::<f64, 4>::zeros();
            b.iter(|| {
                n = n.wrapping_add(1);
                let (q, qd, u) = state(&table, n);
                let (q, qd) = (SVector::from(q), SVector::from(qd));
                let ok =
                    model.accelerations(black_box(&q), black_box(&qd), black_box(&u), &mut qdd);
                black_box((ok.is_ok(), &qdd));
            })
        });
    }
    g.finish();

    // The two-link arm: ten coordinates, twelve parameters, the fused solve of 1198 operations.
    use flexlink_kernels::two_link_flexible as k2;
    let text2 = include_str!("../model/two_link_flexible.flex");
    let Ok(eom2) = EquationsOfMotion::from_source_for_kernels(text2) else {
        return;
    };
    let p2: Vec<f64> = (0..k2::NP).map(|i| 0.5 + 0.1 * i as f64).collect();
    let table2: Vec<([f64; k2::N], [f64; k2::N], [f64; k2::NU])> = (0..TABLE)
        .map(|i| {
            let s = i as f64 / TABLE as f64;
            (
                std::array::from_fn(|j| 0.05 * ((j + 1) as f64 * s).sin()),
                std::array::from_fn(|j| 0.3 * ((j + 2) as f64 * s).cos()),
                [0.3 - s, 0.1 * s],
            )
        })
        .collect();
    let Some(params2) =
        <k2::Kernel as flexlink_kernel_api::Kernel<{ k2::N }>>::params_from_slice(&p2)
    else {
        return;
    };
    let prepared2 = k2::Prepared::new(&params2);
    let mut g = c.benchmark_group("two_link_flexible");
    g.bench_function("accel", |b| {
        let mut qdd = [0.0; k2::N];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = &table2[n & (TABLE - 1)];
            let ok = k2::accelerations_prepared(
                black_box(&prepared2),
                black_box(q),
                black_box(qd),
                black_box(u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });
    let lowered2 = LoweredModel::new(&eom2).ok();
    if let Some(Ok(mut model)) = lowered2
        .as_ref()
        .map(JitModel::<Const<{ k2::N }>>::from_lowered)
    {
        let _ = model.set_parameters(&p2);
        g.bench_function("jit_accel", |b| {
            let mut qdd = SVector::<f64, { k2::N }>::zeros();
            b.iter(|| {
                n = n.wrapping_add(1);
                let (q, qd, u) = &table2[n & (TABLE - 1)];
                let (q, qd) = (SVector::from(*q), SVector::from(*qd));
                let ok = model.accelerations(black_box(&q), black_box(&qd), black_box(u), &mut qdd);
                black_box((ok.is_ok(), &qdd));
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("jit_compile");
    g.sample_size(10);
    if let Some(lowered) = &lowered {
        g.bench_function("beam_particle", |b| {
            b.iter(|| black_box(JitModel::<flexlink::model::Dyn>::from_lowered(lowered).is_ok()))
        });
    }
    if let Some(lowered) = &lowered2 {
        g.bench_function("two_link_flexible", |b| {
            b.iter(|| black_box(JitModel::<flexlink::model::Dyn>::from_lowered(lowered).is_ok()))
        });
    }
    // The 64-element beam with a particle: its element programs (the element's, the
    // particle's, the terms outside the elements, each as M, K, r, T, V, as M and r, and as
    // the exact Jacobians), lowered once, compiled anew each time.
    let text64 = include_str!("../scenarios/beam_particle_64.flex");
    if let Some(model) = EquationsOfMotion::from_source_for_kernels(text64)
        .ok()
        .and_then(|eom| InterpretedModel::<Dyn>::new(&eom).ok())
    {
        g.bench_function("beam_particle_64", |b| {
            b.iter_batched(
                || model.clone(),
                |mut m| black_box(m.compile_mesh().is_ok()),
                criterion::BatchSize::SmallInput,
            )
        });
    }
    g.finish();
}

/// The spatial arm's compiled kernels (`spatial_arm/generated` M + r, `spatial_arm/accel` the
/// prepared accelerations), to set their time per operation (the file header's counts) beside
/// the planar models': the same kind of straight-line code, twelve coordinates in space.
fn bench_spatial(c: &mut Criterion) {
    use flexlink_kernels::spatial_arm as s;
    // The arm of docs/multi-link.md's spatial section, at states spread over its slew.
    let p = s::Params::from_array([
        1.0, 0.0005, 60.0, 40.0, 30.0, 1.0, 0.05, 0.02, 0.3, 0.0004, 0.0006, 9.81,
    ]);
    let prepared = s::Prepared::new(&p);
    let mut seed = 0x5eed_u64;
    let mut next = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let table: Vec<([f64; s::N], [f64; s::N], [f64; s::NU])> = (0..TABLE)
        .map(|_| {
            let q = std::array::from_fn(|i| if i < 2 { 2.0 * next() } else { 0.02 * next() });
            let qd = std::array::from_fn(|_| next());
            let u = std::array::from_fn(|_| next());
            (q, qd, u)
        })
        .collect();
    let mut g = c.benchmark_group("spatial_arm");
    bench_mass_and_rhs(&mut g, &p, &table, s::mass_and_rhs);
    let mut n = 0usize;
    g.bench_function("accel", |b| {
        let mut qdd = [0.0; s::N];
        b.iter(|| {
            n = n.wrapping_add(1);
            let (q, qd, u) = &table[n & (TABLE - 1)];
            let ok = s::accelerations_prepared(
                black_box(&prepared),
                black_box(q),
                black_box(qd),
                black_box(u),
                &mut qdd,
            );
            black_box((ok.is_ok(), &qdd));
        })
    });
    g.finish();
}

criterion_group!(
    kernels,
    bench,
    bench_mesh,
    bench_batch,
    bench_jit,
    bench_spatial
);
criterion_main!(kernels);
