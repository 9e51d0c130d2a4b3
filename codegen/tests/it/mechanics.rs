//! The Euler-Lagrange derivation checked exactly: classical systems, the seed's beam with a
//! moving particle entry by entry against hand derivations, cantilever statics, and the energy
//! balance identity.

use flexlink_codegen::{EquationsOfMotion, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap_or_else(|err| panic!("{text}: {err}"))
}

fn derive(source: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(source)
        .unwrap_or_else(|d| panic!("{}", d.render("test.flex", source)))
}

fn model_file(name: &str) -> EquationsOfMotion {
    let path = format!("{}/../model/{name}", env!("CARGO_MANIFEST_DIR"));
    derive(&std::fs::read_to_string(path).expect("model file"))
}

#[test]
fn simple_pendulum() {
    // A point mass on a massless rod: m l^2 theta'' = -m g l sin(theta).
    let eom = derive(
        "model pendulum; param m; param l; param g; coord theta;
         kinetic = 1/2*m*dot(dt(rot(theta)*[l, 0]), dt(rot(theta)*[l, 0]));
         potential = m*g*(rot(theta)*[l, 0])[1];",
    );
    assert_eq!(eom.mass, vec![vec![e("m*l^2")]]);
    assert_eq!(eom.stiffness, vec![vec![e("0")]]);
    assert_eq!(eom.rhs, vec![e("-m*g*l*cos(theta)")]);
}

#[test]
fn spring_mass() {
    let eom = derive(
        "model spring_mass; param m; param k; coord x; input f -> x;
         kinetic = 1/2*m*x_dot^2; potential = 1/2*k*x^2;",
    );
    assert_eq!(eom.mass, vec![vec![e("m")]]);
    assert_eq!(eom.stiffness, vec![vec![e("k")]]);
    assert_eq!(eom.rhs, vec![e("f")]);
}

#[test]
fn rigid_rotating_bar_with_sliding_bead() {
    // (I + m u^2) theta'' + 2 m u u' theta' = tau and m u'' - m u theta'^2 = f.
    let eom = derive(
        "model bead; param i_hub; param m; coord u; coord theta; input f -> u; input tau -> theta;
         let p = rot(theta) * [u, 0];
         kinetic = 1/2*i_hub*theta_dot^2 + 1/2*m*dot(dt(p), dt(p));
         potential = 0;",
    );
    assert_eq!(
        eom.mass,
        vec![vec![e("m"), e("0")], vec![e("0"), e("i_hub + m*u^2")]]
    );
    assert_eq!(
        eom.rhs,
        vec![e("f + m*u*theta_dot^2"), e("tau - 2*m*u*u_dot*theta_dot")]
    );
}

/// Hand derivation of the seed-kinematics entries: the particle at `u` contributes
/// `m N_i(u) N_j(u)` to the elastic block and `m u N_i(u)` to the coupling with theta.
#[test]
fn seed_mass_matrix_entries() {
    let eom = model_file("beam_particle_seed.flex");
    let n1 = e("3*u^2/l^2 - 2*u^3/l^3");
    let n2 = e("u^3/l^2 - u^2/l");
    let m = e("m");
    let u = e("u");
    let w = &(&n1 * &e("q1")) + &(&n2 * &e("q2"));
    let expect = |row: usize, col: usize, value: Expr| {
        assert_eq!(eom.mass[row][col], value, "m{}{}", row + 1, col + 1)
    };
    expect(0, 0, &e("13/35*rho_a*l") + &(&m * &(&n1 * &n1)));
    expect(0, 1, &e("-11/210*rho_a*l^2") + &(&m * &(&n1 * &n2)));
    expect(0, 2, e("0"));
    expect(0, 3, &e("7/20*rho_a*l^2") + &(&m * &(&u * &n1)));
    expect(1, 1, &e("1/105*rho_a*l^3") + &(&m * &(&n2 * &n2)));
    expect(1, 2, e("0"));
    expect(1, 3, &e("-1/20*rho_a*l^3") + &(&m * &(&u * &n2)));
    expect(2, 2, e("m"));
    expect(2, 3, -&(&m * &w));
    let beam_inertia = e("1/3*rho_a*l^3 + 1/105*rho_a*l*(39*q1^2 - 11*l*q1*q2 + l^2*q2^2)");
    expect(3, 3, &beam_inertia + &(&m * &(&(&u * &u) + &(&w * &w))));
    for i in 0..4 {
        for j in 0..4 {
            assert_eq!(eom.mass[i][j], eom.mass[j][i]);
        }
    }
    // The printed polynomial forms of the seed (after fixing its typos) are the same expressions.
    assert_eq!(
        eom.mass[0][0],
        e("13/35*rho_a*l + m*(9*u^4/l^4 - 12*u^5/l^5 + 4*u^6/l^6)")
    );
    assert_eq!(eom.mass[1][3], e("-1/20*rho_a*l^3 + m*(-u^3/l + u^4/l^2)"));
}

#[test]
fn stiffness_is_the_hermite_element_stiffness() {
    for file in ["beam_particle.flex", "beam_particle_seed.flex"] {
        let k = model_file(file).stiffness;
        assert_eq!(k[0][0], e("12*ei/l^3"), "{file}");
        assert_eq!(k[0][1], e("-6*ei/l^2"));
        assert_eq!(k[1][1], e("4*ei/l"));
        let zero = (0..4)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .filter(|&(i, j)| i >= 2 || j >= 2);
        for (i, j) in zero {
            assert!(k[i][j].is_zero(), "k{}{} = {}", i + 1, j + 1, k[i][j]);
        }
    }
}

#[test]
fn gravity_terms_of_the_rhs() {
    // Gravity's generalized forces -dV_g/dq with V_g = int rho_a g P_y dx + m g P_y(u).
    let eom = model_file("beam_particle_seed.flex");
    let gravity = |i: usize| eom.rhs[i].filter_terms(|m| m.mentions("g"));
    assert_eq!(
        gravity(0),
        e("-g*cos(theta)*(1/2*rho_a*l + m*(3*u^2/l^2 - 2*u^3/l^3))")
    );
    assert_eq!(
        gravity(1),
        e("-g*cos(theta)*(-1/12*rho_a*l^2 + m*(-u^2/l + u^3/l^2))")
    );
    assert_eq!(
        gravity(2),
        e("-m*g*(sin(theta) + cos(theta)*((6*u/l^2 - 6*u^2/l^3)*q1 + (-2*u/l + 3*u^2/l^2)*q2))")
    );
    assert_eq!(
        gravity(3),
        e(
            "-1/12*rho_a*l*g*(6*l*cos(theta) + (-6*q1 + l*q2)*sin(theta))
           - m*g*(u*cos(theta) - ((3*u^2/l^2 - 2*u^3/l^3)*q1 + (u^3/l^2 - u^2/l)*q2)*sin(theta))"
        )
    );
}

/// The exact kinematics add the convective velocity `w'(u) u'` to the particle.
#[test]
fn exact_kinematics_couple_the_sliding_coordinate() {
    let eom = model_file("beam_particle.flex");
    let n1 = e("3*u^2/l^2 - 2*u^3/l^3");
    let n2 = e("u^3/l^2 - u^2/l");
    let slope = &(&n1.diff("u") * &e("q1")) + &(&n2.diff("u") * &e("q2"));
    let w = &(&n1 * &e("q1")) + &(&n2 * &e("q2"));
    let m = e("m");
    assert_eq!(eom.mass[0][2], &m * &(&n1 * &slope));
    assert_eq!(eom.mass[1][2], &m * &(&n2 * &slope));
    assert_eq!(eom.mass[2][2], &m * &(&e("1") + &(&slope * &slope)));
    assert_eq!(eom.mass[2][3], &m * &(&(&e("u") * &slope) - &w));
    let seed = model_file("beam_particle_seed.flex");
    for (i, j) in [(0, 0), (0, 1), (0, 3), (1, 1), (1, 3), (3, 3)] {
        assert_eq!(
            eom.mass[i][j],
            seed.mass[i][j],
            "m{}{} must not depend on the convective term",
            i + 1,
            j + 1
        );
    }
}

/// Cramer's rule on the elastic block: the determinant is a monomial, so the solve is exact.
fn static_deflection(eom: &EquationsOfMotion, load: [Expr; 2]) -> Expr {
    let k = &eom.stiffness;
    let det = &(&k[0][0] * &k[1][1]) - &(&k[0][1] * &k[1][0]);
    (&(&load[0] * &k[1][1]) - &(&k[0][1] * &load[1]))
        .div(&det)
        .unwrap()
}

#[test]
fn cantilever_static_tip_deflection_under_gravity() {
    // Cubic Hermite elements reproduce the uniform-load cantilever exactly at the nodes.
    let eom = model_file("beam_particle_seed.flex");
    let at_rest = |i: usize| {
        let r = &eom.rhs[i];
        let r = ["m", "theta", "q1", "q2"]
            .iter()
            .fold(r.clone(), |acc, s| acc.subs(s, &e("0")).unwrap());
        ["q1_dot", "q2_dot", "u_dot", "theta_dot"]
            .iter()
            .fold(r, |acc, s| acc.subs(s, &e("0")).unwrap())
    };
    let tip = static_deflection(&eom, [at_rest(0), at_rest(1)]);
    assert_eq!(tip, e("-rho_a*g*l^4/(8*ei)"));
}

#[test]
fn cantilever_static_tip_deflection_under_a_tip_load() {
    let eom = derive(
        "model cantilever; param ei; param l; param p; coord q1; coord q2;
         space x in 0..l;
         let w = (3*(x/l)^2 - 2*(x/l)^3)*q1 + l*((x/l)^3 - (x/l)^2)*q2;
         kinetic = 0; potential = integral(1/2*ei*d(w, x, 2)^2);
         force q1 = -p;",
    );
    let tip = static_deflection(&eom, [eom.rhs[0].clone(), eom.rhs[1].clone()]);
    assert_eq!(tip, e("-p*l^3/(3*ei)"));
}

/// For scleronomic systems `d(T + V)/dt = sum_i q_i' (residual_i + Q_i)` holds identically in the
/// accelerations, where `residual = M q'' + K q - r`: the inputs' power is the only source.
#[test]
fn energy_balance_is_an_identity() {
    for file in ["beam_particle.flex", "beam_particle_seed.flex"] {
        let eom = model_file(file);
        let coords = eom.time_coordinates();
        let energy = &eom.kinetic + &eom.potential;
        let power: Expr = eom
            .residual()
            .iter()
            .zip(&eom.forces)
            .zip(&coords)
            .map(|((res, q), c)| &(res + q) * &Expr::symbol(&c.velocity))
            .sum();
        assert_eq!(energy.time_derivative(&coords), power, "{file}");
    }
}

/// The seed's note (a): dropping every term of second order in the elastic coordinates.
#[test]
fn truncation_drops_second_order_elastic_terms_from_the_equations() {
    let path = format!(
        "{}/../model/beam_particle_seed.flex",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap() + "truncate q1, q2 above 1;\n";
    let truncated = derive(&text);
    let full = model_file("beam_particle_seed.flex");
    let small = ["q1", "q2"];
    assert_eq!(truncated.mass[3][3], e("1/3*rho_a*l^3 + m*u^2"));
    for i in 0..4 {
        assert_eq!(truncated.rhs[i], full.rhs[i].truncate(&small, 1));
        for j in 0..4 {
            assert_eq!(truncated.mass[i][j], full.mass[i][j].truncate(&small, 1));
        }
    }
    // The energies themselves are kept whole.
    assert_eq!(truncated.kinetic, full.kinetic);
}

#[test]
fn double_pendulum_with_a_relative_joint_angle() {
    // Point masses at the ends of two massless rods; `theta2` is measured from rod 1, so rod 2
    // points along `theta1 + theta2`: M11 = m1 l1^2 + m2 (l1^2 + l2^2 + 2 l1 l2 cos theta2),
    // M12 = m2 (l2^2 + l1 l2 cos theta2), M22 = m2 l2^2.
    let eom = derive(
        "model double_pendulum; param m1; param m2; param l1; param l2; param g;
         coord theta1; coord theta2;
         let p1 = rot(theta1) * [l1, 0];
         let p2 = p1 + rot(theta1 + theta2) * [l2, 0];
         kinetic = 1/2*m1*dot(dt(p1), dt(p1)) + 1/2*m2*dot(dt(p2), dt(p2));
         potential = m1*g*p1[1] + m2*g*p2[1];",
    );
    assert_eq!(
        eom.mass,
        vec![
            vec![
                e("m1*l1^2 + m2*l1^2 + m2*l2^2 + 2*m2*l1*l2*cos(theta2)"),
                e("m2*l2^2 + m2*l1*l2*cos(theta2)"),
            ],
            vec![e("m2*l2^2 + m2*l1*l2*cos(theta2)"), e("m2*l2^2")],
        ]
    );
    // Gravity on rod 2 acts through cos(theta1 + theta2), expanded exactly.
    let g2 = e("-m2*g*l2*(cos(theta1)*cos(theta2) - sin(theta1)*sin(theta2))");
    let coriolis2 = e("-m2*l1*l2*sin(theta2)*theta1_dot^2");
    assert_eq!(eom.rhs[1], &g2 + &coriolis2);
}
