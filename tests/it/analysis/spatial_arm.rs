//! The spatial arm (`model/spatial_arm.flex`: a link on an azimuth and an elevation joint,
//! bending in both planes and twisting, a tip payload, gravity) against what is known in closed
//! form: its rigid limit (the mass matrix of the joints and the gravity torque), the static sag
//! of the cantilever under its weight and the payload's, and with the joints locked the
//! frequencies of a cantilever with a tip mass and rotary inertia in both planes and those of a
//! shaft with a tip inertia in torsion, each from its frequency equation solved here.

use flexlink::codegen::EquationsOfMotion;
use flexlink::eigen::small_oscillations;

fn model_text() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("model/spatial_arm.flex");
    std::fs::read_to_string(path).unwrap()
}

/// The shipped model, or the same on `elements` elements per field.
fn derive(elements: usize) -> EquationsOfMotion {
    let text = model_text();
    let line = "space x in 0..l elements 2;";
    assert!(text.contains(line), "the mesh line of the model changed");
    let text = text.replace(line, &format!("space x in 0..l elements {elements};"));
    EquationsOfMotion::from_source(&text).unwrap_or_else(|d| panic!("{}", d.render("arm", &text)))
}

/// Values of every symbol: the parameters given, the rest (coordinates, velocities, inputs)
/// zero unless listed.
fn env<'a>(values: &'a [(&'a str, f64)]) -> impl Fn(&str) -> Option<f64> + 'a {
    move |name| Some(values.iter().find(|(n, _)| *n == name).map_or(0.0, |v| v.1))
}

const PARAMS: [(&str, f64); 12] = [
    ("rho_a", 1.3),
    ("rho_j", 0.004),
    ("ei_v", 45.0),
    ("ei_w", 30.0),
    ("gj", 12.0),
    ("l", 0.9),
    ("j_h", 0.07),
    ("j_e", 0.03),
    ("m_p", 0.4),
    ("j_px", 0.002),
    ("j_pt", 0.005),
    ("g", 9.81),
];

fn param(name: &str) -> f64 {
    PARAMS.iter().find(|(n, _)| *n == name).unwrap().1
}

#[test]
fn the_velocity_in_the_link_frame_is_the_inertial_one() {
    // `cross(omega, r) + dt(r)` is `R^T dt(R r)`: the same length, so the same equations,
    // exactly, as with the inertial velocity `dt(p)`.
    let text = model_text();
    let line = "let vel = cross(omega, r) + dt(r);";
    assert!(
        text.contains(line),
        "the velocity line of the model changed"
    );
    let inertial = EquationsOfMotion::from_source(&text.replace(line, "let vel = dt(p);")).unwrap();
    let body = derive(2);
    assert_eq!(body.kinetic, inertial.kinetic);
    assert_eq!(body.mass, inertial.mass);
    assert_eq!(body.rhs, inertial.rhs);
}

#[test]
fn the_rigid_arm_has_the_closed_form_mass_matrix_and_gravity_torque() {
    // Undeflected, the link is a rod along R [x, 0, 0] with R = Rz(psi) Ry(-beta); the frame
    // turns at omega = [sin(beta) psi', -beta', cos(beta) psi'] in its own axes. So
    //   T = 1/2 (j_h + (rho_a l^3/3 + m_p l^2 + j_pt) cos^2 b + (rho_j l + j_px) sin^2 b) psi'^2
    //     + 1/2 (j_e + rho_a l^3/3 + m_p l^2 + j_pt) beta'^2,
    //   V = g sin(b) (rho_a l^2/2 + m_p l).
    let eom = derive(2);
    let names = eom.coordinate_names();
    assert_eq!(
        names.len(),
        2 + 4 + 4 + 2,
        "psi, beta, two elements of v, w and phi"
    );
    let (rho_a, rho_j, l, m_p) = (param("rho_a"), param("rho_j"), param("l"), param("m_p"));
    let (j_h, j_e, j_px, j_pt, g) = (
        param("j_h"),
        param("j_e"),
        param("j_px"),
        param("j_pt"),
        param("g"),
    );
    for (psi, beta) in [(0.0, 0.0), (0.7, 0.4), (-2.1, 1.3), (3.0, -0.8)] {
        let mut values = PARAMS.to_vec();
        values.extend([("psi", psi), ("beta", beta)]);
        let n = eom.evaluate(&env(&values)).unwrap();
        let (s, c) = f64::sin_cos(beta);
        let bend = rho_a * l.powi(3) / 3.0 + m_p * l * l + j_pt;
        let m11 = j_h + bend * c * c + (rho_j * l + j_px) * s * s;
        let m22 = j_e + bend;
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-13 * want.abs().max(1.0);
        assert!(close(n.mass[0][0], m11), "{} against {m11}", n.mass[0][0]);
        assert!(close(n.mass[1][1], m22), "{} against {m22}", n.mass[1][1]);
        assert!(n.mass[0][1].abs() < 1e-15, "{}", n.mass[0][1]);
        // At rest the right-hand side is the gravity force -dV/dq.
        let torque = -g * c * (rho_a * l * l / 2.0 + m_p * l);
        assert!(n.rhs[0].abs() < 1e-15, "{}", n.rhs[0]);
        assert!(close(n.rhs[1], torque), "{} against {torque}", n.rhs[1]);
        let potential = g * s * (rho_a * l * l / 2.0 + m_p * l);
        assert!(close(n.potential, potential), "{}", n.potential);
    }
}

#[test]
fn the_link_sags_under_gravity_as_the_loaded_cantilever() {
    // Gravity's component across the link, g cos(beta), loads the plane of elevation with the
    // link's weight and the payload's at the tip: w(l) = -g cos(b) (rho_a l^4/(8 ei_w) + m_p l^3
    // / (3 ei_w)), tip slope -g cos(b) (rho_a l^3/(6 ei_w) + m_p l^2/(2 ei_w)). Cubic Hermite
    // elements with consistent loads give the nodal values of Euler-Bernoulli statics exactly,
    // so two elements reproduce them to rounding; nothing loads the lag plane or the twist.
    let eom = derive(2);
    let beta = 0.5;
    let mut values = PARAMS.to_vec();
    values.push(("beta", beta));
    let n = eom.evaluate(&env(&values)).unwrap();
    let names = eom.coordinate_names();
    let elastic: Vec<usize> = (2..names.len()).collect();
    let k = nalgebra::DMatrix::from_fn(elastic.len(), elastic.len(), |i, j| {
        n.stiffness[elastic[i]][elastic[j]]
    });
    let f = nalgebra::DVector::from_iterator(elastic.len(), elastic.iter().map(|&i| n.rhs[i]));
    let q = k.lu().solve(&f).unwrap();
    let at = |name: &str| q[names.iter().position(|n| *n == name).unwrap() - 2];
    let (rho_a, l, m_p, ei_w, g) = (
        param("rho_a"),
        param("l"),
        param("m_p"),
        param("ei_w"),
        param("g"),
    );
    let load = g * beta.cos();
    let tip = -load * (rho_a * l.powi(4) / (8.0 * ei_w) + m_p * l.powi(3) / (3.0 * ei_w));
    let slope = -load * (rho_a * l.powi(3) / (6.0 * ei_w) + m_p * l * l / (2.0 * ei_w));
    // Hermite node 2 is the tip: b3 its deflection, b4 its slope.
    assert!((at("b3") - tip).abs() < 1e-13, "{} against {tip}", at("b3"));
    assert!(
        (at("b4") - slope).abs() < 1e-13,
        "{} against {slope}",
        at("b4")
    );
    for other in ["a1", "a2", "a3", "a4", "c1", "c2"] {
        assert!(at(other).abs() < 1e-15, "{other} = {}", at(other));
    }
}

/// The roots of `f` on `(lo, hi)`, located on a grid of `steps` and refined by bisection.
fn roots(f: impl Fn(f64) -> f64, (lo, hi): (f64, f64), steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let x = |k: usize| lo + (hi - lo) * k as f64 / steps as f64;
    for k in 0..steps {
        let (mut a, mut b) = (x(k), x(k + 1));
        let (fa, fb) = (f(a), f(b));
        // A pole of tan changes sign too; only a true root has small values on both sides.
        if fa * fb > 0.0 || !fa.is_finite() || !fb.is_finite() {
            continue;
        }
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if f(a) * f(m) <= 0.0 {
                b = m;
            } else {
                a = m;
            }
        }
        let root = 0.5 * (a + b);
        if f(root).abs() < 1e-6 * (fa.abs() + fb.abs()) {
            out.push(root);
        }
    }
    out
}

/// `lambda = b L` of the cantilever with a tip mass `mu = m/(rho A L)` and rotary inertia
/// `kappa = J/(rho A L^3)`, `omega = (lambda/L)^2 sqrt(EI/(rho A))`. With `w = C1 (cosh bx - cos
/// bx) + C2 (sinh bx - sin bx)` (clamped at 0), the tip's moment `EI w'' = J omega^2 w'` and
/// shear `EI w''' = -m omega^2 w` (the virtual work of the tip body) give, divided by `EI b^2`
/// and `EI b^3`, the 2 x 2 system whose determinant vanishes; with `kappa = 0` it is twice
/// `1 + cos cosh + mu lambda (cos sinh - sin cosh)`.
fn cantilever_lambdas(mu: f64, kappa: f64, count: usize) -> Vec<f64> {
    let det = |x: f64| {
        let (s, c, sh, ch) = (x.sin(), x.cos(), x.sinh(), x.cosh());
        let k = kappa * x.powi(3);
        let m = mu * x;
        let (a11, a12) = (ch + c - k * (sh + s), sh + s - k * (ch - c));
        let (a21, a22) = (sh - s + m * (ch - c), ch + c + m * (sh - s));
        // Scaled by cosh, which grows as fast as the terms.
        (a11 * a22 - a12 * a21) / (ch * ch)
    };
    let mut found = roots(det, (0.1, 4.0 * count as f64 + 4.0), 4000);
    found.truncate(count);
    assert_eq!(found.len(), count, "{found:?}");
    found
}

/// `lambda = k L` of the shaft clamped at 0 with a tip inertia `J`: `phi = sin(k x)`, the tip's
/// `GJ phi' = J omega^2 phi`, so `lambda tan(lambda) = rho_j L / J`; `omega = (lambda / L)
/// sqrt(GJ / rho_j)`.
fn shaft_lambdas(ratio: f64, count: usize) -> Vec<f64> {
    // One root in each (n pi, n pi + pi/2).
    (0..count)
        .map(|n| {
            let lo = n as f64 * std::f64::consts::PI + 1e-12;
            let hi = lo + std::f64::consts::FRAC_PI_2 - 2e-12;
            let f = |x: f64| x * x.sin() - ratio * x.cos();
            let found = roots(f, (lo, hi), 50);
            assert_eq!(found.len(), 1, "{found:?}");
            found[0]
        })
        .collect()
}

/// The locked arm's frequencies (azimuth and elevation frozen, at rest), each with the field
/// its mode moves: `a` (lag plane), `b` (plane of elevation) or `c` (twist).
fn locked_modes(eom: &EquationsOfMotion, values: &[(&str, f64)]) -> Vec<(char, f64)> {
    let freeze = ["psi".to_string(), "beta".to_string()];
    let modes = small_oscillations(eom, &env(values), &freeze).unwrap();
    modes
        .modes
        .iter()
        .map(|m| {
            let (k, _) = m
                .shape
                .iter()
                .enumerate()
                .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
                .unwrap();
            let field = modes.free[k].chars().next().unwrap();
            let omega = m.omega().expect("locked joints: every mode stable");
            // A mode moves one field only: the fields are uncoupled with the joints locked.
            for (name, x) in modes.free.iter().zip(&m.shape) {
                if !name.starts_with(field) {
                    assert!(x.abs() < 1e-9, "mode at {omega} moves {name}");
                }
            }
            (field, omega)
        })
        .collect()
}

/// Dimensionless data: `rho_a = l = 1`, the payload `mu = 0.5`, `kappa = 0.02`, the two
/// bending rigidities apart, the twist's `rho_j l / j_px = 2`; gravity does not change the
/// frequencies of the uncoupled linear fields (its potential is linear in them).
const LOCKED: [(&str, f64); 13] = [
    ("rho_a", 1.0),
    ("rho_j", 0.01),
    ("ei_v", 1.0),
    ("ei_w", 2.5),
    ("gj", 1.0),
    ("l", 1.0),
    ("j_h", 0.1),
    ("j_e", 0.1),
    ("m_p", 0.5),
    ("j_px", 0.005),
    ("j_pt", 0.02),
    ("g", 9.81),
    ("beta", 0.4),
];

/// Elements per field in the frequency checks: enough that the linear elements of the twist
/// meet a tolerance of a few 1e-3 on its second mode.
const ELEMENTS: usize = 8;

#[test]
fn locked_joints_give_the_cantilever_and_shaft_frequencies_with_the_payload() {
    let eom = derive(ELEMENTS);
    let modes = locked_modes(&eom, &LOCKED);
    let value = |n: &str| LOCKED.iter().find(|(k, _)| *k == n).unwrap().1;
    let h = 1.0 / ELEMENTS as f64;
    let lambdas = cantilever_lambdas(value("m_p"), value("j_pt"), 3);
    for (field, ei) in [('a', value("ei_v")), ('b', value("ei_w"))] {
        let got: Vec<f64> = modes.iter().filter(|m| m.0 == field).map(|m| m.1).collect();
        for (k, lambda) in lambdas.iter().enumerate() {
            let want = lambda * lambda * ei.sqrt();
            let error = (got[k] - want) / want;
            // Conforming elements with the consistent mass bound each frequency from above
            // (Rayleigh-Ritz); the cubic Hermite element's error in omega is about
            // (lambda h)^4 / 1440, so twice that bounds it.
            let bound = 2.0 * (lambda * h).powi(4) / 1440.0;
            assert!(
                (-1e-10..=bound).contains(&error),
                "{field} mode {}: {} against {want} ({error:+.2e}, bound {bound:.1e})",
                k + 1,
                got[k]
            );
        }
    }
    let ratio = value("rho_j") * value("l") / value("j_px");
    let celerity = (value("gj") / value("rho_j")).sqrt();
    let twist: Vec<f64> = modes.iter().filter(|m| m.0 == 'c').map(|m| m.1).collect();
    assert_eq!(twist.len(), ELEMENTS);
    for (k, lambda) in shaft_lambdas(ratio, 3).iter().enumerate() {
        let want = lambda * celerity;
        let error = (twist[k] - want) / want;
        // Linear elements with the consistent mass: omega_h / omega = 1 + (k h)^2 / 24 + ..
        // for the bar's waves, from above; twice the leading term bounds it.
        let bound = (lambda * h).powi(2) / 12.0;
        assert!(
            (-1e-10..=bound).contains(&error),
            "twist mode {}: {} against {want} ({error:+.2e}, bound {bound:.1e})",
            k + 1,
            twist[k]
        );
    }
}

#[test]
fn the_frequency_equations_reduce_to_the_textbook_ones() {
    // Without the payload, 1 + cos cosh = 0: 1.8751, 4.6941, 7.8548; with a tip mass alone
    // (mu = 1) the first root of the quoted form is 1.2479 (Blevins, Table 8-8 gives 1.24792).
    let bare = cantilever_lambdas(0.0, 0.0, 3);
    for (got, want) in bare.iter().zip([1.875_104_07, 4.694_091_13, 7.854_757_44]) {
        assert!((got - want).abs() < 1e-7, "{got} against {want}");
    }
    let quoted = |x: f64| 1.0 + x.cos() * x.cosh() + x * (x.cos() * x.sinh() - x.sin() * x.cosh());
    let tip = cantilever_lambdas(1.0, 0.0, 1)[0];
    assert!(quoted(tip).abs() < 1e-9 * tip.cosh(), "{}", quoted(tip));
    assert!((tip - 1.2479).abs() < 1e-4, "{tip}");
    // A shaft without its tip inertia: lambda = (n + 1/2) pi in the limit of a large ratio.
    let free = shaft_lambdas(1e9, 2);
    assert!(
        (free[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-6,
        "{free:?}"
    );
}
