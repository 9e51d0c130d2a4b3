//! Cost of the symbolic core on the one-element beam: build the kinetic and potential energy
//! densities of a rotating Hermite element and integrate them over the beam.

use criterion::{criterion_group, criterion_main, Criterion};
use flexlink_codegen::{symbolic::TimeCoordinate, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).expect("valid expression")
}

/// T and V of one rotating beam element, the seed's conventions: P(x) = R(theta) [x, w].
fn beam_energies() -> (Expr, Expr) {
    let n1 = e("3*(x/l)^2 - 2*(x/l)^3");
    let n2 = e("l*((x/l)^3 - (x/l)^2)");
    let w = &(&n1 * &e("q1")) + &(&n2 * &e("q2"));
    let (c, s) = (Expr::cos("theta"), Expr::sin("theta"));
    let x = e("x");
    let px = &(&c * &x) - &(&s * &w);
    let py = &(&s * &x) + &(&c * &w);
    let coords: Vec<_> = ["q1", "q2", "theta"]
        .iter()
        .map(|n| TimeCoordinate::named(n))
        .collect();
    let (vx, vy) = (px.time_derivative(&coords), py.time_derivative(&coords));
    let kinetic_density =
        (&(&vx * &vx) + &(&vy * &vy)).scale(&flexlink_codegen::Rational::new(1, 2).unwrap());
    let kinetic = (&kinetic_density * &e("rho_a"))
        .integrate("x", &e("0"), &e("l"))
        .expect("polynomial");
    let wxx = w.diff("x").diff("x");
    let potential_density = &(&e("1/2*ei") * &(&wxx * &wxx)) + &(&e("rho_a*g") * &py);
    let potential = potential_density
        .integrate("x", &e("0"), &e("l"))
        .expect("polynomial");
    (kinetic, potential)
}

fn bench(c: &mut Criterion) {
    let (t, v) = beam_energies();
    eprintln!("T has {} terms, V has {} terms", t.len(), v.len());
    c.bench_function("core/beam_element_energies", |b| b.iter(beam_energies));
}

criterion_group!(benches, bench);
criterion_main!(benches);
