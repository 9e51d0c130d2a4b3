//! Element Jacobians: the exact derivatives of one generic element (and of the particle on
//! its element, through its local coordinate `s_e`), assembled over the mesh, equal the
//! model's term-by-term Jacobian blocks at random states, at every node and in every element.

use flexlink_codegen::{EquationsOfMotion, Expr};

/// The rotating beam with a sliding particle on `n` elements (exact kinematics), with a hub
/// inertia and a hub spring outside the element integrals and a nonlinear input.
fn beam_particle(n: usize) -> String {
    format!(
        "model mesh; param rho_a; param ei; param l; param m; param g; param j; param k;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let v = dt(p);
         let particle = at(p, x, u);
         let vp = dt(particle);
         kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp) + 1/2*j*theta_dot^2;
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1]
             + 1/2*k*theta^2;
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

fn check(n: usize, states: usize) {
    let eom = EquationsOfMotion::from_source(&beam_particle(n)).expect("model derives");
    let el = eom.elements().expect("element equations");
    let regions = eom.regions().expect("a particle on the mesh");
    let base = eom.jacobian_block();
    let pieces: Vec<_> = (0..n)
        .map(|e| eom.element_jacobian_block(e).expect("an element block"))
        .collect();
    let names = eom.coordinate_names();
    let mut rng = Rng(0x2545_f491_4f6c_dd1d ^ n as u64);
    let mut seen = vec![0usize; n];
    let mut worst = 0.0f64;
    for k in 0..states {
        let mut values: Vec<(String, f64)> = Vec::new();
        for p in eom.parameter_names() {
            values.push((p.to_string(), 0.5 + rng.next()));
        }
        let l = values[2].1;
        for c in eom.time_coordinates() {
            values.push((c.position.to_string(), rng.next() - 0.5));
            values.push((c.velocity.to_string(), 2.0 * rng.next() - 1.0));
            values.push((c.acceleration.to_string(), 10.0 * rng.next() - 5.0));
        }
        for i in eom.input_names() {
            values.push((i.to_string(), rng.next()));
        }
        // On every node in turn, and inside each element.
        let u = if k % 3 == 0 {
            (k / 3 % (n + 1)) as f64 * l / n as f64
        } else {
            l * ((k % n) as f64 + rng.next()) / n as f64
        };
        values.iter_mut().find(|(n, _)| n == "u").expect("u").1 = u;
        let env = |name: &str| values.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        let e = eom.element(regions, &env).expect("on the mesh");
        seen[e] += 1;
        let got = el.assemble_jacobians(&eom, &env).expect("assembles");
        let want = base.evaluate(&env).expect("evaluates");
        let extra = pieces[e].evaluate(&env).expect("evaluates");
        let exprs = |b: &flexlink_codegen::equations::jacobian::JacobianBlock, k: usize| match k {
            0 => b.rhs_position.clone(),
            1 => b.rhs_velocity.clone(),
            2 => b.rhs_input.clone(),
            _ => b.mass_position.clone(),
        };
        for (block, what) in ["dr/dq", "dr/dq'", "dr/du", "(dM/dq) qdd"]
            .iter()
            .enumerate()
        {
            let (be, pe) = (exprs(&base, block), exprs(&pieces[e], block));
            for (i, row) in got[block].iter().enumerate() {
                for (j, g) in row.iter().enumerate() {
                    let w = want[block][i][j] + extra[block][i][j];
                    let s = scale(&be[i][j], &env) + scale(&pe[i][j], &env);
                    let err = (g - w).abs() / s.max(f64::MIN_POSITIVE);
                    worst = worst.max(err);
                    assert!(
                        (g - w).abs() <= 1e-13 * s || (s == 0.0 && *g == 0.0),
                        "N = {n}, {what}[{}][{}]: assembled {g:e}, model {w:e} (scale {s:e}, \
                         u = {u})",
                        names[i],
                        names.get(j).copied().unwrap_or("input")
                    );
                }
            }
        }
    }
    assert!(
        seen.iter().all(|&c| c > 0),
        "every element visited: {seen:?}"
    );
    eprintln!("N = {n}: worst error / scale {worst:e}");
}

#[test]
fn assembled_element_jacobians_equal_the_model_on_one_two_and_eight_elements() {
    for n in [1, 2, 8] {
        check(n, 9 * n + 9);
    }
}
