//! `--evaluator` on the commands that evaluate a model at one state: which ran, why another
//! did not, and the same numbers from each.

use serde_json::Value;

use super::{flexlink, json, scratch};

const PARAMS: &str = "rho_a=0.5,ei=20,l=1,m=0.1,g=9.81";

/// The arguments of `command` on `model` at a state away from equilibrium.
fn command<'a>(command: &'a str, model: &'a str) -> Vec<&'a str> {
    let mut args = vec![
        command,
        model,
        "--param",
        PARAMS,
        "--q",
        "q1=0.01,q2=0.02,u=0.5,theta=0.3",
        "--qd",
        "q1=0.1,theta=1",
        "--input",
        "tau=1",
    ];
    match command {
        "bode" => args.extend([
            "--from-input",
            "tau",
            "--to-output",
            "tip_deflection",
            "--from",
            "1",
            "--to",
            "100",
            "--points",
            "20",
            "--freeze",
            "u",
        ]),
        "eigen" | "linearize" => args.extend(["--freeze", "u"]),
        _ => {}
    }
    args.push("--json");
    args
}

/// An edited copy of the beam model: the same equations, no kernel compiled in.
fn edited() -> String {
    let dir = scratch("evaluator");
    let path = dir.join("beam_particle_edited.flex");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/model/beam_particle.flex"
    ))
    .expect("model");
    std::fs::write(&path, format!("{text}\n// edited\n")).expect("copy written");
    path.to_str().expect("utf-8 path").to_string()
}

/// The numbers of an output: every number in it, in order, but the evaluator's keys.
fn numbers(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Number(x) => out.push(x.as_f64().expect("finite")),
        Value::Array(items) => items.iter().for_each(|x| numbers(x, out)),
        Value::Object(map) => map
            .iter()
            .filter(|(k, _)| !matches!(k.as_str(), "evaluator" | "fallback" | "model"))
            .for_each(|(_, x)| numbers(x, out)),
        _ => {}
    }
}

fn assert_same(name: &str, a: &Value, b: &Value, tolerance: f64) {
    let (mut x, mut y) = (Vec::new(), Vec::new());
    numbers(a, &mut x);
    numbers(b, &mut y);
    assert_eq!(x.len(), y.len(), "{name}");
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (k, (p, q)) in x.iter().zip(&y).enumerate() {
        assert!(
            (p - q).abs() <= tolerance * p.abs().max(1e-6 * scale),
            "{name}: entry {k}: {p:e} vs {q:e}"
        );
    }
}

const COMMANDS: [&str; 4] = ["eval", "eigen", "linearize", "bode"];

#[test]
fn every_command_says_which_evaluator_ran() {
    let copy = edited();
    for name in COMMANDS {
        let compiled = json(&command(name, "model/beam_particle.flex"));
        assert_eq!(compiled["evaluator"], "compiled", "{name}");
        assert_eq!(compiled["fallback"], Value::Null, "{name}");
        let jit = json(&command(name, &copy));
        assert_eq!(jit["evaluator"], "jit", "{name}");
        assert_eq!(jit["fallback"], Value::Null, "{name}");
        let mut args = command(name, &copy);
        args.extend(["--evaluator", "interpreter"]);
        let interpreted = json(&args);
        assert_eq!(interpreted["evaluator"], "interpreter", "{name}");
        let mut args = command(name, &copy);
        args.extend(["--evaluator", "compiled"]);
        let asked = json(&args);
        assert_eq!(asked["evaluator"], "jit", "{name}");
        assert!(
            asked["fallback"]
                .as_str()
                .is_some_and(|f| f.contains("no kernel compiled into the binary")),
            "{name}: {}",
            asked["fallback"]
        );
        let mut args = command(name, "model/beam_particle.flex");
        args.push("--exact");
        let exact = json(&args);
        assert_eq!(exact["evaluator"], "exact", "{name}");
        // The same numbers from every evaluator; the exact expressions within rounding.
        for (other, tolerance) in [(&jit, 1e-12), (&interpreted, 1e-12), (&exact, 1e-9)] {
            assert_same(name, &compiled, other, tolerance);
        }
    }
}

#[test]
fn a_mesh_runs_its_element_kernels_compiled_at_run_time() {
    let mesh = "scenarios/beam_5_elements.flex";
    for name in COMMANDS {
        let v = json(&command(name, mesh));
        assert_eq!(v["evaluator"], "jit", "{name}");
        assert_eq!(v["fallback"], Value::Null, "{name}");
        // The same programs, the same operations in the same order: the interpreter's numbers
        // within rounding of the native code's fused multiply-free arithmetic.
        let mut args = command(name, mesh);
        args.extend(["--evaluator", "interpreter"]);
        let interpreted = json(&args);
        assert_eq!(interpreted["evaluator"], "interpreter", "{name}");
        assert_same(name, &v, &interpreted, 1e-12);
        // Without --json nothing is noted on stderr.
        let mut args = command(name, mesh);
        args.retain(|a| *a != "--json");
        let out = flexlink(&args);
        assert!(out.status.success(), "{name}");
        assert_eq!(String::from_utf8_lossy(&out.stderr), "", "{name}");
    }
}

#[test]
fn a_mesh_function_the_backend_refuses_is_named_and_the_mesh_runs_interpreted() {
    let mesh = "scenarios/beam_5_elements.flex";
    for name in COMMANDS {
        let out = limited("10", &command(name, mesh));
        assert!(out.status.success(), "{name}");
        let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert_eq!(v["evaluator"], "interpreter", "{name}");
        let note = v["fallback"].as_str().expect("a fallback note");
        assert!(
            note.contains("function `beam5::element_fused` has")
                && note.contains("more than the 10"),
            "{name}: {note}"
        );
        let mut args = command(name, mesh);
        args.extend(["--evaluator", "interpreter"]);
        assert_same(name, &v, &json(&args), 0.0);
    }
}

#[test]
fn an_unknown_evaluator_or_two_choices_are_usage_errors() {
    let out = flexlink(&["eval", "model/beam_particle.flex", "--evaluator", "llvm"]);
    assert_eq!(out.status.code(), Some(2));
    let out = flexlink(&[
        "linearize",
        "model/beam_particle.flex",
        "--param",
        PARAMS,
        "--evaluator",
        "jit",
        "--exact",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

/// Runs the binary with the run-time compiler's node limit lowered to `limit`.
fn limited(limit: &str, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .env("FLEXLINK_JIT_MAX_NODES", limit)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("flexlink runs")
}

#[test]
fn a_function_the_backend_refuses_is_named_and_the_run_goes_on_interpreted() {
    let copy = edited();
    // `eval`, the first function compiled, has a few hundred nodes: ten refuses it.
    let refused = "function `beam_particle::eval` has";
    for name in COMMANDS {
        let out = limited("10", &command(name, &copy));
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert_eq!(v["evaluator"], "interpreter", "{name}");
        let note = v["fallback"].as_str().expect("a fallback note");
        assert!(
            note.contains(refused) && note.contains("more than the 10"),
            "{name}: {note}"
        );
        // Nothing lost: the interpreter's numbers, exactly.
        let mut args = command(name, &copy);
        args.extend(["--evaluator", "interpreter"]);
        assert_same(name, &v, &json(&args), 0.0);
    }
    // A simulation: the note on stderr, every row written, the interpreter's rows exactly.
    let dir = scratch("refused");
    let scenario = dir.join("refused.toml");
    std::fs::write(
        &scenario,
        format!(
            "model = \"{copy}\"\nt_end = 0.2\noutput_interval = 0.01\n[params]\nrho_a = 0.5\n\
             ei = 20.0\nl = 1.0\nm = 0.1\ng = 9.81\n[initial]\nq1 = -0.03\nu = 0.3\n\
             [inputs]\ntau = \"0.5*(0.8 - theta)\"\n"
        ),
    )
    .expect("scenario written");
    let scenario = scenario.to_str().expect("utf-8 path");
    let (jit_dir, interpreter_dir) = (dir.join("jit"), dir.join("interpreter"));
    let out = limited(
        "10",
        &[
            "simulate",
            scenario,
            "--out",
            jit_dir.to_str().expect("utf-8"),
        ],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("note: not compiled at run time") && stderr.contains(refused));
    let out = flexlink(&[
        "simulate",
        scenario,
        "--evaluator",
        "interpreter",
        "--out",
        interpreter_dir.to_str().expect("utf-8"),
    ]);
    assert!(out.status.success());
    let rows = |d: &std::path::Path| std::fs::read_to_string(d.join("refused.csv")).expect("csv");
    let (limited_rows, interpreted) = (rows(&jit_dir), rows(&interpreter_dir));
    assert!(limited_rows.lines().count() > 20);
    assert_eq!(limited_rows, interpreted);
    // A limit that is not a number is named, and the run goes on interpreted too.
    let out = limited("many", &command("eval", &copy));
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["evaluator"], "interpreter");
    assert!(v["fallback"]
        .as_str()
        .is_some_and(|f| f.contains("`FLEXLINK_JIT_MAX_NODES` = `many`")));
}

/// Every shipped scenario whose model has a kernel compiled into the binary gives the same CSV
/// rows with `--evaluator jit` as with `--evaluator compiled`, within 1e-12 relative (cut short
/// as `simulate::scenarios` cuts them; `tests/at_scale` runs them in full). The same programs
/// run, so in practice the rows are the same bit for bit; on a mesh the compiled model's
/// assembly and the run-time one's are different code over the same element kernels.
#[test]
fn every_scenario_with_a_compiled_kernel_writes_the_same_csv_compiled_at_run_time() {
    use flexlink::simulate::{self, load_model_with, write_csv, Method};
    use flexlink::Evaluator;
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let out = scratch("scenario_csv");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("scenarios")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    let mut compared = Vec::new();
    for path in paths {
        let mut s = simulate::read_scenario(Some(&path)).unwrap_or_else(|e| panic!("{e}"));
        let name = path.file_stem().and_then(|n| n.to_str()).expect("a name");
        let text = std::fs::read_to_string(&s.model).expect("model file");
        if simulate::compiled_kernel(&text).is_none() {
            continue;
        }
        let adaptive = s.integrator.method == Method::Hht && s.integrator.rtol.is_some();
        s.t_end = s.t_end.min(if adaptive { 2.0 } else { 0.3 });
        let run = |evaluator: Evaluator| {
            let loader = move |p: &std::path::Path, t: &str| load_model_with(p, t, evaluator);
            let r = simulate::run(&s, &loader, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
            assert!(r.error.is_none(), "{}: {:?}", path.display(), r.error);
            assert_eq!(
                (r.evaluator_kind, r.fallback.as_deref()),
                (Some(evaluator), None),
                "{}",
                path.display()
            );
            let file = out.join(format!("{name}-{}.csv", evaluator.as_str()));
            write_csv(&r, &file).expect("csv written");
            std::fs::read_to_string(&file).expect("csv")
        };
        let (compiled, jit) = (run(Evaluator::Compiled), run(Evaluator::Jit));
        let rows = |csv: &str| -> Vec<Vec<f64>> {
            csv.lines()
                .skip(2)
                .map(|l| l.split(',').map(|x| x.parse().expect("a number")).collect())
                .collect()
        };
        let (a, b) = (rows(&compiled), rows(&jit));
        assert!(a.len() > 10, "{}: {} rows", path.display(), a.len());
        assert_eq!(a.len(), b.len(), "{}", path.display());
        let mut worst = 0.0f64;
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            assert_eq!(x.len(), y.len(), "{}", path.display());
            for (c, (p, q)) in x.iter().zip(y).enumerate() {
                let scale = p.abs().max(q.abs());
                let relative = if p == q { 0.0 } else { (p - q).abs() / scale };
                worst = worst.max(relative);
                assert!(
                    relative <= 1e-12,
                    "{}: row {k} column {c}: compiled {p:e}, jit {q:e}",
                    path.display()
                );
            }
        }
        println!("{}: worst relative difference {worst:e}", path.display());
        compared.push(name.to_string());
    }
    // The default slew, its 8-element mesh and the two-link arm at least.
    assert!(compared.len() >= 3, "compared {compared:?}");
}
