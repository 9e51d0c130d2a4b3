//! Element equations: the terms of one generic element, derived once and assembled over the
//! mesh, equal the model's term-by-term equations (the reference) at random states, at every
//! node and in every element.

use flexlink_codegen::{EquationsOfMotion, Expr};

/// The rotating beam with a sliding particle on `n` elements (exact kinematics), with a hub
/// inertia outside the element integrals.
fn beam_particle(n: usize, hub: bool) -> String {
    let hub = if hub { " + 1/2*j*theta_dot^2" } else { "" };
    format!(
        "model mesh; param rho_a; param ei; param l; param m; param g; param j;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let v = dt(p);
         let particle = at(p, x, u);
         let vp = dt(particle);
         kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp){hub};
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
         output tip = at(w, x, l);"
    )
}

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The sum of the absolute values of the terms of `e`: the scale of its rounding errors.
fn scale(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
    e.terms()
        .map(|(m, c)| {
            Expr::monomial(m.clone(), c.clone())
                .eval(env)
                .unwrap_or(f64::NAN)
                .abs()
        })
        .sum()
}

fn check(n: usize, hub: bool, states: usize) {
    let text = beam_particle(n, hub);
    let eom = EquationsOfMotion::from_source(&text).expect("model derives");
    let el = eom.elements().expect("the model has element equations");
    assert_eq!(el.elements, n);
    let names = eom.coordinate_names();
    let regions = eom.regions().expect("a particle on the mesh");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ n as u64);
    let mut seen = vec![0usize; n];
    for k in 0..states {
        let mut values: Vec<(String, f64)> = Vec::new();
        for p in eom.parameter_names() {
            values.push((p.to_string(), 0.5 + rng.next()));
        }
        let l = values[2].1;
        for c in eom.time_coordinates() {
            values.push((c.position.to_string(), rng.next() - 0.5));
            values.push((c.velocity.to_string(), 2.0 * rng.next() - 1.0));
        }
        for i in eom.input_names() {
            values.push((i.to_string(), rng.next()));
        }
        // Inside each element in turn, and on every node.
        let u = if k % 3 == 0 {
            (k / 3 % (n + 1)) as f64 * l / n as f64
        } else {
            l * ((k % n) as f64 + rng.next()) / n as f64
        };
        values.iter_mut().find(|(n, _)| n == "u").expect("u").1 = u;
        let env = |name: &str| values.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        let e = eom.element(regions, &env).expect("on the mesh");
        seen[e] += 1;
        let piece = &regions.pieces[e];
        let got = el.assemble(&names, &env).expect("assembles");
        let want = eom.evaluate(&env).expect("evaluates");
        let sizes = el
            .assemble_by(&names, &env, &|e, env| Ok(scale(e, env)))
            .expect("assembles");
        let close = |what: String, got: f64, want: f64, s: f64| {
            assert!(
                (got - want).abs() <= 1e-13 * s.max(f64::MIN_POSITIVE),
                "N = {n}, {what}: {got} vs {want} (scale {s}, u = {u})"
            );
        };
        for i in 0..names.len() {
            for j in 0..names.len() {
                let s = scale(&eom.mass[i][j], &env)
                    + scale(&piece.mass[i][j], &env)
                    + sizes.mass[i][j];
                close(format!("M[{i}][{j}]"), got.mass[i][j], want.mass[i][j], s);
                let s = scale(&eom.stiffness[i][j], &env) + sizes.stiffness[i][j];
                close(
                    format!("K[{i}][{j}]"),
                    got.stiffness[i][j],
                    want.stiffness[i][j],
                    s,
                );
            }
            let s = scale(&eom.rhs[i], &env) + scale(&piece.rhs[i], &env) + sizes.rhs[i];
            close(format!("r[{i}]"), got.rhs[i], want.rhs[i], s);
        }
        let s = scale(&eom.kinetic, &env) + scale(&piece.kinetic, &env) + sizes.kinetic;
        close("T".into(), got.kinetic, want.kinetic, s);
        let s = scale(&eom.potential, &env) + scale(&piece.potential, &env) + sizes.potential;
        close("V".into(), got.potential, want.potential, s);
    }
    assert!(
        seen.iter().all(|&c| c > 0),
        "every element visited: {seen:?}"
    );
}

#[test]
fn assembled_element_terms_equal_the_model_on_one_two_three_and_eight_elements() {
    for (n, hub) in [(1, false), (2, true), (3, false), (8, true)] {
        check(n, hub, 12 * n + 12);
    }
}

#[test]
fn assembled_element_terms_equal_the_model_on_sixty_four_elements() {
    check(64, false, 200);
}

#[test]
fn the_element_terms_do_not_depend_on_the_number_of_elements() {
    let a = EquationsOfMotion::from_source(&beam_particle(2, false)).expect("derives");
    let b = EquationsOfMotion::from_source(&beam_particle(64, false)).expect("derives");
    let (a, b) = (
        a.elements().expect("elements"),
        b.elements().expect("elements"),
    );
    assert_eq!(a.beam, b.beam);
    assert_eq!(a.particle, b.particle);
    assert_ne!(a.step, b.step);
}
