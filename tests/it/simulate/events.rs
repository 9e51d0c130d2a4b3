//! Events located inside steps: conditions that hold only between two step ends of a coarse
//! fixed step are found on the dense output, at the time the dense output crosses, and
//! `record_when` logs them without stopping the run.

use std::f64::consts::PI;
use std::path::PathBuf;

use flexlink::simulate::{self, Report};
use nalgebra::{Matrix2, Matrix6, Vector2, Vector6};

/// `x'' = -x`.
const OSCILLATOR: &str = r#"
model oscillator;
param k: "N/m";
param m: "kg";
coord x: "m";
kinetic = 1/2*m*x_dot^2;
potential = 1/2*k*x^2;
"#;

fn run(name: &str, model: &str, scenario: &str) -> Report {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("flexlink-events-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.flex"), model).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, scenario).unwrap();
    let s = simulate::read_scenario(Some(&path)).unwrap();
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{name}: {:?}", r.error);
    r
}

/// The quintic through `q, q', q''` at `s = 0` and `s = h`, by solving for its coefficients.
fn quintic(h: f64, start: [f64; 3], end: [f64; 3]) -> Vector6<f64> {
    let row = |s: f64, d: usize| {
        let mut r = [0.0; 6];
        for (p, c) in r.iter_mut().enumerate() {
            if p >= d {
                let falling: f64 = (0..d).map(|j| (p - j) as f64).product();
                *c = falling * s.powi((p - d) as i32);
            }
        }
        r
    };
    let mut a = Matrix6::zeros();
    let mut b = Vector6::zeros();
    for d in 0..3 {
        a.set_row(d, &row(0.0, d).into());
        a.set_row(3 + d, &row(h, d).into());
        b[d] = start[d];
        b[3 + d] = end[d];
    }
    a.lu().solve(&b).unwrap()
}

#[test]
fn an_event_inside_one_coarse_rk4_step_is_found_where_the_dense_output_crosses() {
    // Released at x = 1 with steps of 2 pi / 7, the trough at t = pi lies in the middle of the
    // fourth step; `x < -0.97` holds for about a quarter of that step and at no step end.
    let h = 2.0 * PI / 7.0;
    let scenario = format!(
        "model = \"model.flex\"\nt_end = 20.0\noutput_interval = {h}\n\
         stop_when = [\"x < -0.97\"]\n\
         [params]\nk = 1.0\nm = 1.0\n[initial]\nx = 1.0\n\
         [integrator]\nmethod = \"rk4\"\nstep = {h}\n"
    );
    let r = run("rk4-trough", OSCILLATOR, &scenario);
    // The exact RK4 map of this linear system, step by step, and the dense output (the quintic
    // through q, q', q'' at both ends) searched finely on the step that holds the event.
    let a = Matrix2::new(0.0, 1.0, -1.0, 0.0) * h;
    let step = Matrix2::identity() + a + a * a / 2.0 + a * a * a / 6.0 + a * a * a * a / 24.0;
    let mut y = Vector2::new(1.0, 0.0);
    let mut expected = None;
    for n in 0..30 {
        let next = step * y;
        let c = quintic(h, [y[0], y[1], -y[0]], [next[0], next[1], -next[0]]);
        let x = |s: f64| (0..6).map(|p| c[p] * s.powi(p as i32)).sum::<f64>();
        assert!(
            next[0] >= -0.97 || expected.is_some(),
            "step end {} holds",
            n + 1
        );
        if let Some(k) = (1..=10_000).find(|&k| x(h * k as f64 / 1e4) < -0.97) {
            let (mut lo, mut hi) = (h * (k - 1) as f64 / 1e4, h * k as f64 / 1e4);
            while hi - lo > 1e-15 {
                let mid = 0.5 * (lo + hi);
                if x(mid) < -0.97 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            expected = Some((n, n as f64 * h + hi));
            break;
        }
        y = next;
    }
    let (n, t) = expected.expect("the dense output crosses");
    assert_eq!(n, 3, "the crossing lies in the fourth step");
    assert_eq!(r.events.len(), 1, "{:?}", r.events);
    assert!(
        (r.events[0].t - t).abs() < 1e-12,
        "found at {}, the dense output crosses at {t}",
        r.events[0].t
    );
    assert_eq!(r.t_final, r.events[0].t);
    // Near the exact solution's pi - acos(0.97) = 2.896: at h = 0.9 RK4 loses 1.3 % of the
    // amplitude by then, which alone delays the crossing by about 0.05.
    assert!((t - (PI - 0.97f64.acos())).abs() < 0.1, "{t}");
}

#[test]
fn record_when_logs_every_crossing_to_round_off_on_an_exact_motion() {
    // A prescribed `theta = sin(t)` is exact on every dense output, so the crossing times are
    // `asin(0.999) + 2 pi k`: the located time depends only on the sampling and root finding.
    let model = r#"
model pendulum;
param m: "kg";
param l: "m";
param g: "m/s^2";
coord theta: "rad";
kinetic = 1/2*m*l^2*theta_dot^2;
potential = -m*g*l*cos(theta);
"#;
    for integrator in [
        "method = \"rk4\"\nstep = 0.5",
        "method = \"hht\"\nstep = 0.5",
        "method = \"dopri5\"\nmax_step = 0.5",
    ] {
        let scenario = format!(
            "model = \"model.flex\"\nt_end = 20.0\noutput_interval = 0.5\n\
             record_when = [\"theta > 0.999\", \"theta_dot < -0.5\"]\n\
             [params]\nm = 1.0\nl = 1.0\ng = 9.81\n\
             [prescribed]\ntheta = \"sin(t)\"\n\
             [integrator]\n{integrator}\n"
        );
        let r = run("exact-crossings", model, &scenario);
        assert_eq!(r.t_final, 20.0, "{integrator}: the run goes on");
        let peaks: Vec<f64> = r
            .recorded
            .iter()
            .filter(|e| e.condition == "theta > 0.999")
            .map(|e| e.t)
            .collect();
        assert_eq!(peaks.len(), 3, "{integrator}: {:?}", r.recorded);
        for (k, t) in peaks.iter().enumerate() {
            let exact = 0.999f64.asin() + 2.0 * PI * k as f64;
            assert!(
                (t - exact).abs() < 1e-13 * exact.max(1.0),
                "{integrator}: {t} vs {exact}"
            );
        }
        // `cos(t) < -0.5` from t = 2 pi / 3 on, each period; the log is in time order.
        let falling: Vec<f64> = r
            .recorded
            .iter()
            .filter(|e| e.condition == "theta_dot < -0.5")
            .map(|e| e.t)
            .collect();
        assert_eq!(falling.len(), 3, "{integrator}: {:?}", r.recorded);
        assert!(
            (falling[0] - 2.0 * PI / 3.0).abs() < 1e-13,
            "{}",
            falling[0]
        );
        assert!(r.recorded.windows(2).all(|w| w[0].t <= w[1].t));
    }
}
