//! `flexlink eval` against values from an independent derivation (SymPy, evaluated with mpmath
//! at 30 digits: `benches/sympy_baseline/reference.py`), at many states and parameter sets.

use std::process::Command;

use serde_json::Value;

fn flexlink(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("flexlink runs")
}

fn assignments(v: &Value) -> String {
    v.as_object()
        .expect("object")
        .iter()
        .map(|(k, x)| format!("{k}={}", x.as_f64().expect("number")))
        .collect::<Vec<_>>()
        .join(",")
}

fn flatten(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(items) => items.iter().flat_map(flatten).collect(),
        other => vec![other.as_f64().expect("number")],
    }
}

/// Relative 1e-12 entry by entry. `eval` works in exact arithmetic (only sin and cos are
/// rounded), so even entries that are differences of large terms keep their relative accuracy;
/// the absolute floor of 1e-20 of the quantity's largest entry only admits the reference's own
/// residue at entries that vanish exactly (30-digit evaluation leaves 1e-31 there).
fn assert_close(name: &str, case: &str, got: &Value, want: &Value) {
    let (got, want) = (flatten(got), flatten(want));
    assert_eq!(got.len(), want.len(), "{case}: {name} has the wrong shape");
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        let tol = 1e-12 * w.abs() + 1e-20 * scale;
        assert!(
            (g - w).abs() <= tol,
            "{case}: {name}[{i}] = {g}, reference {w} (tolerance {tol:e})"
        );
    }
}

fn check(model: &str, reference: &str) {
    let path = format!("{}/tests/data/{reference}", env!("CARGO_MANIFEST_DIR"));
    let cases: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(path).expect("reference")).expect("json");
    assert!(cases.len() >= 8);
    for case in &cases {
        let name = case["name"].as_str().unwrap_or("case");
        let (param, q, qd, input) = (
            assignments(&case["param"]),
            assignments(&case["q"]),
            assignments(&case["qd"]),
            assignments(&case["input"]),
        );
        let out = flexlink(&[
            "eval", model, "--param", &param, "--q", &q, "--qd", &qd, "--input", &input, "--json",
        ]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let got: Value = serde_json::from_slice(&out.stdout).expect("json output");
        assert_eq!(
            got["coordinates"],
            serde_json::json!(["q1", "q2", "u", "theta"])
        );
        for key in [
            "mass_matrix",
            "stiffness",
            "rhs",
            "qdd",
            "kinetic_energy",
            "potential_energy",
        ] {
            assert_close(key, name, &got[key], &case[key]);
        }
    }
}

#[test]
fn exact_kinematics_match_the_independent_derivation() {
    check("model/beam_particle.flex", "beam_particle_reference.json");
}

#[test]
fn seed_kinematics_match_the_independent_derivation() {
    check(
        "model/beam_particle_seed.flex",
        "beam_particle_seed_reference.json",
    );
}

#[test]
fn missing_and_unknown_names_are_usage_errors_listing_the_expected_names() {
    let out = flexlink(&[
        "eval",
        "model/beam_particle.flex",
        "--param",
        "rho_a=1,ei=1,l=1,m=1",
        "--q",
        "q1=0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("missing `g`") && err.contains("`rho_a`, `ei`, `l`, `m`, `g`"),
        "{err}"
    );
    let out = flexlink(&[
        "eval",
        "model/beam_particle.flex",
        "--param",
        "rho_a=1,ei=1,l=1,m=1,g=1,zeta=2",
        "--q",
        "q1=0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown name `zeta`"));
}

#[test]
fn a_broken_model_reports_its_location() {
    let dir = std::env::temp_dir().join(format!("flexlink-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("broken.flex");
    std::fs::write(
        &file,
        "model broken;\ncoord theta;\nkinetic = 1/2*thta_dot^2;\npotential = 0;\n",
    )
    .unwrap();
    let out = flexlink(&[
        "eval",
        file.to_str().unwrap(),
        "--q",
        "theta=0",
        "--qd",
        "theta=0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("broken.flex:3:15: error: unknown name `thta_dot`; did you mean `theta_dot`?"),
        "{err}"
    );
}
