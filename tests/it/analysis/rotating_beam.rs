//! The rotating uniform cantilever (`scenarios/rotating_beam.flex`: hub radius zero, ten
//! elements, the inextensible centerline stated with `cumulative` and no stiffening term added
//! by hand) linearized about its steady spin with the hub frozen, against the published
//! flapwise frequencies, and the in-plane (chordwise) frequencies of the same beam in its plane.

use flexlink::codegen::EquationsOfMotion;
use flexlink::linearize::{linearize, Arithmetic, Options, StateSpace};
use serde_json::Value;

fn model_path() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/rotating_beam.flex")
}

/// `rho_a = ei = l = 1`, so the hub rate is the dimensionless `gamma = Omega L^2 sqrt(rho A /
/// EI)` and the frequencies come out in the same units.
fn about_the_spin(eom: &EquationsOfMotion, gamma: f64) -> StateSpace {
    let env = |name: &str| match name {
        "rho_a" | "ei" | "l" => Some(1.0),
        "theta_dot" => Some(gamma),
        _ => Some(0.0),
    };
    let options = Options {
        freeze: vec!["theta".into()],
        outputs: None,
        arithmetic: Arithmetic::Exact,
    };
    linearize(eom, &env, &options).unwrap()
}

/// The distinct frequencies, from the poles `+- i omega`, increasing.
fn frequencies(s: &StateSpace) -> Vec<f64> {
    let poles = s.poles();
    let mut omega: Vec<f64> = poles.iter().filter(|p| p.im > 0.0).map(|p| p.im).collect();
    omega.sort_by(f64::total_cmp);
    for p in &poles {
        assert!(p.re.abs() < 1e-6 * p.im.abs().max(1.0), "{p}");
    }
    omega
}

/// Wright, Smith, Thresher and Wang (1982), Banerjee (2000): the flapwise frequencies of a
/// uniform cantilever rotating about its root, `omega L^2 sqrt(rho A / EI)`.
const PUBLISHED: [(f64, &[f64]); 3] = [
    (1.0, &[3.6816, 22.1810]),
    (5.0, &[6.4495, 25.4461]),
    (10.0, &[11.2023, 33.6404, 74.6493]),
];

#[test]
fn flapwise_frequencies_of_the_rotating_cantilever_are_the_published_ones() {
    let text = std::fs::read_to_string(model_path()).unwrap();
    let eom = EquationsOfMotion::from_source(&text).unwrap();
    assert_eq!(eom.coordinates.len(), 21, "ten elements and the hub");
    for (gamma, published) in PUBLISHED {
        let s = about_the_spin(&eom, gamma);
        // The undeflected beam spinning steadily is an equilibrium.
        assert!(s.equilibrium_residual < 1e-12, "{}", s.equilibrium_residual);
        let omega = frequencies(&s);
        for (k, (&got, &want)) in omega.iter().zip(published).enumerate() {
            let error = (got - want) / want;
            assert!(
                error.abs() < 1e-3,
                "gamma {gamma}, mode {}: {got} against {want} ({error:+.1e})",
                k + 1
            );
        }
    }
}

#[test]
fn chordwise_frequencies_are_the_flapwise_ones_softened_by_the_spin() {
    // The same beam bending in its plane of rotation: the centrifugal force now also pulls
    // the deflected points outward, `rho_a Omega^2 v`, which lowers every squared frequency
    // by exactly `Omega^2`; the Coriolis coupling with the foreshortening is of second order.
    let flap =
        EquationsOfMotion::from_source(&std::fs::read_to_string(model_path()).unwrap()).unwrap();
    let chord = EquationsOfMotion::from_source(
        "model chordwise; param rho_a; param ei; param l; coord theta;
         space x in 0..l elements 10;
         field v = hermite(x, q);
         let p = rot(theta) * [x - cumulative(1/2*d(v, x)^2, x), v];
         kinetic = integral(1/2*rho_a*dot(dt(p), dt(p)));
         potential = integral(1/2*ei*d(v, x, 2)^2);",
    )
    .unwrap();
    let gamma = 5.0;
    let (f, c) = (
        frequencies(&about_the_spin(&flap, gamma)),
        frequencies(&about_the_spin(&chord, gamma)),
    );
    assert_eq!(f.len(), c.len());
    // The identity is exact; the poles are eigenvalues of A in f64, whose entries reach the
    // square of the highest frequency (about 1e6 on ten elements): 3e-9 of the second mode.
    for (flap, chord) in f.iter().zip(&c).take(6) {
        let expected = (flap * flap - gamma * gamma).sqrt();
        assert!(
            (chord - expected).abs() < 1e-7 * flap,
            "{chord} against {expected}"
        );
    }
}

#[test]
fn the_command_line_gives_the_same_poles() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args([
            "linearize",
            "scenarios/rotating_beam.flex",
            "--param",
            "rho_a=1,ei=1,l=1",
            "--qd",
            "theta=10",
            "--freeze",
            "theta",
            "--json",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut omega: Vec<f64> = json["poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["im"].as_f64().unwrap())
        .filter(|w| *w > 0.0)
        .collect();
    omega.sort_by(f64::total_cmp);
    for (got, want) in omega.iter().zip(PUBLISHED[2].1) {
        assert!(((got - want) / want).abs() < 1e-3, "{got} against {want}");
    }
}
