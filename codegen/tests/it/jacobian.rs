//! Exact derivatives of the equations of motion: closed forms on classical systems, and
//! central finite differences at random states on the beam with a particle (one element and a
//! mesh of three), including the acceleration Jacobian `M^-1 (dr/dq - K - (dM/dq) q'')`.

use flexlink_codegen::equations::jacobian::JacobianBlock;
use flexlink_codegen::{EquationsOfMotion, Expr, Rational};
use nalgebra::{DMatrix, DVector};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap_or_else(|err| panic!("{text}: {err}"))
}

fn derive(source: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(source)
        .unwrap_or_else(|d| panic!("{}", d.render("test.flex", source)))
}

fn matrix(rows: &[&[&str]]) -> Vec<Vec<Expr>> {
    rows.iter()
        .map(|row| row.iter().map(|x| e(x)).collect())
        .collect()
}

#[test]
fn pendulum_with_torque() {
    // m l^2 theta'' = tau - m g l cos(theta) (theta from the horizontal): the stiffness of
    // gravity is m g l sin(theta), the torque enters with unit gain, nothing depends on theta'.
    let eom = derive(
        "model pendulum; param m; param l; param g; coord theta; input tau -> theta;
         kinetic = 1/2*m*dot(dt(rot(theta)*[l, 0]), dt(rot(theta)*[l, 0]));
         potential = m*g*(rot(theta)*[l, 0])[1];",
    );
    let j = eom.jacobian_block();
    assert_eq!(j.rhs_position, matrix(&[&["m*g*l*sin(theta)"]]));
    assert_eq!(j.rhs_velocity, matrix(&[&["0"]]));
    assert_eq!(j.rhs_input, matrix(&[&["1"]]));
    assert_eq!(j.mass_position, matrix(&[&["0"]]));
}

#[test]
fn spring_mass_with_output() {
    let eom = derive(
        "model spring_mass; param m; param k; param c; coord x; input f -> x;
         force x = -c*x_dot;
         kinetic = 1/2*m*x_dot^2; potential = 1/2*k*x^2;
         output power = f*x_dot;
         output stretch = x^2;",
    );
    let j = eom.jacobians();
    // K carries the spring, so r = f - c x' has no position derivative.
    assert_eq!(j.base.rhs_position, matrix(&[&["0"]]));
    assert_eq!(j.base.rhs_velocity, matrix(&[&["-c"]]));
    assert_eq!(j.base.rhs_input, matrix(&[&["1"]]));
    assert!(j.pieces.is_empty());
    assert_eq!(j.outputs.position, matrix(&[&["0"], &["2*x"]]));
    assert_eq!(j.outputs.velocity, matrix(&[&["f"], &["0"]]));
    assert_eq!(j.outputs.input, matrix(&[&["x_dot"], &["0"]]));
}

#[test]
fn rotating_bar_with_sliding_bead() {
    // M = diag(m, I + m u^2): the only configuration-dependent entry is M_22, so
    // (dM/du) q'' has the single entry 2 m u theta'' in row theta, column u.
    let eom = derive(
        "model bead; param i_hub; param m; coord u; coord theta; input f -> u; input tau -> theta;
         let p = rot(theta) * [u, 0];
         kinetic = 1/2*i_hub*theta_dot^2 + 1/2*m*dot(dt(p), dt(p));
         potential = 0;",
    );
    let j = eom.jacobian_block();
    assert_eq!(
        j.mass_position,
        matrix(&[&["0", "0"], &["2*m*u*theta_ddot", "0"]])
    );
    // r = [f + m u theta'^2, tau - 2 m u u' theta'].
    assert_eq!(
        j.rhs_position,
        matrix(&[&["m*theta_dot^2", "0"], &["-2*m*u_dot*theta_dot", "0"]])
    );
    assert_eq!(
        j.rhs_velocity,
        matrix(&[
            &["0", "2*m*u*theta_dot"],
            &["-2*m*u*theta_dot", "-2*m*u*u_dot"]
        ])
    );
    assert_eq!(j.rhs_input, matrix(&[&["1", "0"], &["0", "1"]]));
}

/// A small deterministic generator (the tests stay reproducible without a dependency).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

type Env = std::collections::BTreeMap<String, f64>;

fn random_state(eom: &EquationsOfMotion, rng: &mut Lcg, length: f64, deflection: f64) -> Env {
    let mut env = Env::new();
    for (name, value) in [
        ("rho_a", rng.range(0.3, 2.0)),
        ("ei", rng.range(5.0, 50.0)),
        ("l", length),
        ("m", rng.range(0.05, 1.0)),
        ("g", 9.81),
    ] {
        env.insert(name.into(), value);
    }
    for c in eom.coordinate_names() {
        let q = match c {
            "u" => rng.range(0.05, 0.95) * length,
            "theta" => rng.range(-3.0, 3.0),
            _ => rng.range(-deflection, deflection),
        };
        env.insert(c.into(), q);
        env.insert(format!("{c}_dot"), rng.range(-2.0, 2.0));
    }
    for i in eom.input_names() {
        env.insert(i.into(), rng.range(-1.0, 1.0));
    }
    env
}

/// M, r and the accelerations at `env` through `EquationsOfMotion::evaluate` (which adds the
/// element's terms on a mesh): the route the derivatives are checked against.
fn accelerations(eom: &EquationsOfMotion, env: &Env) -> (DMatrix<f64>, DVector<f64>, DVector<f64>) {
    let num = eom.evaluate(&|n| env.get(n).copied()).unwrap();
    let n = num.rhs.len();
    let m = DMatrix::from_fn(n, n, |i, j| num.mass[i][j]);
    let k = DMatrix::from_fn(n, n, |i, j| num.stiffness[i][j]);
    let q = DVector::from_iterator(n, eom.coordinate_names().iter().map(|c| env[*c]));
    let r = DVector::from_column_slice(&num.rhs);
    let qdd = m.clone().cholesky().unwrap().solve(&(&r - &k * q));
    (m, r, qdd)
}

fn exact_env(env: &Env) -> impl Fn(&str) -> Option<Rational> + '_ {
    |n| env.get(n).and_then(|x| Rational::from_f64(*x))
}

fn to_f64(m: &[Vec<Rational>]) -> DMatrix<f64> {
    DMatrix::from_fn(m.len(), m.first().map_or(0, Vec::len), |i, j| {
        m[i][j].to_f64()
    })
}

/// Central differences of r, M v and q'' in each coordinate, velocity and input against the
/// exact blocks (base plus the element's block). The differences are of `f64` evaluations, whose
/// rounding grows on the outer elements (the local coordinate's offset makes the expanded
/// terms cancel) and is amplified by the solve against the stiff elastic block: 1e-5 of the
/// column's size for the accelerations is what they resolve there; the 1e-10 agreement is
/// checked against an independent derivation in the runtime's tests.
fn check_against_differences(eom: &EquationsOfMotion, env: &Env, label: &str) {
    let blocks: Vec<JacobianBlock> = std::iter::once(eom.jacobian_block())
        .chain(
            eom.element_exact(&exact_env(env))
                .unwrap()
                .and_then(|e| eom.element_jacobian_block(e)),
        )
        .collect();
    let (m0, _, qdd) = accelerations(eom, env);
    let n = qdd.len();
    let mut with_acc = env.clone();
    for (c, a) in eom.coordinate_names().iter().zip(qdd.iter()) {
        with_acc.insert(format!("{c}_ddot"), *a);
    }
    let mut exact = blocks[0].evaluate_exact(&exact_env(&with_acc)).unwrap();
    for b in &blocks[1..] {
        exact.add(&b.evaluate_exact(&exact_env(&with_acc)).unwrap());
    }
    let num = eom.evaluate(&|n| env.get(n).copied()).unwrap();
    let k = DMatrix::from_fn(n, n, |i, j| num.stiffness[i][j]);
    let dr_dq = to_f64(&exact.rhs_position);
    let dr_dv = to_f64(&exact.rhs_velocity);
    let dr_du = to_f64(&exact.rhs_input);
    let dm_qdd = to_f64(&exact.mass_position);
    let minv = m0.clone().try_inverse().unwrap();
    let dqdd_dq = &minv * (&dr_dq - &k - &dm_qdd);
    let dqdd_dv = &minv * &dr_dv;

    let coords = eom.coordinate_names();
    let mut columns: Vec<(String, usize, char)> = Vec::new();
    for (j, c) in coords.iter().enumerate() {
        columns.push((c.to_string(), j, 'q'));
        columns.push((format!("{c}_dot"), j, 'v'));
    }
    for (j, u) in eom.input_names().iter().enumerate() {
        columns.push((u.to_string(), j, 'u'));
    }
    for (symbol, j, kind) in columns {
        let x0 = env[&symbol];
        // r is quadratic in the velocities and linear in the inputs, so a wide step is exact
        // there and keeps rounding small against the large elastic accelerations.
        let h = match kind {
            'q' => 1e-3 * x0.abs().max(0.1),
            'v' => 0.1,
            _ => 1.0,
        };
        let at = |x: f64| {
            let mut s = env.clone();
            s.insert(symbol.clone(), x);
            accelerations(eom, &s)
        };
        // Central differences at h and h/2, extrapolated: error O(h^4).
        let central = |h: f64| {
            let (mp, rp, ap) = at(x0 + h);
            let (mm, rm, am) = at(x0 - h);
            (
                (&mp - &mm) / (2.0 * h),
                (&rp - &rm) / (2.0 * h),
                (&ap - &am) / (2.0 * h),
            )
        };
        let (dm1, dr1, da1) = central(h);
        let (dm2, dr2, da2) = central(h / 2.0);
        let extrapolate = |a: DMatrix<f64>, b: DMatrix<f64>| (b * 4.0 - a) / 3.0;
        let (dm_full, dr, da) = (
            extrapolate(dm1, dm2),
            extrapolate(
                DMatrix::from_column_slice(n, 1, dr1.as_slice()),
                DMatrix::from_column_slice(n, 1, dr2.as_slice()),
            ),
            extrapolate(
                DMatrix::from_column_slice(n, 1, da1.as_slice()),
                DMatrix::from_column_slice(n, 1, da2.as_slice()),
            ),
        );
        let (exact_dr, exact_da) = match kind {
            'q' => {
                let dm = &dm_full * &qdd;
                for i in 0..n {
                    let scale = dm.amax().max(dm_qdd.amax()).max(1e-3);
                    assert!(
                        (dm[i] - dm_qdd[(i, j)]).abs() <= 1e-6 * scale,
                        "{label}: (dM/d{symbol}) q''[{i}] = {} vs difference {}",
                        dm_qdd[(i, j)],
                        dm[i]
                    );
                }
                (dr_dq.column(j).into_owned(), dqdd_dq.column(j).into_owned())
            }
            'v' => (dr_dv.column(j).into_owned(), dqdd_dv.column(j).into_owned()),
            _ => {
                let col = dr_du.column(j).into_owned();
                let acc = &minv * &col;
                (col, acc)
            }
        };
        let (sr, sa) = (dr.amax().max(1e-3), da.amax().max(1e-3));
        for i in 0..n {
            assert!(
                (dr[i] - exact_dr[i]).abs() <= 1e-6 * sr,
                "{label}: dr[{i}]/d{symbol} = {} vs difference {}",
                exact_dr[i],
                dr[i]
            );
            assert!(
                (da[i] - exact_da[i]).abs() <= 1e-5 * sa,
                "{label}: dq''[{i}]/d{symbol} = {} vs difference {}",
                exact_da[i],
                da[i]
            );
        }
    }
}

fn model_file(name: &str) -> EquationsOfMotion {
    let path = format!("{}/../model/{name}", env!("CARGO_MANIFEST_DIR"));
    derive(&std::fs::read_to_string(path).expect("model file"))
}

#[test]
fn beam_particle_against_finite_differences() {
    let eom = model_file("beam_particle.flex");
    let mut rng = Lcg(14);
    for case in 0..6 {
        let env = random_state(&eom, &mut rng, 1.3, 0.1);
        check_against_differences(&eom, &env, &format!("beam_particle state {case}"));
    }
}

#[test]
fn mesh_of_three_elements_against_finite_differences() {
    let eom = derive(
        "model mesh; param rho_a; param ei; param l; param m; param g;
         space x in 0..l elements 3;
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let v = dt(p);
         let particle = at(p, x, u);
         kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(dt(particle), dt(particle));
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];",
    );
    let mut rng = Lcg(3);
    let mut seen = std::collections::BTreeSet::new();
    for case in 0..6 {
        let mut env = random_state(&eom, &mut rng, 0.9, 0.01);
        // Keep the particle away from the nodes (one-sided derivatives there).
        let element = case % 3;
        env.insert("u".into(), 0.3 * (element as f64 + rng.range(0.1, 0.9)));
        let chosen = eom.element_exact(&exact_env(&env)).unwrap().unwrap();
        assert_eq!(chosen, element);
        seen.insert(chosen);
        check_against_differences(&eom, &env, &format!("mesh element {element}"));
    }
    assert_eq!(seen.len(), 3);
    let all = eom.jacobians();
    assert_eq!(all.pieces.len(), 3);
    assert!(eom.element_jacobian_block(3).is_none());
}
