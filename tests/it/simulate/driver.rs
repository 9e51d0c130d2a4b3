//! The simulation driver on hand-written models: scenarios, input expressions, events, the
//! energy balance, dense-output sampling, and every bad input ending in a located error (or,
//! during a run, in an error with the rows so far kept).

use super::models;

use std::path::{Path, PathBuf};

use flexlink::codegen::language::Ast;
use flexlink::simulate::{
    self, compile, AnyModel, LoadError, LoadedModel, Report, Scenario, SimulateError,
};
use models::{BeadBar, Blowup, Pendulum};
use nalgebra::Vector2;

/// A scratch directory holding a scenario and a placeholder model file.
fn setup(name: &str, scenario: &str) -> (PathBuf, Scenario) {
    let dir = std::env::temp_dir().join(format!("flexlink-sim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.flex"), "hand-written in the test").unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario).unwrap();
    let s = simulate::read_scenario(Some(&path)).unwrap();
    (dir, s)
}

fn loader(which: &'static str) -> impl Fn(&Path, &str) -> Result<LoadedModel, LoadError> {
    move |_: &Path, _: &str| {
        let model = match which {
            "bead" => AnyModel::new(BeadBar::new(0.05, 0.2)),
            "free_bead" => AnyModel::new(BeadBar::new(0.0, 0.7)),
            "massless" => AnyModel::new(BeadBar::new(0.0, 0.0)),
            "pendulum" => AnyModel::new(Pendulum::new(1.0, 1.0, 9.81)),
            "blowup" => AnyModel::new(Blowup::new()),
            _ => return Err(LoadError::Custom(format!("no model `{which}`").into())),
        };
        Ok(LoadedModel {
            evaluator: "hand-written".into(),
            model,
            kind: flexlink::Evaluator::Interpreter,
            fallback: None,
        })
    }
}

fn run(which: &'static str, name: &str, scenario: &str) -> Report {
    let (_, s) = setup(name, scenario);
    simulate::run(&s, &loader(which), &mut |_| {}).unwrap()
}

fn run_err(which: &'static str, name: &str, scenario: &str) -> String {
    let dir = std::env::temp_dir().join(format!("flexlink-sim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.flex"), "hand-written in the test").unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario).unwrap();
    let result = simulate::read_scenario(Some(&path))
        .and_then(|s| simulate::run(&s, &loader(which), &mut |_| {}));
    match result {
        Err(e) => e.to_string(),
        Ok(r) => panic!("expected an error, got a run to t = {}", r.t_final),
    }
}

fn column(r: &Report, name: &str) -> Vec<f64> {
    let i = r
        .columns
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column `{name}`"));
    r.rows.iter().map(|row| row[i]).collect()
}

const FREE_BEAD: &str = r#"
model = "model.flex"
t_end = 2.0
output_interval = 0.01
[params]
i = 0.0
m = 0.7
[initial]
u = 0.5
theta = 0.2
[initial_velocity]
u = 0.3
theta = 1.5
[integrator]
method = "dopri5"
rtol = 1e-11
atol = 1e-13
"#;

/// Straight-line motion of the bead when nothing acts on it (see tests/integrators.rs).
fn free_bead_exact(t: f64) -> (f64, f64) {
    let (u0, ud0, th0, thd0): (f64, f64, f64, f64) = (0.5, 0.3, 0.2, 1.5);
    let p0 = Vector2::new(u0 * th0.cos(), u0 * th0.sin());
    let v0 = Vector2::new(
        ud0 * th0.cos() - u0 * thd0 * th0.sin(),
        ud0 * th0.sin() + u0 * thd0 * th0.cos(),
    );
    let p = p0 + v0 * t;
    (p.norm(), p.y.atan2(p.x))
}

#[test]
fn samples_come_from_dense_output_at_the_interval() {
    let r = run("free_bead", "dense", FREE_BEAD);
    assert!(r.error.is_none() && r.events.is_empty());
    assert_eq!(r.rows.len(), 201);
    let (t, u, th) = (column(&r, "t"), column(&r, "u"), column(&r, "theta"));
    let mut worst: f64 = 0.0;
    for k in 0..t.len() {
        assert!(
            (t[k] - k as f64 * 0.01).abs() < 1e-12,
            "row {k} at t = {}",
            t[k]
        );
        let (ue, the) = free_bead_exact(t[k]);
        worst = worst.max((u[k] - ue).abs()).max((th[k] - the).abs());
    }
    // Far fewer steps than rows: the rows are interpolated, not stepped to.
    assert!(
        (r.stats.accepted as usize) < r.rows.len(),
        "{} steps",
        r.stats.accepted
    );
    assert!(worst < 1e-8, "worst error {worst}");
    let rel = r.energy_balance_error.abs() / r.energy_initial;
    assert!(rel < 1e-10, "energy balance {rel:e}");
    // The model's outputs and recorded columns are there too.
    let x = column(&r, "x_bead");
    assert!((x[100] - u[100] * th[100].cos()).abs() < 1e-14);
}

#[test]
fn stop_when_locates_the_particle_leaving_the_beam() {
    let scenario = format!("{FREE_BEAD}\n") + "";
    let scenario = scenario.replace(
        "output_interval = 0.01",
        "output_interval = 0.01\nstop_when = [\"u > 1.2\", \"t > 100\"]",
    );
    let r = run("free_bead", "event", &scenario);
    assert_eq!(r.events.len(), 1);
    assert_eq!(r.events[0].condition, "u > 1.2");
    // Analytic crossing time of |p0 + v0 t| = 1.2, by bisection on the exact solution.
    let (mut lo, mut hi) = (0.0, 2.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if free_bead_exact(mid).0 > 1.2 {
            hi = mid
        } else {
            lo = mid
        }
    }
    assert!(
        (r.events[0].t - hi).abs() < 1e-8,
        "event at {} vs {hi}",
        r.events[0].t
    );
    assert!((r.t_final - r.events[0].t).abs() < 1e-15);
    assert!((r.q[0] - 1.2).abs() < 1e-8);
    let t = column(&r, "t");
    assert_eq!(*t.last().unwrap(), r.events[0].t);
    assert!(t.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn driven_run_closes_the_energy_balance() {
    let scenario = r#"
model = "model.flex"
t_end = 3.0
output_interval = 0.002
plot = ["u", "theta", "energy_error"]
[params]
i = 0.05
m = 0.2
[initial]
u = 0.3
[inputs]
tau = "0.2*sin(3*t)"
f = "-50*(u - 0.6) - 0.5*u_dot"
[record]
power = "tau*theta_dot + f*u_dot"
[integrator]
method = "dopri5"
rtol = 1e-12
atol = 1e-14
"#;
    let r = run("bead", "driven", scenario);
    assert!(r.error.is_none());
    assert!(
        r.input_work.abs() > 1e-3,
        "inputs should do work: {}",
        r.input_work
    );
    let rel = r.energy_balance_error.abs() / r.input_work.abs();
    assert!(
        rel < 1e-9,
        "balance {:e} of work {:e}",
        r.energy_balance_error,
        r.input_work
    );
    // Independent quadrature of the recorded power column (composite Simpson over the rows)
    // agrees; the spring exchanges about 2 J back and forth, so this is a sharp check.
    let (p, w) = (column(&r, "power"), column(&r, "input_work"));
    assert_eq!(p.len() % 2, 1);
    let h = 0.002;
    let simpson: f64 = p
        .windows(3)
        .step_by(2)
        .map(|p| h / 3.0 * (p[0] + 4.0 * p[1] + p[2]))
        .sum();
    let last = *w.last().unwrap();
    assert!((simpson - last).abs() < 1e-7, "{simpson} vs {last}");
    // The input column holds the law's values.
    let (tau, time) = (column(&r, "tau"), column(&r, "t"));
    assert!((tau[40] - 0.2 * (3.0 * time[40]).sin()).abs() < 1e-15);
    // The fixed-step methods close the balance to their order: halving the step divides the
    // error by about 16 (RK4) and 4 (HHT-alpha, second order).
    let balance = |method: &str, h: f64| {
        let s = scenario.replace("\"dopri5\"", &format!("\"{method}\"\nstep = {h}"));
        // A fixed step: HHT-alpha's `rtol` would turn on its error control.
        let s = s
            .replace("\nrtol", "\nnewton_rtol")
            .replace("\natol", "\nnewton_atol");
        let r = run("bead", &format!("driven-{method}-{h}"), &s);
        assert!(r.error.is_none(), "{:?}", r.error);
        r.energy_balance_error.abs()
    };
    let (a, b) = (balance("rk4", 4e-3), balance("rk4", 2e-3));
    assert!(
        (a / b).log2() > 3.5 && b < 1e-6,
        "rk4 balance {a:e} -> {b:e}"
    );
    let (a, b) = (balance("hht", 2e-3), balance("hht", 1e-3));
    assert!(
        ((a / b).log2() - 2.0).abs() < 0.3,
        "hht balance {a:e} -> {b:e}"
    );
}

#[test]
fn compiled_expressions_agree_with_the_syntax_tree_evaluator() {
    let names = ["t", "u", "theta", "u_dot", "l"];
    let values = [0.7, -1.3, 2.1, 0.4, 1.9];
    let slot = |n: &str| names.iter().position(|x| *x == n);
    for text in [
        "-50*(u - 0.6) - 0.5*u_dot",
        "0.2*sin(3*t) + cos(theta)^2 - tan(u)/exp(t)",
        "sqrt(abs(u))*ln(l) + min(u, theta) - max(t, 2) + sign(u) + sign(0*u)",
        "u^-2 + 2^3^2/l + (theta - t)^0.5 + u^u_dot",
        "-(-u)^3 + 1/2*t",
    ] {
        let ast = Ast::parse_str(text).unwrap();
        let f = compile(&ast, &slot).unwrap();
        let expected = ast.eval_f64(&|n| slot(n).map(|i| values[i])).unwrap();
        let got = f(&values);
        assert!(
            got == expected || (got.is_nan() && expected.is_nan()),
            "{text}: {got} vs {expected}"
        );
    }
}

#[test]
fn scenario_errors_name_the_location() {
    let base = r#"model = "model.flex"
t_end = 1.0
[params]
i = 0.05
m = 0.2
[inputs]
tau = "0.1*t"
"#;
    let e = run_err("bead", "e-input", &base.replace("tau = ", "tauu = "));
    assert!(
        e.contains("scenario.toml:7:")
            && e.contains("unknown input `tauu`")
            && e.contains("`tau`, `f`"),
        "{e}"
    );
    let e = run_err("bead", "e-name", &base.replace("0.1*t", "0.1*thetta"));
    assert!(
        e.contains("scenario.toml:7:12")
            && e.contains("unknown name `thetta` in [inputs] `tau`; did you mean `theta`? known: ")
            && e.contains("`theta`"),
        "{e}"
    );
    let e = run_err(
        "bead",
        "e-lookalike",
        &base.replace("0.1*t", "0.1*thet\u{430}"),
    );
    assert!(
        e.contains("scenario.toml:7:12")
            && e.contains(
                "unknown name `thet\u{430}` in [inputs] `tau`; `\u{430}` (U+0430 CYRILLIC SMALL \
                 LETTER A) looks like `a`; did you mean `theta`? known: "
            ),
        "{e}"
    );
    let e = run_err("bead", "e-syntax", &base.replace("0.1*t", "0.1*(t + "));
    assert!(
        e.contains("scenario.toml:7:") && e.contains("malformed expression"),
        "{e}"
    );
    let e = run_err("bead", "e-func", &base.replace("0.1*t", "0.1*sinh(t)"));
    assert!(
        e.contains("scenario.toml:7:12") && e.contains("unknown function `sinh`"),
        "{e}"
    );
    let e = run_err(
        "bead",
        "e-param",
        &base.replace("m = 0.2", "m = 0.2\nmass = 1"),
    );
    assert!(
        e.contains("scenario.toml:6:8") && e.contains("unknown parameter `mass`"),
        "{e}"
    );
    let e = run_err("bead", "e-missing", &base.replace("m = 0.2\n", ""));
    assert!(
        e.contains("scenario.toml:3:") && e.contains("missing parameter(s) `m`"),
        "{e}"
    );
    let e = run_err("bead", "e-tend", &base.replace("t_end = 1.0", "t_end = -1"));
    assert!(
        e.contains("scenario.toml:2:9") && e.contains("`t_end` = -1 must be positive"),
        "{e}"
    );
    let e = run_err("bead", "e-tend0", &base.replace("t_end = 1.0", "t_end = 0"));
    assert!(e.contains("must be positive"), "{e}");
    let e = run_err("bead", "e-key", &format!("t_stop = 3\n{base}"));
    assert!(e.contains("unknown key `t_stop`"), "{e}");
    let e = run_err(
        "bead",
        "e-method",
        &format!("{base}[integrator]\nmethod = \"euler\"\n"),
    );
    assert!(e.contains("unknown method `euler`"), "{e}");
    let e = run_err("bead", "e-coord", &format!("{base}[initial]\nphi = 1\n"));
    assert!(e.contains("unknown coordinate `phi` in [initial]"), "{e}");
    let e = run_err("bead", "e-toml", "model = \"model.flex\"\nt_end = = 1\n");
    assert!(
        e.contains("scenario.toml:2:") && e.contains("invalid TOML"),
        "{e}"
    );
    let e = run_err("bead", "e-stop", &format!("stop_when = [\"u >\"]\n{base}"));
    assert!(e.contains("malformed expression `u >`"), "{e}");
    let e = run_err("bead", "e-plot", &format!("plot = [\"x\"]\n{base}"));
    assert!(e.contains("unknown column `x` in `plot`"), "{e}");
    let e = run_err("bead", "e-type", &base.replace("m = 0.2", "m = \"heavy\""));
    assert!(e.contains("expected a number, found a string"), "{e}");
    let e = run_err("nonexistent", "e-loader", base);
    assert!(
        e.contains("cannot load model") && e.contains("no model `nonexistent`"),
        "{e}"
    );
}

fn assert_csv_kept(name: &str, r: &Report, expect: &str) {
    let e = r
        .error
        .as_deref()
        .unwrap_or_else(|| panic!("{name}: expected a failure"));
    assert!(e.contains(expect), "{name}: {e}");
    assert!(
        r.rows.len() > 2,
        "{name}: rows before the failure should be kept"
    );
    let path = std::env::temp_dir().join(format!("flexlink-sim-{}-{name}.csv", std::process::id()));
    simulate::write_csv(r, &path).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.lines().count() > 3 && text.contains(&format!("# error: {}", e)),
        "{name}"
    );
}

#[test]
fn failures_during_the_run_keep_the_rows() {
    // The bead's mass is switched off by the parameters: M = 0 from the start.
    let (_, s) = setup("singular", &FREE_BEAD.replace("m = 0.7", "m = 0.0"));
    let r = simulate::run(&s, &loader("free_bead"), &mut |_| {}).unwrap();
    assert!(
        r.error
            .as_deref()
            .is_some_and(|e| e.contains("not positive definite at t = 0")),
        "{:?}",
        r.error
    );

    // Finite-time blow-up: the adaptive method reports step-size underflow near t = 1.
    let blow = r#"
model = "model.flex"
t_end = 2.0
output_interval = 0.05
[initial]
x = 1.0
[initial_velocity]
x = 1.0
"#;
    let r = run("blowup", "underflow", blow);
    assert_csv_kept("underflow", &r, "step size underflow at t = 0.99");
}

#[test]
fn infinite_inputs_stop_the_run_with_rows_kept() {
    let s = r#"
model = "model.flex"
t_end = 1.0
output_interval = 0.05
[params]
m = 1.0
l = 1.0
g = 9.81
[initial]
phi = 0.1
[inputs]
tau = "1/(0 * t)"
[integrator]
method = "rk4"
step = 0.01
"#;
    let r = run(
        "pendulum",
        "inf-input",
        &s.replace("1/(0 * t)", "1/max(0.5 - t, 0)"),
    );
    assert_csv_kept("inf-input", &r, "non-finite input `tau`");
    assert!(r.t_final < 0.5 && r.t_final > 0.4, "t_final {}", r.t_final);
}

#[test]
fn the_default_scenario_parses_and_names_the_beam_model() {
    let s = simulate::read_scenario(None).unwrap();
    assert!(
        s.model.ends_with("model/beam_particle.flex"),
        "{}",
        s.model.display()
    );
    assert!(s.model.exists(), "{}", s.model.display());
    assert_eq!(s.stop_when.len(), 2);
    assert!(s.t_end > 0.0 && s.output_interval > 0.0);
    let names: Vec<&str> = s.inputs.iter().map(|v| v.name.as_str()).collect();
    assert!(names.contains(&"tau") && names.contains(&"f"));
    let _ = SimulateError::Scenario;
}

#[test]
fn locations_count_characters_not_bytes() {
    let text = "a\u{e9}\nb\u{b5}c";
    assert_eq!(simulate::line_column(text, 7), (2, 3));
    assert_eq!(simulate::line_column(text, 6), (2, 2)); // inside a character: its start
    assert_eq!(simulate::line_column(text, 99), (2, 4));
    let e = run_err(
        "bead",
        "e-unicode",
        "# \u{3b8} \u{2192} \u{3c4}\nmodel = \"model.flex\"\nt_end = 1.0\n[params]\ni = 0.05\nm = 0.2\n[inputs]\ntau = \"thta\"\n",
    );
    assert!(
        e.contains("scenario.toml:8:8") && e.contains("unknown name `thta`"),
        "{e}"
    );
}

mod compiled_vs_tree {
    use super::*;
    use proptest::prelude::*;

    /// Random expressions over `x`, `y`, `z` in the model language's syntax.
    fn expression() -> impl Strategy<Value = String> {
        let leaf = prop_oneof![
            Just("x".to_string()),
            Just("y".to_string()),
            Just("z".to_string()),
            (0u32..50).prop_map(|n| format!("{}", n as f64 / 4.0)),
        ];
        leaf.prop_recursive(4, 32, 3, |inner| {
            prop_oneof![
                (
                    inner.clone(),
                    inner.clone(),
                    prop_oneof![Just("+"), Just("-"), Just("*"), Just("/")]
                )
                    .prop_map(|(a, b, op)| format!("({a} {op} {b})")),
                (inner.clone(), -3i32..4).prop_map(|(a, n)| format!("({a})^{n}")),
                (
                    inner.clone(),
                    prop_oneof![
                        Just("sin"),
                        Just("cos"),
                        Just("exp"),
                        Just("abs"),
                        Just("sqrt"),
                        Just("sign")
                    ]
                )
                    .prop_map(|(a, f)| format!("{f}({a})")),
                (
                    inner.clone(),
                    inner.clone(),
                    prop_oneof![Just("min"), Just("max")]
                )
                    .prop_map(|(a, b, f)| format!("{f}({a}, {b})")),
                inner.prop_map(|a| format!("-{a}")),
            ]
        })
    }

    proptest! {
        #[test]
        fn compiled_closures_evaluate_like_the_syntax_tree(
            text in expression(),
            x in -3.0f64..3.0, y in -3.0f64..3.0, z in -3.0f64..3.0,
        ) {
            let names = ["x", "y", "z"];
            let values = [x, y, z];
            let slot = |n: &str| names.iter().position(|v| *v == n);
            let ast = Ast::parse_str(&text).unwrap();
            let f = compile(&ast, &slot).unwrap();
            let expected = ast.eval_f64(&|n| slot(n).map(|i| values[i])).unwrap();
            let got = f(&values);
            prop_assert!(got.to_bits() == expected.to_bits() || (got.is_nan() && expected.is_nan()),
                "{}: {} vs {}", text, got, expected);
        }
    }
}
