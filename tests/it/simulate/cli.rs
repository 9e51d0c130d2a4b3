//! `flexlink simulate` as a user runs it: files written, summary and JSON, exit codes, and a
//! failed run that still leaves its rows in the CSV.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexlink"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn beam_scenario(extra: &str) -> String {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/model/beam_particle.flex");
    format!(
        r#"model = "{model}"
t_end = 0.1
output_interval = 0.01
stop_when = ["u > l", "u < 0"]
plot = ["q1", "theta", "u", "energy"]
[params]
rho_a = 0.5
ei = 20.0
l = 1.0
m = 0.1
g = 9.81
[initial]
q1 = -0.031
q2 = -0.041
u = 0.3
[initial_velocity]
u = 0.2
[integrator]
method = "rk4"
step = 0.001
{extra}"#
    )
}

#[test]
fn writes_csv_svg_and_a_summary() {
    let dir = scratch("summary");
    let path = dir.join("slew.toml");
    std::fs::write(
        &path,
        beam_scenario(
            "[inputs]\ntau = \"0.5*(0.8 - theta) - 0.4*theta_dot\"\nf = \"-3*(u - 0.6)\"\n",
        ),
    )
    .unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--out"])
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for key in [
        "model        beam_particle",
        "integrator   rk4",
        "t_final      0.1",
        "steps        100 accepted, 0 rejected",
        "balance",
        "wall time",
    ] {
        assert!(stdout.contains(key), "missing `{key}` in\n{stdout}");
    }
    let csv = std::fs::read_to_string(dir.join("out/slew.csv")).unwrap();
    let comment = csv.lines().next().unwrap();
    assert!(
        comment.starts_with("# model beam_particle (")
            && comment.contains(
                "slew.toml; units: t [s], q1 [m], q2 [rad], u [m], theta [rad], q1_dot [m/s]"
            )
            && comment.contains("energy [J]")
            && comment.contains("tau [N m], f [N], tip_deflection [m]"),
        "{comment}"
    );
    let header = csv.lines().nth(1).unwrap();
    assert!(header.starts_with("t,q1,q2,u,theta,q1_dot,q2_dot,u_dot,theta_dot,kinetic,potential,energy,input_work,dissipated,energy_error,tau,f,tip_deflection"), "{header}");
    assert_eq!(csv.lines().count(), 13);
    // The first row: exact zeros print as `0`, never `0e0` or `-0`.
    let first = csv.lines().nth(2).unwrap();
    assert!(first.starts_with("0,") && !first.contains('e'), "{first}");
    let svg = std::fs::read_to_string(dir.join("out/slew.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("polyline") && svg.contains("theta [rad]"));
    let arm = std::fs::read_to_string(dir.join("out/slew-arm.svg")).unwrap();
    assert!(arm.starts_with("<svg") && arm.contains("hub") && arm.contains("t = 0.00 s"));
    assert!(stdout.contains("arm_svg"), "{stdout}");
}

#[test]
fn json_is_one_object_with_the_documented_keys() {
    let dir = scratch("json");
    let path = dir.join("s.toml");
    std::fs::write(&path, beam_scenario("")).unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--json", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "t_final",
        "q",
        "qd",
        "steps",
        "rejected",
        "energy_balance_error",
        "events",
    ] {
        assert!(v.get(key).is_some(), "missing `{key}`: {v}");
    }
    assert_eq!(
        v["q"].as_object().unwrap().keys().collect::<Vec<_>>(),
        ["q1", "q2", "u", "theta"]
    );
    assert!(v["qd"]["u"].is_number());
    assert_eq!(v["steps"], 100);
    // No inputs: the balance is energy conservation, closed to RK4's order (the stiff second
    // beam mode dominates the error): halving the step divides it by more than 2^3.8.
    let e1 = v["energy_balance_error"].as_f64().unwrap();
    std::fs::write(
        &path,
        beam_scenario("").replace("step = 0.001", "step = 0.0005"),
    )
    .unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--json", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let e2 = v["energy_balance_error"].as_f64().unwrap();
    assert!(
        (e1 / e2).log2() > 3.8 && e2.abs() < 1e-5,
        "energy balance {e1:e} -> {e2:e}"
    );
}

#[test]
fn bad_scenarios_exit_2_with_a_located_message() {
    let dir = scratch("bad");
    let path = dir.join("bad.toml");
    std::fs::write(
        &path,
        beam_scenario("[inputs]\ntau = \"0.5*(0.8 - thetaa)\"\n"),
    )
    .unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("bad.toml:22:19") && stderr.contains("unknown name `thetaa`"),
        "{stderr}"
    );

    let out = bin()
        .args(["simulate", "/nonexistent/x.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read `/nonexistent/x.toml`"));

    let out = bin().args(["simulate", "--no-such-flag"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "usage errors exit 2");
}

#[test]
fn a_failed_run_writes_its_rows_and_exits_1() {
    let dir = scratch("failed");
    let path = dir.join("fail.toml");
    // A torque that becomes infinite at t = 0.05.
    std::fs::write(
        &path,
        beam_scenario("[inputs]\ntau = \"1/max(0.05 - t, 0)\"\n"),
    )
    .unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("non-finite input `tau`") && stderr.contains("fail.csv"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(dir.join("fail.csv")).unwrap();
    let rows = csv.lines().filter(|l| !l.starts_with('#')).count() - 1;
    assert!(rows >= 5, "{csv}");
    assert!(
        csv.lines()
            .last()
            .unwrap()
            .starts_with("# error: non-finite input `tau`"),
        "{csv}"
    );
}

#[test]
fn the_particle_leaving_the_beam_ends_the_run() {
    let dir = scratch("event");
    let path = dir.join("ev.toml");
    let s = beam_scenario("[inputs]\nf = \"20\"\n").replace("t_end = 0.1", "t_end = 2.0");
    std::fs::write(&path, s).unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--json", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["events"][0]["condition"], "u > l");
    let t = v["events"][0]["t"].as_f64().unwrap();
    assert!(
        (v["q"]["u"].as_f64().unwrap() - 1.0).abs() < 1e-9
            && t < 2.0
            && t == v["t_final"].as_f64().unwrap()
    );
}

#[test]
fn a_particle_leaving_the_mesh_without_an_event_exits_1_with_the_rows_kept() {
    let dir = scratch("mesh");
    let path = dir.join("mesh.toml");
    // The five-element beam, softened so that a fixed RK4 step resolves it.
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/beam_5_elements.flex"
    );
    std::fs::write(
        &path,
        format!(
            "model = \"{model}\"\nt_end = 1.0\noutput_interval = 0.01\n\
             [params]\nrho_a = 0.5\nei = 2.0\nl = 1.0\nm = 0.1\ng = 9.81\n\
             [initial]\nu = 0.5\n[initial_velocity]\nu = 3.0\n\
             [integrator]\nmethod = \"rk4\"\nstep = 0.0005\n"
        ),
    )
    .unwrap();
    let out = bin()
        .args(["simulate", path.to_str().unwrap(), "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("simulation stopped: t = ")
            && stderr.contains("lies outside the mesh [0, 1] (has the particle left the beam?)")
            && stderr.contains("mesh.csv"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(dir.join("mesh.csv")).unwrap();
    let rows = csv.lines().filter(|l| !l.starts_with('#')).count() - 1;
    // The particle reaches the tip after about 1/6 s: some 17 rows at 0.01 s.
    assert!(rows >= 10, "{csv}");
    let last = csv.lines().last().unwrap();
    assert!(
        last.starts_with("# error: t = ") && last.contains("coordinate `u` = "),
        "{last}"
    );
}

#[test]
fn png_and_animate_write_the_images_beside_the_svg_files() {
    let dir = scratch("pictures");
    let path = dir.join("slew.toml");
    std::fs::write(
        &path,
        beam_scenario("[arm]\ninstants = 3\nexaggeration = 2\n"),
    )
    .unwrap();
    let out = bin()
        .args([
            "simulate",
            path.to_str().unwrap(),
            "--png",
            "--animate",
            "--json",
            "--out",
        ])
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (key, file) in [
        ("svg", "slew.svg"),
        ("arm_svg", "slew-arm.svg"),
        ("png", "slew.png"),
        ("arm_png", "slew-arm.png"),
        ("arm_animated", "slew-arm-animated.svg"),
    ] {
        let written = summary[key]
            .as_str()
            .unwrap_or_else(|| panic!("no `{key}`"));
        assert!(written.ends_with(file), "{key}: {written}");
        let bytes = std::fs::read(dir.join("out").join(file)).unwrap();
        if file.ends_with(".png") {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{file}");
        } else {
            assert!(bytes.starts_with(b"<svg"), "{file}");
        }
    }
    let arm = std::fs::read_to_string(dir.join("out/slew-arm.svg")).unwrap();
    assert!(arm.contains("the arm at 3 instants (deflections exaggerated 2"));
    let animated = std::fs::read_to_string(dir.join("out/slew-arm-animated.svg")).unwrap();
    assert!(animated.contains("<animate") && !animated.contains("<script"));
}
