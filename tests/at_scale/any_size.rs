//! Models of any number of coordinates run: beams of 6, 10, 31 and 64 cubic Hermite elements,
//! with and without the sliding particle, derived at start-up from a model file and simulated
//! from a scenario file by `flexlink::simulate::load_model`, the loader `flexlink simulate`
//! uses (at a dimension chosen at run time, a mesh's element programs compiled at run time),
//! each closing its energy balance to the method's bound, and a chain of 600 springs that
//! takes steps.

use std::path::PathBuf;

use flexlink::simulate::{self, IntegratorSpec, Report};

use super::balance;

/// A slewing beam of `elements` cubic Hermite elements: with a particle sliding along it
/// (`2 elements + 2` coordinates), or with a heavy hub and no particle (`2 elements + 1`).
fn beam(elements: usize, particle: bool) -> String {
    let mut text = format!(
        "//! A slewing beam of {elements} cubic Hermite elements.\n\
         model beam_{elements}{suffix};\n\
         param rho_a: \"kg/m\";\nparam ei: \"N m^2\";\nparam l: \"m\";\nparam g: \"m/s^2\";\n",
        suffix = if particle { "_particle" } else { "_hub" }
    );
    if particle {
        text.push_str("param m: \"kg\";\ncoord u: \"m\";\n");
    } else {
        text.push_str("param j_hub: \"kg m^2\";\n");
    }
    text.push_str("coord theta: \"rad\";\ninput tau: \"N m\" -> theta;\n");
    if particle {
        text.push_str("input f: \"N\" -> u;\n");
    }
    text.push_str(&format!(
        "space x in 0..l elements {elements};\nfield w = hermite(x, q);\nlet p = rot(theta) * [x, w];\n"
    ));
    if particle {
        text.push_str(
            "let particle = at(p, x, u);\n\
             kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));\n\
             potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];\n",
        );
    } else {
        text.push_str(
            "kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*j_hub*theta_dot^2;\n\
             potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]);\n",
        );
    }
    text.push_str("output tip_deflection: \"m\" = at(w, x, l);\n");
    text
}

/// The default slew on that beam, integrated by HHT-alpha (the high modes of a fine mesh are
/// far too fast for an explicit method), with Newton tolerance `rtol` on the increments.
fn slew(model: &str, particle: bool, t_end: f64, step: f64, rtol: f64) -> String {
    let (params, initial, inputs) = if particle {
        (
            "m = 0.1\n",
            "u = 0.2\n",
            "tau = \"0.8*(0.8 - theta) - 0.6*theta_dot + (rho_a*l^2/2 + m*u)*g*cos(theta)\"\n\
             f = \"-3.0*(u - 0.6) - 0.5*u_dot + m*g*sin(theta)\"\n",
        )
    } else {
        (
            "j_hub = 0.05\n",
            "",
            "tau = \"0.8*(0.8 - theta) - 0.6*theta_dot + rho_a*l^2/2*g*cos(theta)\"\n",
        )
    };
    format!(
        "model = \"{model}\"\nt_end = {t_end}\noutput_interval = {interval}\n\
         stop_when = [{stop}]\n\
         [params]\nrho_a = 0.5\nei = 20.0\nl = 1.0\ng = 9.81\n{params}\
         [initial]\n{initial}\
         [inputs]\n{inputs}\
         [integrator]\nmethod = \"hht\"\nstep = {step}\nalpha = -0.1\nnewton_rtol = {rtol:e}\nnewton_atol = {atol:e}\n",
        atol = rtol * 1e-2,
        interval = t_end / 20.0,
        stop = if particle { "\"u > l\", \"u < 0\"" } else { "" },
    )
}

/// Writes a model and a scenario into a scratch directory and runs the scenario the way
/// `flexlink simulate` does; returns the report and the integrator the scenario asked for.
fn run_with(
    name: &str,
    model: &str,
    scenario: impl Fn(&str) -> String,
    loader: &simulate::ModelLoader,
) -> (Report, IntegratorSpec) {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("flexlink-size-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.flex"), model).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario("model.flex")).unwrap();
    let s = simulate::read_scenario(Some(&path)).unwrap();
    let report = simulate::run(&s, loader, &mut |_| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    (report, s.integrator)
}

/// [`run_with`] the loader `flexlink simulate` uses: for these meshes, their element programs
/// compiled at run time and assembled as the interpreter assembles them.
fn run(name: &str, model: &str, scenario: impl Fn(&str) -> String) -> (Report, IntegratorSpec) {
    run_with(name, model, scenario, &simulate::load_model)
}

/// A beam run reaches `t_end` on what `simulate` runs with the energy balance reported.
fn beam_reaches_the_end(elements: usize, particle: bool, t_end: f64, step: f64, rtol: f64) {
    let name = format!("{elements}-{particle}");
    let (r, spec) = run(&name, &beam(elements, particle), |m| {
        slew(m, particle, t_end, step, rtol)
    });
    let n = 2 * elements + if particle { 2 } else { 1 };
    assert_eq!(r.coordinates.len(), n, "{name}");
    assert!(
        r.evaluator.contains("element kernels compiled at run time"),
        "{name}: {}",
        r.evaluator
    );
    assert!(r.error.is_none(), "{name}: {:?}", r.error);
    assert!(r.events.is_empty(), "{name}: {:?}", r.events);
    assert_eq!(r.t_final, t_end, "{name}");
    assert!(r.stats.accepted > 0);
    // HHT-alpha at a fixed step: the bound follows from `h / t` (`tests/common/balance.rs`).
    let tol = balance::tolerance(&spec, &r).unwrap();
    let used = balance::assert_closes(&name, &r, tol);
    println!(
        "{name}: balance {:.2e} of scale {:.2e}, {used:.3} of the bound {tol:.1e}",
        r.energy_balance_error,
        balance::scale(&r)
    );
    assert!(used < 0.2, "{name}: {used:.2} of the bound");
    let columns = ["energy", "input_work", "energy_error"];
    assert!(columns.iter().all(|c| r.columns.iter().any(|x| x == c)));
    assert!(r.q.iter().chain(&r.qd).all(|x| x.is_finite()));
}

// Each run takes 400 steps of 1 ms (40 ms of the slew were 2 to 50 steps before, too few for
// a bound relative to the work): the bound of a fixed step is `10 h / t` = 0.025.

#[test]
fn beams_of_6_and_10_elements_with_and_without_the_particle() {
    for elements in [6, 10] {
        for particle in [false, true] {
            beam_reaches_the_end(elements, particle, 0.4, 0.001, 1e-8);
        }
    }
}

#[test]
fn beams_of_31_elements_with_and_without_the_particle() {
    for particle in [false, true] {
        beam_reaches_the_end(31, particle, 0.4, 0.001, 1e-8);
    }
}

#[test]
fn a_beam_of_64_elements_on_a_heavy_hub() {
    beam_reaches_the_end(64, false, 0.4, 0.001, 1e-8);
}

/// Newton's increments stop at 1e-4 relative: the round-off in the residual of the fastest of
/// 128 elastic modes, `eps omega_max^2 |q|`, is far above the 1e-8 the coarser meshes use, and
/// Newton would fail at every step size.
#[test]
fn a_beam_of_64_elements_with_the_particle() {
    beam_reaches_the_end(64, true, 0.4, 0.001, 1e-4);
}

/// `n` unit masses in a line joined by unit springs, the first tied to a wall.
fn spring_chain(n: usize) -> String {
    let mut text =
        format!("//! {n} masses joined by springs.\nmodel chain_{n};\nparam k: \"N/m\";\n");
    for i in 1..=n {
        text.push_str(&format!("coord x{i}: \"m\";\n"));
    }
    let kinetic: Vec<String> = (1..=n).map(|i| format!("x{i}_dot^2")).collect();
    let mut springs = vec!["x1^2".to_string()];
    springs.extend((2..=n).map(|i| format!("(x{i} - x{})^2", i - 1)));
    text.push_str(&format!("kinetic = 1/2*({});\n", kinetic.join(" + ")));
    text.push_str(&format!("potential = k/2*({});\n", springs.join(" + ")));
    text
}

/// Three RK4 steps of the chain, released with the last mass pulled out.
fn chain_takes_steps(n: usize, loader: &simulate::ModelLoader) -> Report {
    let (r, _) = run_with(
        "chain",
        &spring_chain(n),
        |m| {
            format!(
                "model = \"{m}\"\nt_end = 0.003\noutput_interval = 0.001\n\
                 [params]\nk = 1.0\n[initial]\nx{n} = 0.01\n\
                 [integrator]\nmethod = \"rk4\"\nstep = 0.001\n"
            )
        },
        loader,
    );
    assert_eq!(r.coordinates.len(), n);
    assert!(r.error.is_none(), "{:?}", r.error);
    assert_eq!(r.stats.accepted, 3);
    assert_eq!(r.t_final, 0.003);
    // The last mass starts to swing back (x'' = -x for it alone); the energy stays.
    let x = r.q[n - 1];
    assert!((x - 0.01 * 0.003f64.cos()).abs() < 1e-12, "{x}");
    assert!(r.q[n - 2] > 0.0 && r.q[n - 2] < 1e-7);
    // RK4 changes the energy of a mode of frequency `w` by `(w h)^6 / 72` a step; the chain's
    // modes are below `w = 2` (unit masses and springs). The energy sums `2 n` terms, each
    // rounded: `2 n eps` more.
    let h = 0.001_f64;
    let tol = 3.0 * (2.0 * h).powi(6) / 72.0 + 2.0 * n as f64 * f64::EPSILON;
    let used = balance::assert_closes("chain", &r, tol);
    println!(
        "chain of {n}: balance {:.2e} of scale {:.2e}, {used:.3} of the bound {tol:.1e}",
        r.energy_balance_error,
        balance::scale(&r)
    );
    assert!(used < 0.2, "chain: {used:.2} of the bound");
    r
}

/// 600 coordinates on the term-by-term evaluation of the derivation (cheap to set up).
#[test]
fn a_chain_of_600_springs_takes_steps() {
    let r = chain_takes_steps(600, &simulate::load_derived);
    assert!(r.evaluator.contains("term-by-term"), "{}", r.evaluator);
}

/// The same chain on the interpreter `flexlink simulate` picks.
/// (The shared-subexpression program of 360 000 matrix entries takes about a minute to build
/// in a debug build, 4 s in release.)
#[test]
fn a_chain_of_600_springs_takes_steps_on_the_interpreter() {
    let r = chain_takes_steps(600, &|p: &std::path::Path, text: &str| {
        simulate::load_model_with(p, text, flexlink::Evaluator::Interpreter)
    });
    assert!(r.evaluator.contains("interpreted"), "{}", r.evaluator);
}
