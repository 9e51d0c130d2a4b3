//! Odd numbers and keys in scenarios and on the command line: NaN, infinities, empty strings,
//! duplicate and unknown keys, and an output grid too fine to hold in memory.

use std::path::Path;
use std::process::Command;

use flexlink::simulate::Scenario;

const BASE: &str = "model = \"m.flex\"\nt_end = 1.0\n[params]\nl = 1.0\n";

fn parse_err(text: &str) -> String {
    match Scenario::parse(text, "s.toml", Path::new(".")) {
        Ok(_) => panic!("must be refused:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn nan_and_infinities_are_refused_where_they_are_written() {
    for (value, shown) in [
        ("nan", "NaN"),
        ("inf", "inf"),
        ("-inf", "-inf"),
        ("+nan", "NaN"),
    ] {
        let e = parse_err(&BASE.replace("t_end = 1.0", &format!("t_end = {value}")));
        assert_eq!(
            e,
            format!("s.toml:2:9 (`t_end`): `t_end` = {shown} must be finite")
        );
        let e = parse_err(&BASE.replace("l = 1.0", &format!("l = {value}")));
        assert_eq!(
            e,
            format!("s.toml:4:5 (`params.l`): `params.l` = {shown} must be finite")
        );
    }
    let e = parse_err(&format!("{BASE}[integrator]\nrtol = nan\n"));
    assert!(e.starts_with("s.toml:6:8 (`integrator.rtol`): "), "{e}");
}

#[test]
fn empty_strings_say_so() {
    let e = parse_err(&BASE.replace("\"m.flex\"", "\"\""));
    assert_eq!(
        e,
        "s.toml:1:9 (`model`): `model` is empty: give the model file's path"
    );
    let e = parse_err(&BASE.replace("t_end = 1.0", "t_end = \"\""));
    assert_eq!(e, "s.toml:2:9 (`t_end`): expected a number, found a string");
}

#[test]
fn duplicate_keys_are_named() {
    let e = parse_err(&format!("{BASE}l = 2.0\n"));
    assert_eq!(
        e,
        "s.toml:5:1 (`l`): duplicate key `l`: each key is given once"
    );
    let e = parse_err(&format!("t_end = 2.0\n{BASE}"));
    assert_eq!(
        e,
        "s.toml:3:1 (`t_end`): duplicate key `t_end`: each key is given once"
    );
}

#[test]
fn unknown_keys_suggest_the_known_one() {
    let e = parse_err(&BASE.replace("t_end", "t_edn"));
    assert!(
        e.starts_with(
            "s.toml:2:1 (`t_edn`): unknown key `t_edn`; did you mean `t_end`? known: model"
        ),
        "{e}"
    );
    let e = parse_err(&BASE.replace("[params]", "[param]"));
    assert!(
        e.contains("unknown key `param`; did you mean `params`?"),
        "{e}"
    );
    let e = parse_err(&format!("{BASE}[integrator]\nrtoll = 1e-6\n"));
    assert!(
        e.contains("unknown integrator setting `rtoll`; did you mean `rtol`?"),
        "{e}"
    );
    let e = parse_err(&format!("{BASE}[integrator]\nzzz = 1\n"));
    assert!(
        e.contains("unknown integrator setting `zzz`; known: method"),
        "{e}"
    );
}

#[test]
fn an_integrator_choice_outside_its_set_lists_the_set_where_it_is_written() {
    for (key, given, known) in [
        ("method", "euler", "`rk4`, `dopri5`, `hht`, `radau`"),
        ("linear_solve", "sparse", "`structured`, `dense`"),
        ("velocity_error", "none", "`full`, `per-step`"),
        ("jacobian", "fd", "`exact`, `finite-differences`"),
    ] {
        let e = parse_err(&format!("{BASE}[integrator]\n{key} = \"{given}\"\n"));
        let column = key.len() + 4;
        assert_eq!(
            e,
            format!(
                "s.toml:6:{column} (`integrator.{key}`): unknown {key} `{given}`; known: {known}"
            )
        );
    }
    let e = parse_err(&format!("{BASE}[integrator]\njacobian = 1\n"));
    assert!(e.contains("expected a string, found a integer"), "{e}");
}

#[test]
fn an_integrator_choice_accepts_its_aliases() {
    for (text, method) in [("hht-alpha", "hht"), ("radau5", "radau"), ("rk4", "rk4")] {
        let s = Scenario::parse(
            &format!("{BASE}[integrator]\nmethod = \"{text}\"\n"),
            "s.toml",
            Path::new("."),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.integrator.method.name(), method);
    }
}

#[test]
fn a_huge_run_on_a_tiny_interval_is_refused_before_it_starts() {
    let text = BASE.replace("t_end = 1.0", "t_end = 1e300\noutput_interval = 1e-300");
    let e = parse_err(&text);
    assert_eq!(e, "s.toml:3:19 (`output_interval`): `t_end` = 1e300 over `output_interval` = 1e-300 is inf rows, above the limit of 1e6: raise `output_interval` or shorten `t_end`");
    let e = parse_err(&BASE.replace("t_end = 1.0", "output_interval = 1e-3\nt_end = 1e10"));
    assert_eq!(e, "s.toml:2:19 (`output_interval`): `t_end` = 1e10 over `output_interval` = 1e-3 is 1.000e13 rows, above the limit of 1e6: raise `output_interval` or shorten `t_end`");
    let ok = BASE.replace("t_end = 1.0", "t_end = 1.0\noutput_interval = 1e-6");
    assert!(Scenario::parse(&ok, "s.toml", Path::new(".")).is_ok());
    let e = parse_err(&BASE.replace("t_end = 1.0", "t_end = 1.0\noutput_interval = 1e-7"));
    assert!(e.contains("is 1.000e7 rows, above the limit of 1e6"), "{e}");
}

fn flexlink(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn scratch_model(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("flexlink-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn value_lists_refuse_nan_infinity_and_empty_names() {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/model/flexible_link.flex");
    for (param, message) in [
        (
            "i_h=nan",
            "error: --param: value of `i_h` must be finite, found `nan`",
        ),
        (
            "i_h=inf",
            "error: --param: value of `i_h` must be finite, found `inf`",
        ),
        ("i_h=", "error: --param: value of `i_h` is not a number: ``"),
        ("=1", "error: --param: `=1` has no name before `=`"),
        ("i_h=1,i_h=2", "error: --param: `i_h` is given twice"),
        (
            "i_hh=1",
            "error: --param: unknown name `i_hh`; did you mean `i_h`? expected: `i_h`",
        ),
    ] {
        let (ok, stderr) = flexlink(&["eval", model, "--param", param]);
        assert!(!ok);
        assert!(stderr.starts_with(message), "{param}: {stderr}");
    }
}

#[test]
fn a_parameter_that_zeroes_a_denominator_is_named() {
    let model = scratch_model(
        "l0.flex",
        "model a; param l; coord q; kinetic = 1/2*q_dot^2; potential = q^2/l;\n",
    );
    let (ok, stderr) = flexlink(&[
        "eval", &model, "--param", "l=0", "--q", "q=1", "--qd", "q=0",
    ]);
    assert!(!ok);
    assert_eq!(
        stderr.trim_end(),
        "error: `l` = 0 makes a denominator zero (in the term `2*l^-1`)"
    );
}

#[test]
fn a_coordinate_without_inertia_warns_on_derive_and_stops_simulate() {
    let text = "model z; coord q; coord z; kinetic = 1/2*q_dot^2; potential = q^2 + z^2;\n";
    let model = scratch_model("z.flex", text);
    let (ok, stderr) = flexlink(&["derive", &model]);
    assert!(ok, "{stderr}");
    assert!(
        stderr.contains("z.flex:1:25: warning: coordinate `z` has no inertia"),
        "{stderr}"
    );
    let scenario = scratch_model("z.toml", "model = \"z.flex\"\nt_end = 1.0\n");
    let (ok, stderr) = flexlink(&["simulate", &scenario, "--out", &(scenario.clone() + ".out")]);
    assert!(!ok);
    assert!(stderr.contains("z.flex:1:25: error: coordinate `z` has no inertia: its row of the mass matrix is zero for every state"), "{stderr}");
}
