//! Cost of the whole derivation: model file text to M, K, r, T and V.
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

use criterion::{criterion_group, criterion_main, Criterion};
use flexlink_codegen::EquationsOfMotion;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("derive");
    for model in ["beam_particle", "beam_particle_seed", "two_link_flexible"] {
        let path = format!("{}/model/{model}.flex", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).expect("model file");
        group.bench_function(model, |b| {
            b.iter(|| EquationsOfMotion::from_source(std::hint::black_box(&text)).expect("derives"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
