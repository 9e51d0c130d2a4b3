//! FMUs of the shipped models checked by FMPy (`tests/fmu/check_fmu.py`): every one validates in
//! FMI 2 and FMI 3; Model Exchange (CVode) and Co-Simulation (Dopri5 and RK4 inside the FMU) of
//! the default slew's model, the two-link arm and the eight-element mesh equal `flexlink
//! simulate` of the same constant inputs and start values at the output points, within 1e-6 of
//! each column's largest magnitude; two instances with different parameters run side by side;
//! bad input is an error with a logged message; an export error leaves no file behind.
//!
//! They need `python3` with `fmpy` (`pip install fmpy`) and a C compiler; without them they
//! skip with a message, except under `CI=true`, where a missing tool fails the test.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use flexlink::fmu::{export, ExportOptions, FmiVersion};

/// The workspace root.
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A tool is missing: fail under CI, skip (false) otherwise.
fn missing(what: &str) -> bool {
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{what} is required under CI=true");
    }
    eprintln!("skipping: {what} is not available");
    false
}

/// Whether `python3` imports `fmpy` and the C compiler runs.
fn tools() -> bool {
    let fmpy = Command::new("python3")
        .args(["-c", "import fmpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !fmpy {
        return missing("python3 with fmpy (`pip install fmpy`)");
    }
    let cc = flexlink::fmu::compile::compiler();
    let program = cc.split_whitespace().next().unwrap_or("cc").to_string();
    let compiler = Command::new(&program)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !compiler {
        return missing(&format!("the C compiler `{cc}`"));
    }
    true
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-fmu-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn assignments(text: &str) -> BTreeMap<String, f64> {
    flexlink::assign::parse_assignments(text).expect("test assignments")
}

/// Exports `model/NAME.flex` into `dir`.
fn fmu(dir: &Path, name: &str, version: FmiVersion, params: &str) -> PathBuf {
    let suffix = if version == FmiVersion::Two { 2 } else { 3 };
    let out = dir.join(format!("{name}-fmi{suffix}.fmu"));
    export(&ExportOptions {
        model: root().join("model").join(format!("{name}.flex")),
        out: out.clone(),
        version,
        params: assignments(params),
        source_only: false,
    })
    .unwrap_or_else(|e| panic!("export of `{name}`: {e}"));
    out
}

/// Runs the checker; fails with its output unless it succeeds.
fn check(args: &[&str]) {
    let output = Command::new("python3")
        .arg(root().join("tests/fmu/check_fmu.py"))
        .args(args)
        .output()
        .expect("python3 runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    eprintln!("{text}");
    assert!(output.status.success(), "check_fmu.py {args:?}:\n{text}");
}

#[test]
fn the_fmu_of_every_shipped_model_validates() {
    if !tools() {
        return;
    }
    let dir = scratch("validate");
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(root().join("model")).expect("model/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "flex") {
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            for version in [FmiVersion::Two, FmiVersion::Three] {
                paths.push(fmu(&dir, &name, version, ""));
            }
        }
    }
    assert!(paths.len() >= 10, "{paths:?}");
    let paths: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    let mut args = vec!["validate"];
    args.extend(paths.iter().map(String::as_str));
    check(&args);
}

/// `flexlink simulate` of `model/NAME.flex` with constant inputs; the CSV's path.
fn simulate(
    dir: &Path,
    name: &str,
    params: &str,
    start: &str,
    inputs: &str,
    t_end: f64,
) -> PathBuf {
    let table = |text: &str| -> String {
        assignments(text)
            .iter()
            .map(|(k, v)| format!("{k} = {v:e}\n"))
            .collect()
    };
    let inputs: String = assignments(inputs)
        .iter()
        .map(|(k, v)| format!("{k} = \"{v:e}\"\n"))
        .collect();
    let model = root().join("model").join(format!("{name}.flex"));
    let scenario = format!(
        "model = \"{}\"\nt_end = {t_end:e}\noutput_interval = 0.01\n[params]\n{}[initial]\n{}\
         [inputs]\n{inputs}[integrator]\nmethod = \"dopri5\"\nrtol = 1e-11\natol = 1e-13\n",
        model.display(),
        table(params),
        table(start),
    );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, scenario).expect("scenario");
    let out = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .arg("simulate")
        .arg(&path)
        .arg("--out")
        .arg(dir)
        .arg("--json")
        .output()
        .expect("flexlink runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir.join(format!("{name}.csv"))
}

/// FMI 2 and FMI 3, ME and CS of `name` against `simulate`; Model Exchange reports every
/// `me_interval`.
fn matches_simulate(
    name: &str,
    params: &str,
    start: &str,
    inputs: &str,
    t_end: f64,
    me_interval: f64,
) {
    if !tools() {
        return;
    }
    let dir = scratch(&format!("simulate-{name}"));
    let csv = simulate(&dir, name, params, start, inputs, t_end);
    for version in [FmiVersion::Two, FmiVersion::Three] {
        let path = fmu(&dir, name, version, params);
        check(&[
            "simulate",
            &path.display().to_string(),
            &csv.display().to_string(),
            start,
            inputs,
            &t_end.to_string(),
            "0.01",
            &me_interval.to_string(),
        ]);
    }
}

const BEAM: &str = "rho_a=0.5,ei=20,l=1,m=0.1,g=9.81";

#[test]
fn the_default_slews_model_matches_simulate() {
    // Near the static sag, a constant hub torque a little above what holds the beam level.
    matches_simulate(
        "beam_particle",
        BEAM,
        "q1=-0.031,q2=-0.041,u=0.2",
        "tau=2.7,f=0",
        1.0,
        0.01,
    );
}

#[test]
fn the_two_link_arm_matches_simulate() {
    // Released undeformed from rest, the links ring at their flexible modes: CVode takes steps
    // of a few microseconds at this tolerance, so 0.3 s and reports every millisecond.
    matches_simulate(
        "two_link_flexible",
        "rho_a1=1,ei1=20,l1=0.5,rho_a2=0.5,ei2=5,l2=0.5,j_h=0.05,m_j=0.5,j_j=0.001,m_p=0.2,\
         j_p=0.0005,g=9.81",
        "theta1=-1.2,theta2=0.3",
        "tau1=0.5,tau2=0.1",
        0.3,
        1e-3,
    );
}

#[test]
fn the_eight_element_mesh_matches_simulate() {
    // From the beam's static sag (scenarios/default_8_elements.toml); the stiff element modes
    // keep CVode's steps near 5 us at this tolerance, so 0.1 s and reports every 0.2 ms.
    matches_simulate(
        "beam_particle_8",
        BEAM,
        "q1=-0.000881,q2=-0.013492,q3=-0.003233,q4=-0.023631,q5=-0.006669,q6=-0.030896,\
         q7=-0.010857,q8=-0.035766,q9=-0.015530,q10=-0.038719,q11=-0.020477,q12=-0.040236,\
         q13=-0.025549,q14=-0.040795,q15=-0.030656,q16=-0.040875,u=0.2",
        "tau=2.7,f=0",
        0.1,
        2e-4,
    );
}

#[test]
fn two_instances_with_different_parameters_run_in_one_process() {
    if !tools() {
        return;
    }
    let dir = scratch("instances");
    for version in [FmiVersion::Two, FmiVersion::Three] {
        let path = fmu(&dir, "beam_particle", version, BEAM);
        check(&["instances", &path.display().to_string(), "m", "0.1", "0.3"]);
    }
}

#[test]
fn bad_input_is_an_error_with_a_message() {
    if !tools() {
        return;
    }
    let dir = scratch("bad");
    for version in [FmiVersion::Two, FmiVersion::Three] {
        let path = fmu(&dir, "beam_particle", version, BEAM);
        // Without beam and particle mass, M is zero.
        check(&["bad", &path.display().to_string(), "rho_a=0,m=0"]);
    }
}

#[test]
fn an_export_error_leaves_no_fmu_behind() {
    let dir = scratch("errors");
    let out = dir.join("beam.fmu");
    let run = |args: &[&str], cc: &str| {
        Command::new(env!("CARGO_BIN_EXE_flexlink"))
            .arg("fmu")
            .arg("--model")
            .arg(root().join("model/beam_particle.flex"))
            .arg("--out")
            .arg(&out)
            .args(args)
            .env("CC", cc)
            .output()
            .expect("flexlink runs")
    };
    let unknown = run(&["--param", "rho=1"], "cc");
    assert_eq!(unknown.status.code(), Some(2));
    let message = String::from_utf8_lossy(&unknown.stderr);
    assert!(
        message.contains("`rho` is not a parameter of model `beam_particle`; did you mean"),
        "{message}"
    );
    let no_compiler = run(&[], "/nonexistent/flexlink-cc");
    assert_eq!(no_compiler.status.code(), Some(1));
    let message = String::from_utf8_lossy(&no_compiler.stderr);
    assert!(
        message.contains("no C compiler `/nonexistent/flexlink-cc`"),
        "{message}"
    );
    assert!(!out.exists());
    let leftovers: Vec<_> = std::fs::read_dir(&dir).expect("dir").collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // The sources alone need no compiler.
    let sources = run(&["--source-only"], "/nonexistent/flexlink-cc");
    assert!(
        sources.status.success(),
        "{}",
        String::from_utf8_lossy(&sources.stderr)
    );
    assert!(out.exists());
}
