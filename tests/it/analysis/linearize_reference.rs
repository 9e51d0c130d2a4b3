//! `flexlink linearize` against an independent linearization of the beam with a moving
//! particle: A and B as central differences of `f(x, u) = [q', M^-1 (r - K q)]` at 60 digits
//! over the SymPy derivation (`benches/sympy_baseline/linearize_reference.py`), at 24 states
//! mostly far from any equilibrium and 9 with coordinates frozen.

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

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|row| {
            row.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().expect("number"))
                .collect()
        })
        .collect()
}

/// The largest error of `got` against `want`, relative to each entry, with a floor of 1e-13
/// of the largest entry in its row (entries that vanish exactly, or nearly, against the rest
/// of their equation). Returns (worst relative error, where).
fn worst(got: &[Vec<f64>], want: &[Vec<f64>]) -> (f64, String) {
    assert_eq!(got.len(), want.len(), "row count");
    let mut worst = (0.0, String::new());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(g.len(), w.len(), "column count");
        let row_scale = w.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (j, (x, y)) in g.iter().zip(w).enumerate() {
            let err = (x - y).abs() / y.abs().max(1e-13 * row_scale).max(f64::MIN_POSITIVE);
            if err > worst.0 {
                worst = (err, format!("[{i}][{j}] = {x:e} vs {y:e}"));
            }
        }
    }
    worst
}

fn check(extra: &[&str], tolerance: f64) -> f64 {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/beam_particle_linearize_reference.json"
    );
    let cases: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(path).expect("reference")).expect("json");
    assert_eq!(cases.len(), 33);
    let mut overall: f64 = 0.0;
    for case in &cases {
        let name = case["name"].as_str().unwrap_or("case");
        let freeze: Vec<&str> = case["freeze"]
            .as_array()
            .expect("freeze")
            .iter()
            .filter_map(Value::as_str)
            .collect();
        let (param, q, qd, input) = (
            assignments(&case["param"]),
            assignments(&case["q"]),
            assignments(&case["qd"]),
            assignments(&case["input"]),
        );
        let freeze = freeze.join(",");
        let mut args = vec![
            "linearize",
            "model/beam_particle.flex",
            "--param",
            &param,
            "--q",
            &q,
            "--qd",
            &qd,
            "--input",
            &input,
            "--outputs",
            "tip_deflection,particle_deflection",
            "--json",
        ];
        if !freeze.is_empty() {
            args.extend(["--freeze", &freeze]);
        }
        args.extend(extra);
        let out = flexlink(&args);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let got: Value = serde_json::from_slice(&out.stdout).expect("json output");
        assert_eq!(got["state"], case["state"], "{name}");
        assert_eq!(got["inputs"], case["inputs"], "{name}");
        assert_eq!(got["outputs"], case["outputs"], "{name}");
        for key in ["a", "b", "c"] {
            let (err, at) = worst(&matrix(&got[key]), &matrix(&case[key]));
            assert!(
                err <= tolerance,
                "{name}: {key}{at}: relative error {err:e} above {tolerance:e}"
            );
            overall = overall.max(err);
        }
        let d = matrix(&got["d"]);
        assert!(d.iter().flatten().all(|x| *x == 0.0), "{name}: D = 0");
        let qdd: Vec<f64> = case["qdd"]
            .as_array()
            .expect("qdd")
            .iter()
            .map(|x| x.as_f64().expect("number"))
            .collect();
        let norm = qdd.iter().map(|x| x * x).sum::<f64>().sqrt();
        let residual = got["equilibrium_residual"].as_f64().expect("residual");
        assert!(
            (residual - norm).abs() <= 1e-12 * norm,
            "{name}: equilibrium residual {residual} vs |qdd| {norm}"
        );
    }
    overall
}

#[test]
fn exact_arithmetic_agrees_to_1e_10() {
    let err = check(&["--exact"], 1e-10);
    eprintln!("exact: worst relative error {err:e}");
}

#[test]
fn every_evaluator_agrees_to_1e_10() {
    for evaluator in ["compiled", "jit", "interpreter"] {
        let err = check(&["--evaluator", evaluator], 1e-10);
        eprintln!("{evaluator}: worst relative error {err:e}");
    }
}
