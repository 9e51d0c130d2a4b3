//! Prescribed (rheonomic) coordinates from scenario files, on model files derived at start-up
//! and on a compiled kernel, under every integrator: closed forms of a pendulum whose angle
//! or whose pivot follows a law, the computed-torque law's torque, and the energy balance
//! with the work of the forces the motion needs.

use std::path::PathBuf;

use flexlink::simulate::{self, Report};

/// A point mass `m` on a massless rod `l`, angle `theta` from the downward vertical.
const PENDULUM: &str = r#"
model pendulum;
param m: "kg";
param l: "m";
param g: "m/s^2";
coord theta: "rad";
input tau: "N m" -> theta;
kinetic = 1/2*m*l^2*theta_dot^2;
potential = -m*g*l*cos(theta);
"#;

/// The same pendulum hanging from a cart of mass `cart` that moves along `x`.
const CART: &str = r#"
model cart_pendulum;
param cart: "kg";
param m: "kg";
param l: "m";
param g: "m/s^2";
coord x: "m";
coord theta: "rad";
input f: "N" -> x;
kinetic = 1/2*(cart + m)*x_dot^2 + m*l*x_dot*theta_dot*cos(theta) + 1/2*m*l^2*theta_dot^2;
potential = -m*g*l*cos(theta);
"#;

/// Writes a model and a scenario into a scratch directory; the scenario's path.
fn files(name: &str, model: &str, scenario: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-rheo-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.flex"), model).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario).unwrap();
    path
}

fn run(name: &str, model: &str, scenario: &str) -> Report {
    let path = files(name, model, scenario);
    let s = simulate::read_scenario(Some(&path)).unwrap();
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{name}: {:?}", r.error);
    r
}

fn run_err(name: &str, model: &str, scenario: &str) -> String {
    let path = files(name, model, scenario);
    match simulate::read_scenario(Some(&path))
        .and_then(|s| simulate::run(&s, &simulate::load_model, &mut |_| {}))
    {
        Err(e) => e.to_string(),
        Ok(r) => panic!("{name}: expected an error, got a run to t = {}", r.t_final),
    }
}

fn column(r: &Report, name: &str) -> Vec<f64> {
    let i = r
        .columns
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column `{name}` in {:?}", r.columns));
    r.rows.iter().map(|row| row[i]).collect()
}

/// Every method; dopri5's steps are capped because the work integrals are Simpson's rule
/// over each step, and a fully prescribed pendulum lets it take steps of 0.03 s.
const INTEGRATORS: [&str; 4] = [
    "method = \"dopri5\"\nrtol = 1e-10\natol = 1e-12\nmax_step = 0.01",
    "method = \"rk4\"\nstep = 0.001",
    "method = \"hht\"\nstep = 0.001",
    "method = \"hht\"\nrtol = 1e-8\natol = 1e-10",
];

fn pendulum_scenario(integrator: &str, extra: &str) -> String {
    format!(
        "model = \"model.flex\"\nt_end = 1.5\noutput_interval = 0.01\n\
         [params]\nm = 0.5\nl = 0.8\ng = 9.81\n\
         [prescribed]\ntheta = \"0.6*sin(2*t) + 0.2*t^2\"\n\
         {extra}[integrator]\n{integrator}\n"
    )
}

#[test]
fn a_prescribed_pendulum_follows_its_law_and_needs_the_computed_torque() {
    let (m, l, g) = (0.5, 0.8, 9.81);
    let law = |t: f64| 0.6 * (2.0 * t).sin() + 0.2 * t * t;
    let law_dot = |t: f64| 1.2 * (2.0 * t).cos() + 0.4 * t;
    let law_ddot = |t: f64| -2.4 * (2.0 * t).sin() + 0.4;
    for (k, integrator) in INTEGRATORS.iter().enumerate() {
        let r = run(
            &format!("torque-{k}"),
            PENDULUM,
            &pendulum_scenario(integrator, ""),
        );
        assert_eq!(r.t_final, 1.5);
        let (t, theta, theta_dot) = (
            column(&r, "t"),
            column(&r, "theta"),
            column(&r, "theta_dot"),
        );
        let force = column(&r, "theta_force");
        for i in 0..t.len() {
            assert!(
                (theta[i] - law(t[i])).abs() < 1e-14,
                "{integrator}: theta at {}",
                t[i]
            );
            assert!((theta_dot[i] - law_dot(t[i])).abs() < 1e-13);
            // The computed-torque law: tau = m l^2 theta'' + m g l sin(theta).
            let tau = m * l * l * law_ddot(t[i]) + m * g * l * law(t[i]).sin();
            assert!(
                (force[i] - tau).abs() < 1e-12 * (1.0 + tau.abs()),
                "{integrator}: theta_force {} vs {tau} at t = {}",
                force[i],
                t[i]
            );
        }
        // The torque's work is the change of energy.
        assert!(r.input_work.abs() > 0.1, "{}", r.input_work);
        let rel = r.energy_balance_error.abs() / r.input_work.abs();
        assert!(rel < 1e-9, "{integrator}: balance {rel:e}");
    }
}

#[test]
fn the_computed_torque_as_an_input_law_reproduces_the_prescribed_motion() {
    // Open loop: the torque `theta_force` records, fed back as `tau`, moves the free pendulum
    // along the same law.
    let scenario = r#"
model = "model.flex"
t_end = 2.0
output_interval = 0.01
[params]
m = 0.5
l = 0.8
g = 9.81
[initial_velocity]
theta = 1.2
[inputs]
tau = "m*l^2*(-2.4*sin(2*t) + 0.4) + m*g*l*sin(0.6*sin(2*t) + 0.2*t^2)"
[integrator]
method = "dopri5"
rtol = 1e-11
atol = 1e-13
"#;
    let r = run("feedforward", PENDULUM, scenario);
    let (t, theta) = (column(&r, "t"), column(&r, "theta"));
    let worst = t
        .iter()
        .zip(&theta)
        .map(|(t, x)| (x - (0.6 * (2.0 * t).sin() + 0.2 * t * t)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-8, "the free pendulum strays by {worst:e}");
}

/// `K(k)`, the complete elliptic integral of the first kind, by the arithmetic-geometric mean.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    while (a - b).abs() > 1e-16 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::PI / (2.0 * a)
}

#[test]
fn a_uniformly_accelerated_pivot_swings_the_pendulum_as_in_the_closed_form() {
    // In the cart's frame gravity is `g_eff = sqrt(g^2 + a^2)`, tilted back by
    // `phi = atan(a / g)`: released at rest hanging straight down, the pendulum swings to
    // `-2 phi` and back, reaching it after half a period of amplitude `phi`,
    // `2 sqrt(l / g_eff) K(sin(phi / 2))`. The force on the cart is
    // `(cart + m) a + m l (theta'' cos(theta) - theta'^2 sin(theta))`.
    let (cart, m, l, g, a): (f64, f64, f64, f64, f64) = (2.0, 0.5, 0.8, 9.81, 3.0);
    let phi = (a / g).atan();
    let g_eff = (g * g + a * a).sqrt();
    let half_period = 2.0 * (l / g_eff).sqrt() * elliptic_k((0.5 * phi).sin());
    // Accuracy of each integrator on this run, set by its order and step.
    let tolerances = [1e-8, 1e-9, 1e-4, 1e-5];
    for (k, integrator) in INTEGRATORS.iter().enumerate() {
        let scenario = format!(
            "model = \"model.flex\"\nt_end = 1.0\noutput_interval = 0.001\n\
             record_when = [\"theta_dot > 0\"]\n\
             [params]\ncart = {cart}\nm = {m}\nl = {l}\ng = {g}\n\
             [prescribed]\nx = \"{a}*t^2/2\"\n\
             [integrator]\n{integrator}\n"
        );
        let r = run(&format!("cart-{k}"), CART, &scenario);
        assert_eq!(r.recorded.len(), 1, "{integrator}: {:?}", r.recorded);
        let turn = r.recorded[0].t;
        assert!(
            (turn - half_period).abs() < tolerances[k],
            "{integrator}: turns at {turn}, closed form {half_period}"
        );
        let theta = column(&r, "theta");
        let lowest = theta.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            (lowest + 2.0 * phi).abs() < 1e-5,
            "{integrator}: swings to {lowest}, closed form {}",
            -2.0 * phi
        );
        let (x, theta_dot, force) = (
            column(&r, "x"),
            column(&r, "theta_dot"),
            column(&r, "x_force"),
        );
        for (i, t) in column(&r, "t").iter().enumerate() {
            assert!((x[i] - 0.5 * a * t * t).abs() < 1e-14);
            let (s, c) = theta[i].sin_cos();
            let theta_ddot = -(a * c + g * s) / l;
            let f = (cart + m) * a + m * l * (theta_ddot * c - theta_dot[i].powi(2) * s);
            assert!(
                (force[i] - f).abs() < 1e-10 * f.abs(),
                "{integrator}: x_force at {t}"
            );
        }
        let rel = r.energy_balance_error.abs() / r.input_work.abs();
        assert!(rel < 1e-4, "{integrator}: balance {rel:e}");
    }
}

#[test]
fn prescribing_the_compiled_beam_hub_closes_the_energy_balance() {
    // The default slew's beam (a compiled kernel) with its hub angle following a smooth law
    // instead of the PD torque: the work of `theta_force` is the energy the beam gains.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut s = simulate::read_scenario(Some(&dir.join("default.toml"))).unwrap();
    s.t_end = 1.0;
    s.inputs.retain(|v| v.name != "tau");
    let mut law = s.inputs[0].clone();
    law.name = "theta".into();
    law.value = "0.4*(1 - cos(3*t))".into();
    s.prescribed = vec![law];
    for (method, rtol, bound) in [
        (simulate::Method::Dopri5, 1e-10, 1e-8),
        // Second order, with exact Newton matrices through the prescribed rows.
        (simulate::Method::Hht, 1e-8, 1e-6),
    ] {
        s.integrator.method = method;
        s.integrator.rtol = Some(rtol);
        s.integrator.atol = Some(1e-2 * rtol);
        let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
        assert!(r.error.is_none(), "{:?}", r.error);
        assert!(r.evaluator.contains("generated kernel"), "{}", r.evaluator);
        let (t, theta) = (column(&r, "t"), column(&r, "theta"));
        for (t, x) in t.iter().zip(&theta) {
            assert!((x - 0.4 * (1.0 - (3.0 * t).cos())).abs() < 1e-15);
        }
        assert!(r.input_work.abs() > 1e-2, "{}", r.input_work);
        let rel = r.energy_balance_error.abs() / r.input_work.abs();
        println!(
            "{}: balance {rel:.1e}, {} steps",
            method.name(),
            r.stats.accepted
        );
        assert!(rel < bound, "{}: balance {rel:e}", method.name());
    }
}

#[test]
fn prescribed_laws_with_mistakes_name_what_is_wrong_and_where() {
    let both = run_err(
        "both",
        PENDULUM,
        &pendulum_scenario("method = \"rk4\"", "[inputs]\ntau = \"0.1\"\n"),
    );
    assert!(both.contains("scenario.toml:9:"), "{both}");
    assert!(both.contains("`theta`") && both.contains("`tau`"), "{both}");
    let scenario = pendulum_scenario("method = \"rk4\"", "").replace("0.2*t^2", "0.2*theta");
    let unknown = run_err("unknown", PENDULUM, &scenario);
    assert!(unknown.contains("unknown name `theta`"), "{unknown}");
    assert!(unknown.contains("`t`, `m`, `l`, `g`"), "{unknown}");
    let scenario = pendulum_scenario("method = \"rk4\"", "")
        .replace("[prescribed]\ntheta", "[prescribed]\nphi");
    let coordinate = run_err("coordinate", PENDULUM, &scenario);
    assert!(
        coordinate.contains("unknown coordinate `phi` in [prescribed]"),
        "{coordinate}"
    );
    let scenario = pendulum_scenario("method = \"rk4\"", "[initial]\ntheta = 0.1\n");
    let initial = run_err("initial", PENDULUM, &scenario);
    assert!(
        initial.contains("prescribed") && initial.contains("[initial]"),
        "{initial}"
    );
    let scenario = pendulum_scenario("method = \"rk4\"", "").replace("0.2*t^2", "0.2*t[0]");
    let vector = run_err("vector", PENDULUM, &scenario);
    assert!(vector.contains("scenario.toml:9:"), "{vector}");
}
