//! How generation cost grows with the number of beam elements: derivation, common
//! subexpressions and emission of the rotating beam with a particle on N Hermite elements, each
//! on its own and all three in a row as `flexlink generate` and `model!` run them
//! (`generate/N`: text to the formatted module, the particle's terms on each element left to the
//! element kernels).
//! The operation counts and rustc's cost of the emitted files are reported by
//! `cargo test --release --test it generated::scaling -- --ignored --nocapture` (docs/mesh.md).
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexlink_codegen::{ir::Kernels, kernel_file_from_source, EquationsOfMotion};

/// The exact-kinematics beam with a sliding particle on `n` elements.
fn model(n: usize) -> String {
    format!(
        "model mesh; param rho_a; param ei; param l; param m; param g;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let particle = at(p, x, u);
         kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];"
    )
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("scaling");
    group.sample_size(10);
    for n in [1usize, 2, 4, 8, 64] {
        let text = model(n);
        let eom = EquationsOfMotion::from_source(&text).expect("derives");
        let kernels = Kernels::new(&eom).expect("kernels build");
        group.bench_with_input(BenchmarkId::new("derive", n), &text, |b, text| {
            b.iter(|| EquationsOfMotion::from_source(std::hint::black_box(text)).expect("derives"))
        });
        group.bench_with_input(BenchmarkId::new("cse", n), &eom, |b, eom| {
            b.iter(|| Kernels::new(std::hint::black_box(eom)).expect("kernels build"))
        });
        group.bench_with_input(BenchmarkId::new("emit", n), &eom, |b, eom| {
            b.iter(|| {
                kernels
                    .file(std::hint::black_box(eom), "model/mesh.flex")
                    .expect("emits")
            })
        });
        group.bench_with_input(BenchmarkId::new("generate", n), &text, |b, text| {
            b.iter(|| {
                kernel_file_from_source("model/mesh.flex", std::hint::black_box(text))
                    .expect("generates")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
