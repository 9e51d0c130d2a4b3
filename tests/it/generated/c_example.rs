//! `examples/c/main.c`: built against the generated C kernels of `beam_particle` with warnings
//! as errors, run, and its RK4 trajectory compared with the same steps taken in Rust with the
//! Rust kernel's fused accelerations (the same arithmetic in the same order, so to 1e-14
//! relative).

use std::process::Command;

use flexlink_codegen::c_files_from_source;
use flexlink_kernels::beam_particle as k;

use super::c_kernels::{c_compiler, compile, scratch};

const N: usize = k::N;

/// `derivative` of the example in Rust: the fused accelerations of the Rust kernel.
fn derivative(p: &k::Params, x: &[f64; 2 * N]) -> [f64; 2 * N] {
    let (q, qd): ([f64; N], [f64; N]) =
        (x[..N].try_into().expect("N"), x[N..].try_into().expect("N"));
    let mut dx = [0.0; 2 * N];
    dx[..N].copy_from_slice(&qd);
    let mut qdd = [0.0; N];
    k::accelerations(p, &q, &qd, &[0.2, 0.0], &mut qdd).expect("M is positive definite");
    dx[N..].copy_from_slice(&qdd);
    dx
}

/// The example's 200 RK4 steps of 1 ms from `u = 0.5`, at rest.
#[allow(clippy::needless_range_loop)]
fn trajectory() -> [f64; 2 * N] {
    let p = k::Params::from_array([0.5, 20.0, 1.0, 0.1, 9.81]);
    let mut x = [0.0; 2 * N];
    x[k::U] = 0.5;
    let (h, c) = (1e-3, [0.0, 0.5, 0.5, 1.0]);
    for _ in 0..200 {
        let mut ks = [[0.0; 2 * N]; 4];
        for s in 0..4 {
            let mut y = x;
            if s > 0 {
                for i in 0..2 * N {
                    y[i] = x[i] + c[s] * h * ks[s - 1][i];
                }
            }
            ks[s] = derivative(&p, &y);
        }
        for i in 0..2 * N {
            x[i] += h / 6.0 * (ks[0][i] + 2.0 * (ks[1][i] + ks[2][i]) + ks[3][i]);
        }
    }
    x
}

#[test]
fn the_c_example_integrates_beam_particle_as_the_rust_kernel_does() {
    let Some(cc) = c_compiler() else { return };
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!("{root}/model/beam_particle.flex")).expect("model");
    let files = c_files_from_source("model/beam_particle.flex", &text).expect("emits C");
    let dir = scratch("example");
    std::fs::write(dir.join("beam_particle.h"), &files.header).expect("header");
    std::fs::write(dir.join("beam_particle.c"), &files.source).expect("source");
    std::fs::copy(format!("{root}/examples/c/main.c"), dir.join("main.c")).expect("example");
    let exe = compile(&cc, &dir, &["main.c", "beam_particle.c"], "example");
    let out = Command::new(&exe).output().expect("the example runs");
    assert!(out.status.success());
    let printed: Vec<f64> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| l.parse().expect("a number a line"))
        .collect();
    let expected = trajectory();
    assert_eq!(printed.len(), expected.len());
    for (i, (c, r)) in printed.iter().zip(&expected).enumerate() {
        assert!(
            (c - r).abs() <= 1e-14 * r.abs(),
            "state entry {i}: C {c:e}, Rust {r:e}"
        );
    }
    // The particle has moved and the hub turned: the run did something.
    assert!((expected[k::U] - 0.5).abs() > 1e-3 && expected[k::THETA].abs() > 1e-2);
}
