//! `flexlink linearize` and `flexlink bode`: the flexible link against `flexlink statespace`
//! and its closed-form zeros, the frequency response against `(K - w^2 M)^-1`, a mesh model
//! against differences, and the errors users see.

use std::process::Command;

use flexlink::codegen::{EquationsOfMotion, Rational};
use flexlink::linearize::{linearize, Arithmetic, Options};
use flexlink::link::{AssumedModes, Link};
use nalgebra::{Complex, DMatrix, DVector};
use serde_json::Value;

fn flexlink(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("flexlink runs")
}

fn json(args: &[&str]) -> Value {
    let out = flexlink(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("json output")
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().expect("number"))
                .collect()
        })
        .collect();
    DMatrix::from_fn(rows.len(), rows.first().map_or(0, Vec::len), |i, j| {
        rows[i][j]
    })
}

/// The aluminium strip of `tests/flexible_link_model.rs`: 1 m, EI = 2.1 N m^2, rho A = 0.27
/// kg/m, hub 0.02 kg m^2, two clamped-free modes.
fn link_model() -> (AssumedModes, String) {
    let link = Link::new(1.0, 2.1, 0.27).unwrap();
    let assumed = AssumedModes::new(&link, 0.02, 2).unwrap();
    let (omega, gamma) = (assumed.clamped_frequencies(), assumed.gammas());
    let tip: Vec<f64> = assumed.modes.iter().map(|m| m.phi(link.length)).collect();
    let param = format!(
        "i_h=0.02,rho_a=0.27,l=1,omega2={},omega3={},gamma2={},gamma3={},phi2_tip={},phi3_tip={}",
        omega[0], omega[1], gamma[0], gamma[1], tip[0], tip[1]
    );
    (assumed, param)
}

fn close(got: &DMatrix<f64>, want: &DMatrix<f64>, tol: f64, what: &str) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    let scale = want.amax();
    for i in 0..want.nrows() {
        for j in 0..want.ncols() {
            let (g, w) = (got[(i, j)], want[(i, j)]);
            assert!(
                (g - w).abs() <= tol * w.abs().max(scale * 1e-3),
                "{what}[{i}][{j}] = {g:e}, expected {w:e}"
            );
        }
    }
}

#[test]
fn flexible_link_at_rest_is_the_statespace_of_the_closed_form() {
    let (_, param) = link_model();
    let ours = json(&[
        "linearize",
        "model/flexible_link.flex",
        "--param",
        &param,
        "--outputs",
        "q1,tip_position,reflected_tip",
        "--json",
    ]);
    let reference = json(&[
        "statespace",
        "--length",
        "1",
        "--ei",
        "2.1",
        "--rho-a",
        "0.27",
        "--hub-inertia",
        "0.02",
        "--modes",
        "2",
        "--gauge",
        "0.1",
        "--c",
        "0.001",
        "--json",
    ]);
    assert_eq!(
        ours["state"],
        serde_json::json!(["q1", "q2", "q3", "q1_dot", "q2_dot", "q3_dot"])
    );
    assert_eq!(ours["equilibrium_residual"], 0.0);
    assert_eq!(
        ours["defaulted"],
        serde_json::json!({"q": ["q1", "q2", "q3"], "qd": ["q1", "q2", "q3"], "input": ["tau"]})
    );
    // statespace interleaves [q1, q1', q2, q2', ..]; linearize lists positions, then rates.
    let n = 3;
    let p = |s: usize| s / 2 + n * (s % 2);
    let (a_ss, b_ss, c_ss) = (
        matrix(&reference["a"]),
        matrix(&reference["b"]),
        matrix(&reference["c"]),
    );
    let a = DMatrix::from_fn(2 * n, 2 * n, |i, j| a_ss[(p_inv(i, n), p_inv(j, n))]);
    let b = DMatrix::from_fn(2 * n, 1, |i, _| b_ss[(p_inv(i, n), 0)]);
    // Outputs: statespace rows q1, strain, y, y_r; ours q1, tip_position, reflected_tip.
    let c = DMatrix::from_fn(3, 2 * n, |i, j| c_ss[([0, 2, 3][i], p_inv(j, n))]);
    assert_eq!(p(p_inv(4, n)), 4);
    close(&matrix(&ours["a"]), &a, 1e-10, "A");
    close(&matrix(&ours["b"]), &b, 1e-10, "B");
    close(&matrix(&ours["c"]), &c, 1e-10, "C");
    assert_eq!(matrix(&ours["d"]), DMatrix::zeros(3, 1));
    // Poles: the double rigid pole at 0 and +-i Omega_k.
    let poles = ours["poles"].as_array().unwrap();
    let omega: Vec<f64> = reference["natural_frequencies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(poles.len(), 6);
    for (k, w) in omega.iter().enumerate() {
        for (sign, pole) in [(-1.0, &poles[2 + 2 * k]), (1.0, &poles[3 + 2 * k])] {
            let (re, im) = (pole["re"].as_f64().unwrap(), pole["im"].as_f64().unwrap());
            assert!(re.abs() < 1e-9 * w && (im - sign * w).abs() < 1e-10 * w);
        }
    }
}

/// The linearize index of the statespace entry `s` (inverse of the interleaving).
fn p_inv(i: usize, n: usize) -> usize {
    if i < n {
        2 * i
    } else {
        2 * (i - n) + 1
    }
}

#[test]
fn hub_angle_zeros_are_the_clamped_free_frequencies() {
    // tau -> q1 of the link on a hub: the zeros are +-i omega_k of the clamped-free modes
    // (with the hub held still, the beam vibrates in its clamped modes).
    let (assumed, param) = link_model();
    let out = json(&[
        "bode",
        "model/flexible_link.flex",
        "--param",
        &param,
        "--to-output",
        "q1",
        "--from",
        "1",
        "--to",
        "300",
        "--points",
        "50",
        "--json",
    ]);
    let zeros = out["zeros"].as_array().unwrap();
    let omega = assumed.clamped_frequencies();
    assert_eq!(zeros.len(), 4);
    for (k, w) in omega.iter().enumerate() {
        for (sign, z) in [(-1.0, &zeros[2 * k]), (1.0, &zeros[2 * k + 1])] {
            let (re, im) = (z["re"].as_f64().unwrap(), z["im"].as_f64().unwrap());
            assert!(re.abs() < 1e-9 * w, "zero {re} {im}");
            assert!(
                (im - sign * w).abs() < 1e-10 * w,
                "zero {im} vs {}",
                sign * w
            );
        }
    }
    // Collocated: the phase stays at -180 below the first zero and alternates 0 / -180.
    let phase: Vec<f64> = out["phase_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(phase
        .iter()
        .all(|p| (p + 180.0).abs() < 1e-6 || p.abs() < 1e-6));
    assert!((phase[0] + 180.0).abs() < 1e-6);
}

#[test]
fn frequency_response_is_the_dynamic_compliance() {
    // G(jw) of tau -> q1 is [(K - w^2 M)^-1]_11 of the assumed-modes matrices.
    let (assumed, param) = link_model();
    let out = json(&[
        "bode",
        "model/flexible_link.flex",
        "--param",
        &param,
        "--from-input",
        "tau",
        "--to-output",
        "q1",
        "--from",
        "0.5",
        "--to",
        "500",
        "--points",
        "37",
        "--json",
    ]);
    let omega: Vec<f64> = out["omega"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(omega.len(), 37);
    assert!((omega[0] - 0.5).abs() < 1e-15 && (omega[36] - 500.0).abs() < 1e-12);
    let mag = out["magnitude_db"].as_array().unwrap();
    for (w, m) in omega.iter().zip(mag) {
        let dyn_stiffness = &assumed.stiffness - &assumed.mass * (w * w);
        let e1 = DVector::from_fn(3, |i, _| if i == 0 { 1.0 } else { 0.0 });
        let g = dyn_stiffness.lu().solve(&e1).unwrap()[0];
        let want = 20.0 * g.abs().log10();
        let got = m.as_f64().unwrap();
        assert!((got - want).abs() < 1e-8, "w = {w}: {got} dB vs {want} dB");
    }
}

#[test]
fn tip_position_is_non_minimum_phase_and_the_plot_is_written() {
    let (_, param) = link_model();
    let dir = std::env::temp_dir().join(format!("flexlink-bode-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("tip.svg");
    let out = json(&[
        "bode",
        "model/flexible_link.flex",
        "--param",
        &param,
        "--to-output",
        "tip_position",
        "--from",
        "1",
        "--to",
        "300",
        "--svg",
        svg.to_str().unwrap(),
        "--json",
    ]);
    // One zero in the right half plane per mode: the phase falls 180 at each pole and never
    // comes back.
    let zeros = out["zeros"].as_array().unwrap();
    assert!(zeros.iter().any(|z| z["re"].as_f64().unwrap() > 1.0));
    let phase = out["phase_deg"].as_array().unwrap();
    assert!((phase[0].as_f64().unwrap() + 180.0).abs() < 1e-6);
    assert!((phase[phase.len() - 1].as_f64().unwrap() + 540.0).abs() < 1e-6);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    for label in [
        "omega [rad/s]",
        "magnitude [dB]",
        "phase [deg]",
        "tau -&gt; tip_position",
    ] {
        assert!(text.contains(label), "the plot lacks `{label}`");
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn failure(args: &[&str]) -> (i32, String) {
    let out = flexlink(args);
    assert!(!out.status.success(), "{args:?} should fail");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn errors_name_the_problem() {
    let (_, param) = link_model();
    let model = "model/flexible_link.flex";
    let cases: [(&[&str], i32, &str); 7] = [
        (
            &["linearize", model, "--param", &param, "--q", "zz=1"],
            2,
            "--q: unknown name `zz`",
        ),
        (
            &["linearize", model, "--param", "i_h=1"],
            2,
            "--param: missing",
        ),
        (
            &["linearize", model, "--param", &param, "--freeze", "q9"],
            2,
            "--freeze: unknown name `q9`",
        ),
        (
            &["linearize", model, "--param", &param, "--outputs", "nope"],
            2,
            "--outputs: unknown name `nope`",
        ),
        (
            &[
                "linearize",
                model,
                "--param",
                &param,
                "--freeze",
                "q1",
                "--outputs",
                "q1",
            ],
            2,
            "output `q1` is a frozen coordinate",
        ),
        (
            &[
                "bode",
                model,
                "--param",
                &param,
                "--to-output",
                "q1",
                "--from",
                "10",
                "--to",
                "1",
            ],
            2,
            "0 < from < to",
        ),
        (
            &[
                "bode",
                model,
                "--param",
                &param,
                "--from-input",
                "f",
                "--to-output",
                "q1",
                "--from",
                "1",
                "--to",
                "10",
            ],
            2,
            "unknown input `f`",
        ),
    ];
    for (args, code, message) in cases {
        let (got, stderr) = failure(args);
        assert_eq!(got, code, "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    // A massless link with no hub: M is singular.
    let singular = param
        .replace("i_h=0.02", "i_h=0")
        .replace("rho_a=0.27", "rho_a=0");
    let (code, stderr) = failure(&["linearize", model, "--param", &singular]);
    assert_eq!(code, 1);
    assert!(stderr.contains("not positive definite"), "{stderr}");
    // The particle off the beam of the mesh model.
    let (code, stderr) = failure(&[
        "linearize",
        "model/beam_particle_8.flex",
        "--param",
        "rho_a=0.5,ei=20,l=1,m=0.1,g=9.81",
        "--q",
        "u=1.5",
    ]);
    assert_eq!(code, 1);
    assert!(stderr.contains("outside the mesh"), "{stderr}");
}

#[test]
fn text_output_lists_the_matrices() {
    let (_, param) = link_model();
    let out = flexlink(&["linearize", "model/flexible_link.flex", "--param", &param]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for part in [
        "state x = [q1, q2, q3, q1_dot, q2_dot, q3_dot]",
        "A = df/dx (6 x 6)",
        "B = df/du (6 x 1)",
        "C = dy/dx (6 x 6)",
        "poles:",
        "equilibrium residual",
        "zero by default: --q q1,q2,q3",
    ] {
        assert!(text.contains(part), "missing `{part}` in\n{text}");
    }
}

/// The eight-element mesh: the element holding the particle supplies its own terms. A and B
/// against central differences of the accelerations from `EquationsOfMotion::evaluate`.
#[test]
fn mesh_model_against_differences() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/model/beam_particle_8.flex"
    ))
    .unwrap();
    let eom = EquationsOfMotion::from_source(&text).unwrap();
    let names = eom.coordinate_names();
    let mut env = std::collections::BTreeMap::<String, f64>::new();
    for (k, v) in [
        ("rho_a", 0.5),
        ("ei", 20.0),
        ("l", 1.0),
        ("m", 0.3),
        ("g", 9.81),
    ] {
        env.insert(k.into(), v);
    }
    for (i, c) in names.iter().enumerate() {
        let x = (i as f64 * 0.37).sin();
        let q = match *c {
            "u" => 0.43,
            "theta" => 0.6,
            _ => 1e-3 * x,
        };
        env.insert(c.to_string(), q);
        env.insert(format!("{c}_dot"), 0.2 * (i as f64 * 0.71).cos());
    }
    env.insert("tau".into(), 0.4);
    env.insert("f".into(), -0.2);
    let options = Options {
        freeze: vec![],
        outputs: Some(vec!["tip_deflection".into(), "u".into()]),
        arithmetic: Arithmetic::Exact,
    };
    let ss = linearize(&eom, &|n| env.get(n).copied(), &options).unwrap();
    let n = names.len();
    assert_eq!(ss.a.shape(), (2 * n, 2 * n));
    // f64 evaluation, or exact evaluation of M, K and r (then an f64 solve) for the particle
    // coordinate: the expanded terms of the outer elements cancel to 1e-5 in f64, which
    // differences in `u` would amplify.
    let accelerations = |env: &std::collections::BTreeMap<String, f64>, exact: bool| {
        let (m, k, r) = if exact {
            let num = eom
                .evaluate_exact(&|s| env.get(s).and_then(|x| Rational::from_f64(*x)))
                .unwrap();
            (
                DMatrix::from_fn(n, n, |i, j| num.mass[i][j].to_f64()),
                DMatrix::from_fn(n, n, |i, j| num.stiffness[i][j].to_f64()),
                DVector::from_iterator(n, num.rhs.iter().map(Rational::to_f64)),
            )
        } else {
            let num = eom.evaluate(&|s| env.get(s).copied()).unwrap();
            (
                DMatrix::from_fn(n, n, |i, j| num.mass[i][j]),
                DMatrix::from_fn(n, n, |i, j| num.stiffness[i][j]),
                DVector::from_column_slice(&num.rhs),
            )
        };
        let q = DVector::from_iterator(n, names.iter().map(|c| env[*c]));
        m.cholesky().unwrap().solve(&(r - k * q))
    };
    let columns: Vec<String> = ss.state.iter().chain(&ss.inputs).cloned().collect();
    for (col, symbol) in columns.iter().enumerate() {
        // Velocities and inputs enter r at most quadratically: a wide step is exact there.
        // For the coordinates, central differences at h and h/2 extrapolated (error h^4): a
        // small step would drown in the rounding of the expanded terms.
        let h = match symbol.as_str() {
            "u" | "theta" => 1e-3,
            _ if col < n => 1e-4,
            _ => 0.1,
        };
        let shifted = |s: f64| {
            let mut e = env.clone();
            *e.get_mut(symbol).unwrap() += s;
            accelerations(&e, symbol == "u")
        };
        let central = |h: f64| (shifted(h) - shifted(-h)) / (2.0 * h);
        let diff = (central(h / 2.0) * 4.0 - central(h)) / 3.0;
        let exact = if col < 2 * n {
            ss.a.column(col).rows(n, n).into_owned()
        } else {
            ss.b.column(col - 2 * n).rows(n, n).into_owned()
        };
        let scale = diff.amax().max(1.0);
        assert!(
            (&diff - &exact).amax() <= 1e-5 * scale,
            "column `{symbol}`: |difference| {:e} of {scale:e}",
            (&diff - &exact).amax()
        );
    }
    // Outputs: the tip deflection is the last node's deflection, `u` a coordinate row.
    let tip = names.iter().position(|c| *c == "q15").unwrap();
    let u = names.iter().position(|c| *c == "u").unwrap();
    assert_eq!(ss.c[(0, tip)], 1.0);
    assert_eq!(ss.c[(1, u)], 1.0);
    assert_eq!(ss.c.row(0).sum(), 1.0);
    // Poles come in conjugate pairs.
    let poles = ss.poles();
    for p in &poles {
        assert!(poles
            .iter()
            .any(|q| (q - Complex::new(p.re, -p.im)).norm() <= 1e-6 * p.norm().max(1.0)));
    }
}
