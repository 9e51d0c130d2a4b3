//! Beams of several Hermite elements (`space x in 0..l elements N; field w = hermite(x, q);`)
//! with a particle that travels across elements.

use flexlink_codegen::{EquationsOfMotion, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap()
}

/// The rotating beam with a sliding particle on `n` elements, seed or exact kinematics.
fn beam_particle(n: usize, exact: bool) -> String {
    let particle_velocity = if exact {
        "dt(particle)"
    } else {
        "at(v, x, u) + rot(theta) * [u_dot, 0]"
    };
    format!(
        "model mesh; param rho_a; param ei; param l; param m; param g;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         coord u; coord theta; input tau -> theta; input f -> u;
         let p = rot(theta) * [x, w];
         let v = dt(p);
         let particle = at(p, x, u);
         let vp = {particle_velocity};
         kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp);
         potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
         output tip = at(w, x, l);"
    )
}

fn derive(text: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("mesh.flex", text)))
}

fn total_mass(eom: &EquationsOfMotion, element: usize) -> Vec<Vec<Expr>> {
    let piece = &eom.regions().unwrap().pieces[element];
    eom.mass
        .iter()
        .zip(&piece.mass)
        .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x + y).collect())
        .collect()
}

fn total_rhs(eom: &EquationsOfMotion, element: usize) -> Vec<Expr> {
    let piece = &eom.regions().unwrap().pieces[element];
    eom.rhs.iter().zip(&piece.rhs).map(|(a, b)| a + b).collect()
}

#[test]
fn one_element_mesh_is_the_hand_written_model() {
    for (exact, file) in [
        (false, "beam_particle_seed.flex"),
        (true, "beam_particle.flex"),
    ] {
        let mesh = derive(&beam_particle(1, exact));
        let text =
            std::fs::read_to_string(format!("{}/../model/{file}", env!("CARGO_MANIFEST_DIR")))
                .unwrap();
        let reference = derive(&text);
        assert_eq!(mesh.coordinate_names(), ["q1", "q2", "u", "theta"]);
        assert_eq!(total_mass(&mesh, 0), reference.mass, "{file}");
        assert_eq!(total_rhs(&mesh, 0), reference.rhs, "{file}");
        assert_eq!(mesh.stiffness, reference.stiffness);
    }
}

#[test]
fn node_coordinates_and_element_selection() {
    let eom = derive(&beam_particle(3, false));
    assert_eq!(
        eom.coordinate_names(),
        ["q1", "q2", "q3", "q4", "q5", "q6", "u", "theta"]
    );
    let regions = eom.regions().unwrap();
    assert_eq!(regions.breaks, vec![e("0"), e("1/3*l"), e("2/3*l"), e("l")]);
    assert_eq!(regions.coordinate, 6);
    // The tip output is the last node's deflection.
    assert_eq!(eom.outputs[0].1, e("q5"));
    let env = |u: f64| {
        move |n: &str| {
            if n == "u" {
                Some(u)
            } else if n == "l" {
                Some(1.5)
            } else {
                Some(0.3)
            }
        }
    };
    assert_eq!(eom.element(regions, &env(0.1)).unwrap(), 0);
    assert_eq!(eom.element(regions, &env(0.5)).unwrap(), 0);
    assert_eq!(eom.element(regions, &env(0.51)).unwrap(), 1);
    assert_eq!(eom.element(regions, &env(1.5)).unwrap(), 2);
    let err = eom.element(regions, &env(1.6)).unwrap_err().to_string();
    assert!(
        err.contains("`u` = 1.6 lies outside the mesh [0, 1.5]"),
        "{err}"
    );
    assert!(eom.evaluate(&env(-0.1)).is_err());
}

/// At a node both neighbouring elements describe the same particle: with the seed's kinematics
/// (velocity from w and its rate, slope only through the gravity and Coriolis terms) M and r
/// agree exactly; with the exact kinematics M agrees and r jumps only by the curvature term
/// `m w'(u) [w''(u)] u'^2`, since Hermite elements are C1, not C2.
#[test]
#[allow(clippy::needless_range_loop)]
fn equations_are_continuous_across_nodes() {
    for exact in [false, true] {
        let eom = derive(&beam_particle(4, exact));
        let breaks = &eom.regions().unwrap().breaks;
        for k in 1..4 {
            let at = |x: &Expr| x.subs("u", &breaks[k]).unwrap();
            let (left, right) = (total_mass(&eom, k - 1), total_mass(&eom, k));
            for i in 0..left.len() {
                for j in 0..left.len() {
                    assert_eq!(
                        at(&left[i][j]),
                        at(&right[i][j]),
                        "m{i}{j} at node {k}, exact {exact}"
                    );
                }
            }
            let (left, right) = (total_rhs(&eom, k - 1), total_rhs(&eom, k));
            for i in 0..left.len() {
                let jump = &at(&left[i]) - &at(&right[i]);
                if exact {
                    let rest = jump.filter_terms(|m| m.degree_in("u_dot") != 2);
                    assert!(rest.is_zero(), "r{i} at node {k}: jump {jump}");
                } else {
                    assert!(jump.is_zero(), "r{i} at node {k}: jump {jump}");
                }
            }
        }
    }
}

/// Hermite elements reproduce the cantilever's static tip deflection exactly on any mesh.
#[test]
fn cantilever_tip_deflection_on_several_elements() {
    for n in [1usize, 2, 3, 5] {
        let text = format!(
            "model cantilever; param rho_a; param ei; param l; param g; param p;
             space x in 0..l elements {n};
             field w = hermite(x, q);
             kinetic = integral(1/2*rho_a*dt(w)^2);
             potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*w) + p*at(w, x, l);"
        );
        let eom = derive(&text);
        // K q = r at rest, solved numerically at two parameter sets against the closed forms
        // rho_a g l^4 / (8 ei) (own weight) and p l^3 / (3 ei) (tip load).
        for (rho_a, ei, l, g, p) in [(0.5, 20.0, 1.0, 9.81, 0.0), (2.0, 3.0, 0.7, 0.0, 1.5)] {
            let env = |name: &str| match name {
                "rho_a" => Some(rho_a),
                "ei" => Some(ei),
                "l" => Some(l),
                "g" => Some(g),
                "p" => Some(p),
                _ => Some(0.0),
            };
            let numeric = eom.evaluate(&env).unwrap();
            let dim = numeric.rhs.len();
            let k = nalgebra::DMatrix::from_fn(dim, dim, |i, j| numeric.stiffness[i][j]);
            let q = k
                .lu()
                .solve(&nalgebra::DVector::from_column_slice(&numeric.rhs))
                .unwrap();
            let tip = q[dim - 2];
            let expected = -rho_a * g * l.powi(4) / (8.0 * ei) - p * l.powi(3) / (3.0 * ei);
            assert!(
                (tip - expected).abs() <= 1e-12 * expected.abs(),
                "n = {n}: {tip} vs {expected}"
            );
        }
    }
}

#[test]
fn mesh_errors_are_reported() {
    let bad = "model bad; param l; coord u; space x in 0..l; field w = hermite(x, q);
               kinetic = 1/2*u_dot^2; potential = 0;";
    let err = EquationsOfMotion::from_source(bad)
        .unwrap_err()
        .render("bad.flex", bad);
    assert!(err.contains("field `w` needs a mesh"), "{err}");
    let bad = "model bad; param l; coord u; space x in 0..l elements 2; field w = hermite(x, q);
               kinetic = 1/2*u_dot^2 + at(w, x, l/3); potential = 0;";
    let err = EquationsOfMotion::from_source(bad)
        .unwrap_err()
        .render("bad.flex", bad);
    assert!(
        err.contains("cannot tell which element holds `x = 1/3*l`"),
        "{err}"
    );
    let bad = "model bad; param l; coord u; space x in 0..l elements 2; field w = hermite(x, q);
               kinetic = 1/2*u_dot^2 + w; potential = 0;";
    let err = EquationsOfMotion::from_source(bad)
        .unwrap_err()
        .render("bad.flex", bad);
    assert!(err.contains("still depends on the element of `x`"), "{err}");
}

#[test]
#[ignore = "timing report: cargo test --release -p flexlink-codegen --test it mesh:: -- --ignored --nocapture"]
fn derivation_time_by_mesh_size() {
    for n in [1usize, 2, 4, 8, 16, 32, 64] {
        let text = beam_particle(n, true);
        let start = std::time::Instant::now();
        let eom = derive(&text);
        let terms: usize = eom
            .mass
            .iter()
            .flatten()
            .chain(&eom.rhs)
            .map(|e| e.len())
            .sum();
        println!(
            "N = {n:2}: {:8.2} ms, {terms} base terms",
            start.elapsed().as_secs_f64() * 1e3
        );
    }
}
