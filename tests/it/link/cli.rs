//! The `modes`, `statespace` and `estimate` subcommands end to end: JSON shape, values
//! against analytic references, exit codes.
// Reference values are quoted with all the digits of their source.
#![allow(clippy::excessive_precision)]

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn modes_json_has_clamped_free_values() {
    let v = json(&[
        "modes", "--length", "2", "--ei", "10", "--rho-a", "0.5", "--count", "3", "--json",
    ]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let bl = modes[1]["beta_l"].as_f64().unwrap();
    assert!((bl - 4.694_091_132_974_174_6).abs() < 1e-12);
    // omega = (bl / l)^2 sqrt(EI / rho A); gamma = 2 / (beta^2 sqrt(l)).
    let beta = bl / 2.0;
    let omega = beta * beta * (10.0f64 / 0.5).sqrt();
    assert!((modes[1]["omega"].as_f64().unwrap() - omega).abs() < 1e-10 * omega);
    let gamma = 2.0 / (beta * beta * 2f64.sqrt());
    assert!((modes[1]["gamma"].as_f64().unwrap() - gamma).abs() < 1e-12);
    assert!(
        (modes[0]["phi_dd_root"].as_f64().unwrap()
            - 2.0 * (1.875_104_068_711_961_2f64 / 2.0).powi(2) / 2f64.sqrt())
        .abs()
            < 1e-10
    );
    assert_eq!(v["boundary"], "clamped_free");
}

#[test]
fn modes_with_a_huge_hub_are_clamped_free() {
    let v = json(&[
        "modes",
        "--length",
        "1",
        "--ei",
        "1",
        "--rho-a",
        "1",
        "--hub-inertia",
        "1e12",
        "--count",
        "2",
        "--json",
    ]);
    assert_eq!(v["boundary"], "hub_inertia");
    let bl = v["modes"][0]["beta_l"].as_f64().unwrap();
    assert!((bl - 1.875_104_068_711_961_2).abs() < 1e-9);
}

#[test]
fn statespace_json_shapes_and_flags() {
    let v = json(&[
        "statespace",
        "--length",
        "1",
        "--ei",
        "7.875",
        "--rho-a",
        "0.405",
        "--hub-inertia",
        "0.05",
        "--modes",
        "3",
        "--gauge",
        "0.1",
        "--c",
        "0.0015",
        "--json",
    ]);
    assert_eq!(v["a"].as_array().unwrap().len(), 8);
    assert_eq!(v["c"].as_array().unwrap().len(), 4);
    assert_eq!(v["c"][0].as_array().unwrap().len(), 8);
    assert_eq!(v["state"][1], "q1_dot");
    assert_eq!(v["minimum_phase"]["y"], false);
    assert_eq!(v["minimum_phase"]["y_r"], true);
    assert_eq!(v["zeros"]["y_r"].as_array().unwrap().len(), 6);
    assert_eq!(v["poles"].as_array().unwrap().len(), 8);
    // B carries M^{-1} e1 at the rate rows: first entry 1 / (I_h + I_b - rho_a sum gamma^2).
    let b1 = v["b"][1][0].as_f64().unwrap();
    let ieff = v["inertia"]["effective"].as_f64().unwrap();
    assert!((b1 * ieff - 1.0).abs() < 1e-12);
    assert_eq!(v["y_r_passivity_hub_inertia"][0]["unbounded"], true);
}

#[test]
fn estimate_json_and_missing_gauges() {
    let v = json(&[
        "estimate",
        "--length",
        "1",
        "--modes",
        "2",
        "--gauges",
        "0.1,0.4,0.7",
        "--strains",
        "1e-4,-2e-5,-1e-5",
        "--c",
        "0.0015",
        "--noise",
        "1e-6",
        "--json",
    ]);
    assert_eq!(v["q"].as_array().unwrap().len(), 2);
    assert!(v["tip_std"].as_f64().unwrap() > 0.0);
    assert!(v["condition_number"].as_f64().unwrap() >= 1.0);
    let (code, _, err) = run(&[
        "estimate",
        "--length",
        "1",
        "--modes",
        "3",
        "--gauges",
        "0.1,0.4",
        "--strains",
        "-1e-4,2e-5",
        "--c",
        "0.0015",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("1 gauge(s) missing"), "{err}");
    assert!(err.contains("--min-norm"));
    let v = json(&[
        "estimate",
        "--length",
        "1",
        "--modes",
        "3",
        "--gauges",
        "0.1,0.4",
        "--strains",
        "-1e-4,2e-5",
        "--c",
        "0.0015",
        "--min-norm",
        "--json",
    ]);
    assert_eq!(v["min_norm"], true);
}

#[test]
fn bad_values_and_usage_errors_exit_2() {
    let (code, _, err) = run(&["modes", "--length", "-1", "--ei", "1", "--rho-a", "1"]);
    assert_eq!(code, 2);
    assert!(err.contains("`length` must be positive"), "{err}");
    let (code, _, _) = run(&["modes", "--length", "1"]);
    assert_eq!(code, 2);
    let (code, _, err) = run(&[
        "statespace",
        "--length",
        "1",
        "--ei",
        "1",
        "--rho-a",
        "1",
        "--hub-inertia",
        "0.1",
        "--modes",
        "2",
        "--gauge",
        "3",
        "--c",
        "0.001",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("outside the link"), "{err}");
}
