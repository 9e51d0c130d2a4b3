//! One right-hand side of the rotating beam with a particle on 8, 64 and 256 elements: assemble
//! M and r from the element kernels and solve the accelerations, `rhs/N` with the fixed part
//! of M factored once (only the corner and the particle's element change), `assembled/N` with
//! M assembled whole and factored as an arrow matrix in O(N) at every call. The element kernels are those of the shipped eight-element model, assembled
//! at run time for any number of elements (`benches/common/mesh_beam.rs`).
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use flexlink_kernels::beam_particle_8 as k;

#[path = "common/mesh_beam.rs"]
#[allow(dead_code)]
mod mesh_beam;

use mesh_beam::{state, MeshBeam};

fn mesh(c: &mut Criterion) {
    let p = k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let mut group = c.benchmark_group("mesh");
    for elements in [8, 64, 256] {
        let mut beam = MeshBeam::new(elements, p);
        let n = beam.dimension();
        let (q, qd) = state(n, 0.61, 0.3);
        let inputs = [0.4, -0.2];
        let mut out = vec![0.0; n];
        group.bench_function(format!("rhs/{elements}"), |b| {
            b.iter(|| {
                let ok = beam.accelerations(black_box(&q), black_box(&qd), &inputs, &mut out);
                black_box((ok, out[n - 1]))
            })
        });
        // The same right-hand side with M assembled whole and factored at every call.
        group.bench_function(format!("assembled/{elements}"), |b| {
            b.iter(|| {
                let ok =
                    beam.assembled_accelerations(black_box(&q), black_box(&qd), &inputs, &mut out);
                black_box((ok, out[n - 1]))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, mesh);
criterion_main!(benches);
