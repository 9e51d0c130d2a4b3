//! One right-hand side of the rotating beam with a particle on 8, 64, 256 and 1024 elements,
//! through the product path `flexlink simulate` runs ([`flexlink::kernels::BeamParticle8Mesh`],
//! the element kernels of `model/beam_particle_8.flex` assembled by
//! `flexlink::assembly::AssembledMesh` over any number of elements): `rhs/N` the model's
//! accelerations (the fixed part of M factored once, only the particle's element and the
//! border factored per call), `assembled/N` the same with M assembled whole and factored in
//! arrow storage at every call (`AssembledMesh::assembled_accelerations`, the interpreter's
//! path).
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use flexlink::kernels::BeamParticle8Mesh;
use flexlink::model::Model;
use flexlink_kernels::beam_particle_8 as k;
use nalgebra::DVector;

#[path = "../tests/common/mesh_state.rs"]
mod mesh_state;
use mesh_state::state;

fn mesh(c: &mut Criterion) {
    let p = k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let mut group = c.benchmark_group("mesh");
    for elements in [8, 64, 256, 1024] {
        let model = BeamParticle8Mesh::with_elements(elements, p).expect("a re-meshable kernel");
        let n = model.coordinates().len();
        let (q, qd) = state(n, 0.61, 0.3);
        let inputs = [0.4, -0.2];
        let mut out = DVector::zeros(n);
        group.bench_function(format!("rhs/{elements}"), |b| {
            b.iter(|| {
                let ok = model.accelerations(black_box(&q), black_box(&qd), &inputs, &mut out);
                black_box((ok.is_ok(), out[n - 1]))
            })
        });
        if elements == 1024 {
            continue;
        }
        group.bench_function(format!("assembled/{elements}"), |b| {
            b.iter(|| {
                let ok = model.mesh().assembled_accelerations(
                    black_box(q.as_slice()),
                    black_box(qd.as_slice()),
                    &inputs,
                    out.as_mut_slice(),
                );
                black_box((ok.is_ok(), out[n - 1]))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, mesh);
criterion_main!(benches);
