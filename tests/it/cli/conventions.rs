//! One convention across commands, command by command.

use serde_json::{json, Value};

use super::{failing, flexlink, json, scratch, text};

const BEAM: &str = "model/beam_particle.flex";
const PARAMS: &str = "rho_a=1,ei=1,l=1,m=0.1,g=9.81";

/// The arguments after the model that pick a channel for `bode`.
const CHANNEL: [&str; 8] = [
    "--from-input",
    "tau",
    "--to-output",
    "tip_deflection",
    "--from",
    "1",
    "--to",
    "10",
];

/// `args` for `command` on the beam with `state` (flags after the model), plus what the
/// command needs besides.
fn command<'a>(command: &'a str, state: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![command, BEAM];
    args.extend(state);
    match command {
        "bode" => args.extend(CHANNEL.iter().copied().chain(["--freeze", "u"])),
        "eigen" | "linearize" => args.extend(["--freeze", "u"]),
        _ => {}
    }
    args
}

const ANALYSES: [&str; 4] = ["eval", "eigen", "linearize", "bode"];

#[test]
fn names_not_given_are_zero_and_listed_by_every_command() {
    for name in ANALYSES {
        let mut args = command(name, &["--param", PARAMS, "--q", "u=0.5,q1=0.01"]);
        args.push("--json");
        let v = json(&args);
        assert_eq!(
            v["defaulted"],
            json!({"q": ["q2", "theta"], "qd": ["q1", "q2", "u", "theta"], "input": ["tau", "f"]}),
            "{name}"
        );
        // The same result as with every zero spelled out.
        let mut full = command(
            name,
            &[
                "--param",
                PARAMS,
                "--q",
                "u=0.5,q1=0.01,q2=0,theta=0",
                "--qd",
                "q1=0,q2=0,u=0,theta=0",
                "--input",
                "tau=0,f=0",
            ],
        );
        full.push("--json");
        let mut w = json(&full);
        assert_eq!(
            w["defaulted"],
            json!({"q": [], "qd": [], "input": []}),
            "{name}"
        );
        w["defaulted"] = v["defaulted"].clone();
        assert_eq!(v, w, "{name}: defaults are zeros");
    }
    // Without --json, the commands that print text say which names are zero.
    for name in ["eigen", "linearize", "bode"] {
        let out = text(&command(name, &["--param", PARAMS, "--q", "u=0.5,q1=0.01"]));
        assert!(
            out.contains("zero by default: --q q2,theta; --qd q1,q2,u,theta; --input tau,f"),
            "{name}: {out}"
        );
    }
}

#[test]
fn every_unknown_or_missing_name_is_reported_at_once() {
    for name in ANALYSES {
        let args = command(
            name,
            &[
                "--param",
                "rho_a=1,ei=1",
                "--q",
                "u=0.5,phi=1",
                "--qd",
                "thetaa=1",
                "--input",
                "torque=1",
            ],
        );
        let (code, stderr) = failing(&args);
        assert_eq!(code, Some(2), "{name}: {stderr}");
        for expected in [
            "error: --q: unknown name `phi`; expected: `q1`, `q2`, `u`, `theta`",
            "error: --qd: unknown name `thetaa`; did you mean `theta`?",
            "error: --input: unknown name `torque`",
            "error: --param: missing `l`, `m`, `g`",
            "error: found 4 problems in the flags",
        ] {
            assert!(
                stderr.contains(expected),
                "{name}: `{expected}` in {stderr}"
            );
        }
    }
}

fn is_complex(v: &Value) -> bool {
    let Some(o) = v.as_object() else { return false };
    o.len() == 2 && o["re"].is_f64() && o["im"].is_f64()
}

#[test]
fn complex_numbers_are_re_im_objects_in_every_command() {
    let lin = json(&[
        "linearize",
        BEAM,
        "--param",
        PARAMS,
        "--q",
        "u=0.5",
        "--freeze",
        "u",
        "--json",
    ]);
    let poles = lin["poles"].as_array().expect("poles");
    assert_eq!(poles.len(), 6);
    assert!(poles.iter().all(is_complex), "{poles:?}");
    let mut args = command("bode", &["--param", PARAMS, "--q", "u=0.5"]);
    args.push("--json");
    let bode = json(&args);
    for key in ["zeros", "poles"] {
        let list = bode[key].as_array().expect(key);
        assert!(!list.is_empty() && list.iter().all(is_complex), "{key}");
    }
    let ss = json(&[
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
    assert!(ss["poles"]
        .as_array()
        .expect("poles")
        .iter()
        .all(is_complex));
    assert!(ss["zeros"]["y"]
        .as_array()
        .expect("zeros")
        .iter()
        .all(is_complex));
}

/// The keys of a JSON object in the order printed.
fn keys(v: &Value) -> Vec<String> {
    v.as_object().expect("object").keys().cloned().collect()
}

#[test]
fn vectors_are_in_model_order() {
    // The beam's coordinates are q1, q2, u, theta: not alphabetical.
    let eval = json(&["eval", BEAM, "--param", PARAMS, "--q", "u=0.5"]);
    assert_eq!(eval["coordinates"], json!(["q1", "q2", "u", "theta"]));
    let dir = scratch("order");
    let out = dir.to_str().expect("utf-8 path");
    let sim = json(&["simulate", "--out", out, "--json"]);
    assert_eq!(keys(&sim["q"]), ["q1", "q2", "u", "theta"]);
    assert_eq!(keys(&sim["qd"]), ["q1", "q2", "u", "theta"]);
    let mut args = command("eigen", &["--param", PARAMS, "--q", "u=0.5"]);
    args.push("--json");
    let eigen = json(&args);
    assert_eq!(eigen["free"], json!(["q1", "q2", "theta"]));
    assert_eq!(keys(&eigen["modes"][0]["shape"]), ["q1", "q2", "theta"]);
}

/// A pendulum whose potential is highest at `theta = 0`: unstable there, stable at `pi`.
const PENDULUM: &str = "model pendulum;\nparam m: \"kg\";\nparam l: \"m\";\nparam g: \"m/s^2\";\n\
coord theta: \"rad\";\ninput tau: \"N m\" -> theta;\n\
kinetic = 1/2*m*l^2*theta_dot^2;\npotential = m*g*l*cos(theta);\n";

fn pendulum() -> String {
    let dir = scratch("pendulum");
    let path = dir.join("pendulum.flex");
    std::fs::write(&path, PENDULUM).expect("model written");
    path.to_str().expect("utf-8 path").to_string()
}

#[test]
fn an_unstable_mode_is_a_growth_rate_not_a_negative_frequency() {
    let model = pendulum();
    let growth = (9.81f64).sqrt();
    let out = text(&["eigen", &model, "--param", "m=1,l=1,g=9.81"]);
    assert!(
        out.contains(&format!("grows {growth:.6}/s")) && out.contains("unstable"),
        "{out}"
    );
    assert!(!out.contains("-3.13"), "no negative frequency: {out}");
    let v = json(&["eigen", &model, "--param", "m=1,l=1,g=9.81", "--json"]);
    let mode = &v["modes"][0];
    assert_eq!(mode["stable"], false);
    assert_eq!(mode["omega"], Value::Null);
    assert_eq!(mode["frequency_hz"], Value::Null);
    let rate = mode["growth_rate"].as_f64().expect("growth rate");
    assert!((rate - growth).abs() < 1e-12 * growth, "{rate}");
    // Hanging down, the same pendulum oscillates at sqrt(g / l).
    let pi = std::f64::consts::PI.to_string();
    let q = format!("theta={pi}");
    let v = json(&[
        "eigen",
        &model,
        "--param",
        "m=1,l=1,g=9.81",
        "--q",
        &q,
        "--json",
    ]);
    let mode = &v["modes"][0];
    assert_eq!(mode["stable"], true);
    assert_eq!(mode["growth_rate"], Value::Null);
    assert!((mode["omega"].as_f64().expect("omega") - growth).abs() < 1e-12 * growth);
}

#[test]
fn an_equilibrium_is_judged_against_the_forces() {
    let model = pendulum();
    let at = |theta: f64| {
        let q = format!("theta={theta}");
        text(&["linearize", &model, "--param", "m=1,l=1,g=9.81", "--q", &q])
    };
    // sin(pi) rounds to 1.2e-16: a residual of about 1.2e-15, an equilibrium all the same.
    let hanging = at(std::f64::consts::PI);
    assert!(
        hanging.contains("(an equilibrium)") && !hanging.contains("= 0.000e0"),
        "{hanging}"
    );
    let off = at(std::f64::consts::PI + 1e-6);
    assert!(!off.contains("(an equilibrium)"), "{off}");
    let v = json(&[
        "linearize",
        &model,
        "--param",
        "m=1,l=1,g=9.81",
        "--q",
        &format!("theta={}", std::f64::consts::PI),
        "--json",
    ]);
    let residual = v["equilibrium_residual"].as_f64().expect("residual");
    let tolerance = v["equilibrium_tolerance"].as_f64().expect("tolerance");
    assert!(
        residual > 0.0 && residual <= tolerance,
        "{residual} {tolerance}"
    );
    assert_eq!(v["equilibrium"], true);
}

/// A scenario of the beam with `extra` appended.
fn scenario(dir: &std::path::Path, name: &str, body: &str) -> String {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, body).expect("scenario written");
    path.to_str().expect("utf-8 path").to_string()
}

#[test]
fn a_missing_scenario_key_is_reported_as_missing_in_the_file() {
    let dir = scratch("missing");
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/model/beam_particle.flex");
    let path = scenario(
        &dir,
        "no_end",
        &format!("model = \"{model}\"\n[params]\nrho_a = 1\nei = 1\nl = 1\nm = 0\ng = 0\n"),
    );
    let out = dir.to_str().expect("utf-8 path");
    let (code, stderr) = failing(&["simulate", &path, "--out", out]);
    assert_eq!(code, Some(2), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        format!("error: {path} (`t_end`): missing `t_end` (the end time, positive)")
    );
    let path = scenario(&dir, "empty", "# nothing yet\n");
    let (code, stderr) = failing(&["simulate", &path, "--out", out]);
    assert_eq!(code, Some(2), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        format!(
            "error: {path} (`model, t_end`): missing `model = \"path/to/model.flex\"` and \
             `t_end` (the end time, positive)"
        )
    );
    // A missing [params] is the file's too.
    let path = scenario(
        &dir,
        "no_params",
        &format!("model = \"{model}\"\nt_end = 1\n"),
    );
    let (code, stderr) = failing(&["simulate", &path, "--out", out]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.starts_with(&format!("error: {path} (`params`): missing parameter(s)")),
        "{stderr}"
    );
}

#[test]
fn exit_codes_are_0_done_1_failed_2_bad_input_for_every_command() {
    let dir = scratch("exit");
    let out = dir.to_str().expect("utf-8 path");
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/model/beam_particle.flex");
    let broken = dir.join("broken.flex");
    std::fs::write(
        &broken,
        "model broken;\ncoord theta;\nkinetic = 1/2*thta_dot^2;\n",
    )
    .expect("model written");
    let broken = broken.to_str().expect("utf-8 path");
    let diverging = scenario(
        &dir,
        "diverging",
        &format!(
            "model = \"{model}\"\nt_end = 0.1\noutput_interval = 0.01\n[params]\nrho_a = 0.5\n\
             ei = 20.0\nl = 1.0\nm = 0.1\ng = 9.81\n[initial]\nu = 0.3\n\
             [inputs]\ntau = \"1/max(0.05 - t, 0)\"\n[integrator]\nmethod = \"rk4\"\nstep = 0.001\n"
        ),
    );
    let bad_scenario = scenario(&dir, "bad", "t_end = -1\n");
    let fmu = dir.join("x.fmu");
    let fmu = fmu.to_str().expect("utf-8 path");
    let singular = "rho_a=0,ei=1,l=1,m=0,g=0";
    let link = ["--length", "1", "--ei", "2.1", "--rho-a", "0.27"];
    let cases: Vec<(i32, Vec<&str>)> = vec![
        // eval
        (0, vec!["eval", BEAM, "--param", PARAMS, "--q", "u=0.5"]),
        (1, vec!["eval", BEAM, "--param", singular]),
        (2, vec!["eval", BEAM, "--param", "rho_a=1"]),
        (2, vec!["eval", broken]),
        (2, vec!["eval", "model/none.flex"]),
        // eigen
        (0, command("eigen", &["--param", PARAMS, "--q", "u=0.5"])),
        (1, vec!["eigen", BEAM, "--param", singular]),
        (2, command("eigen", &["--param", PARAMS, "--q", "phi=1"])),
        (2, vec!["eigen", BEAM, "--param", PARAMS, "--freeze", "phi"]),
        (2, vec!["eigen", broken]),
        // linearize
        (
            0,
            command("linearize", &["--param", PARAMS, "--q", "u=0.5"]),
        ),
        (1, vec!["linearize", BEAM, "--param", singular]),
        (
            2,
            vec!["linearize", BEAM, "--param", PARAMS, "--outputs", "x"],
        ),
        (2, vec!["linearize", broken]),
        // bode
        (0, command("bode", &["--param", PARAMS, "--q", "u=0.5"])),
        (1, command("bode", &["--param", singular])),
        (2, command("bode", &["--param", PARAMS, "--qd", "x=1"])),
        // simulate
        (0, vec!["simulate", "--out", out]),
        (1, vec!["simulate", &diverging, "--out", out]),
        (2, vec!["simulate", &bad_scenario, "--out", out]),
        (2, vec!["simulate", "/nonexistent/x.toml", "--out", out]),
        (2, vec!["simulate", "--no-such-flag"]),
        // derive, generate, fmu, expand
        (0, vec!["derive", BEAM]),
        (2, vec!["derive", broken]),
        (2, vec!["generate", "--model", broken, "--out", fmu]),
        (2, vec!["fmu", BEAM, "--out", fmu, "--param", "x=1"]),
        (2, vec!["fmu", broken, "--out", fmu]),
        (0, vec!["expand", "x*(y+1) - x*y"]),
        (2, vec!["expand", "x/(1 + x)"]),
        // the single flexible link
        (0, [&["modes"][..], &link, &["--count", "1"]].concat()),
        (
            2,
            vec!["modes", "--length", "-1", "--ei", "2.1", "--rho-a", "0.27"],
        ),
        (
            0,
            [
                &["statespace"][..],
                &link,
                &[
                    "--hub-inertia",
                    "0.02",
                    "--modes",
                    "1",
                    "--gauge",
                    "0.1",
                    "--c",
                    "0.001",
                ],
            ]
            .concat(),
        ),
        (
            2,
            [
                &["statespace"][..],
                &link,
                &[
                    "--hub-inertia",
                    "0.02",
                    "--modes",
                    "1",
                    "--gauge",
                    "2",
                    "--c",
                    "0.001",
                ],
            ]
            .concat(),
        ),
        (
            0,
            vec![
                "estimate",
                "--length",
                "1",
                "--modes",
                "1",
                "--gauges",
                "0.3",
                "--strains",
                "3e-5",
                "--c",
                "0.0015",
            ],
        ),
        (
            2,
            vec![
                "estimate",
                "--length",
                "1",
                "--modes",
                "3",
                "--gauges",
                "0.05,0.3",
                "--strains",
                "8.1e-5,2.4e-5",
                "--c",
                "0.0015",
            ],
        ),
    ];
    for (code, args) in &cases {
        let run = flexlink(args);
        assert_eq!(
            run.status.code(),
            Some(*code),
            "{args:?}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    // A failed simulation keeps its rows.
    let csv = std::fs::read_to_string(dir.join("diverging.csv")).expect("rows kept");
    assert!(csv.lines().count() > 2, "{csv}");
}

#[test]
fn unknown_frozen_coordinates_and_outputs_are_reported_with_the_rest() {
    let (code, stderr) = failing(&[
        "linearize",
        BEAM,
        "--param",
        PARAMS,
        "--q",
        "phi=1",
        "--freeze",
        "uu,theta",
        "--outputs",
        "tip_deflectio",
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    for expected in [
        "error: --q: unknown name `phi`",
        "error: --freeze: unknown name `uu`; did you mean `u`?",
        "error: --outputs: unknown name `tip_deflectio`; did you mean `tip_deflection`?",
        "error: found 3 problems in the flags",
    ] {
        assert!(stderr.contains(expected), "`{expected}` in {stderr}");
    }
    let (code, stderr) = failing(&["eigen", BEAM, "--param", PARAMS, "--freeze", "thet"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("--freeze: unknown name `thet`; did you mean `theta`?"),
        "{stderr}"
    );
}
