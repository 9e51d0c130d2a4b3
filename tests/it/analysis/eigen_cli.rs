//! `flexlink eigen` from the command line.

use std::process::Command;

fn flexlink(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

const BEAM: [&str; 6] = [
    "--param",
    "rho_a=1,ei=1,l=1,m=0,g=0",
    "--q",
    "q1=0,q2=0,u=0.5,theta=0",
    "--freeze",
    "u,theta",
];

#[test]
fn one_element_beam_frequencies_as_json() {
    let mut args = vec!["eigen", "model/beam_particle.flex"];
    args.extend(BEAM);
    args.push("--json");
    let out = flexlink(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["free"], serde_json::json!(["q1", "q2"]));
    let omega = v["modes"][0]["omega"].as_f64().unwrap();
    let exact = 1.875_104_068_711_961_f64.powi(2);
    assert!((omega - exact).abs() / exact < 5e-3, "{omega}");
    assert_eq!(v["modes"][0]["stable"], true);
    assert!(v["equilibrium_residual"].as_f64().unwrap() < 1e-12);
}

#[test]
fn bad_freeze_and_missing_names_are_reported() {
    let out = flexlink(&[
        "eigen",
        "model/beam_particle.flex",
        "--param",
        "rho_a=1,ei=1,l=1,m=0,g=0",
        "--q",
        "q1=0,q2=0,u=0.5,theta=0",
        "--freeze",
        "phi",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--freeze: unknown name `phi`"));
    let out = flexlink(&[
        "eigen",
        "model/beam_particle.flex",
        "--param",
        "rho_a=1",
        "--q",
        "q1=0",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn coordinates_and_velocities_not_given_are_zero_and_listed() {
    // Only `u` is given: the deflections and the hub angle start at zero, every velocity too.
    let out = flexlink(&[
        "eigen",
        "model/beam_particle.flex",
        "--param",
        "rho_a=1,ei=1,l=1,m=0,g=0",
        "--q",
        "u=0.5",
        "--freeze",
        "u,theta",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        v["defaulted"],
        serde_json::json!({
            "q": ["q1", "q2", "theta"],
            "qd": ["q1", "q2", "u", "theta"],
            "input": ["tau", "f"],
        })
    );
    // The same modes as with every coordinate spelled out.
    let mut args = vec!["eigen", "model/beam_particle.flex"];
    args.extend(BEAM);
    args.push("--json");
    let full: serde_json::Value = serde_json::from_slice(&flexlink(&args).stdout).unwrap();
    assert_eq!(v["modes"], full["modes"]);
    assert_eq!(
        full["defaulted"],
        serde_json::json!({"q": [], "qd": ["q1", "q2", "u", "theta"], "input": ["tau", "f"]})
    );
}
