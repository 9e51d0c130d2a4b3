//! Motion in space: `rot_x`, `rot_y`, `rot_z` (3 x 3 rotations), `cross` and 3-vectors,
//! checked as exact identities and on the spherical pendulum.

use flexlink_codegen::{EquationsOfMotion, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap()
}

fn derive(text: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("space.flex", text)))
}

/// The outputs of a model of two angles `a`, `b` and the lets in `defs`, in order.
fn outputs(defs: &str, outputs: &[&str]) -> Vec<Expr> {
    let items: String = outputs
        .iter()
        .enumerate()
        .map(|(k, o)| format!("output o{k} = {o};\n"))
        .collect();
    let eom = derive(&format!(
        "model space; coord a; coord b; coord c;
         kinetic = 1/2*a_dot^2 + 1/2*b_dot^2 + 1/2*c_dot^2;
         {defs}
         {items}"
    ));
    eom.outputs.into_iter().map(|(_, v)| v).collect()
}

#[test]
fn rotations_about_each_axis_compose_and_are_orthogonal() {
    for axis in ["rot_x", "rot_y", "rot_z"] {
        let defs = format!(
            "let r = {axis}(a); let s = {axis}(b); let t = {axis}(a + b);
             let e0 = [1, 0, 0]; let e1 = [0, 1, 0]; let e2 = [0, 0, 1];"
        );
        let mut checks = Vec::new();
        for i in 0..3 {
            for k in 0..3 {
                // R(a) R(b) = R(a + b), column by column.
                checks.push(format!("(r*(s*e{i}))[{k}] - (t*e{i})[{k}]"));
                checks.push(format!("((r*s)*e{i})[{k}] - (t*e{i})[{k}]"));
            }
            for j in 0..3 {
                let delta = if i == j { "1" } else { "0" };
                // Columns of a rotation are orthonormal.
                checks.push(format!("dot(r*e{i}, r*e{j}) - {delta}"));
            }
        }
        // Right-handed: the first column crossed with the second is the third.
        for k in 0..3 {
            checks.push(format!("cross(r*e0, r*e1)[{k}] - (r*e2)[{k}]"));
        }
        let refs: Vec<&str> = checks.iter().map(String::as_str).collect();
        for (value, check) in outputs(&defs, &refs).iter().zip(&checks) {
            assert!(value.is_zero(), "{axis}: {check} = {value}");
        }
    }
}

#[test]
fn each_rotation_turns_the_axes_the_right_way() {
    let got = outputs(
        "",
        &[
            "(rot_z(a)*[1, 0, 0])[1]",
            "(rot_x(a)*[0, 1, 0])[2]",
            "(rot_y(a)*[0, 0, 1])[0]",
            "(rot_z(a)*[0, 0, 1])[2]",
            "(rot_z(a)*[1, 2, 0])[0] - (rot(a)*[1, 2])[0]",
            "(rot_z(a)*[1, 2, 0])[1] - (rot(a)*[1, 2])[1]",
        ],
    );
    assert_eq!(got[0], e("sin(a)"));
    assert_eq!(got[1], e("sin(a)"));
    assert_eq!(got[2], e("sin(a)"));
    assert_eq!(got[3], e("1"));
    assert!(got[4].is_zero() && got[5].is_zero());
}

#[test]
fn cross_products_are_exact() {
    let defs = "let u = [a, b, c]; let v = [b^2, c - a, 2*a*b]; let w = [1, a, c^2];
                let r = rot_x(a)*rot_z(b);";
    let got = outputs(
        defs,
        &[
            // Perpendicular to both factors.
            "dot(cross(u, v), u)",
            "dot(cross(u, v), v)",
            // Lagrange's identity.
            "dot(cross(u, v), cross(u, v)) - (dot(u, u)*dot(v, v) - dot(u, v)^2)",
            // Antisymmetric, and the triple product is cyclic.
            "(cross(u, v) + cross(v, u))[1]",
            "dot(cross(u, v), w) - dot(cross(v, w), u)",
            // Rotations commute with it.
            "(cross(r*u, r*v) - r*cross(u, v))[0]",
            "(cross(r*u, r*v) - r*cross(u, v))[2]",
            "cross([1, 0, 0], [0, 1, 0])[2]",
        ],
    );
    for (k, value) in got[..7].iter().enumerate() {
        assert!(value.is_zero(), "check {k}: {value}");
    }
    assert_eq!(got[7], e("1"));
}

#[test]
fn spherical_pendulum() {
    // A mass on a massless rod of length l, azimuth a about the vertical z, elevation b above
    // the horizontal: T = m l^2 (cos(b)^2 a'^2 + b'^2) / 2, V = m g l sin(b).
    let eom = derive(
        "model spherical; param m; param l; param g; coord a; coord b;
         let p = rot_z(a) * rot_y(-b) * [l, 0, 0];
         kinetic = 1/2*m*dot(dt(p), dt(p));
         potential = m*g*p[2];
         output angular_momentum_z = m*cross(p, dt(p))[2];",
    );
    assert_eq!(eom.mass[0][0], e("m*l^2*cos(b)^2"));
    assert_eq!(eom.mass[0][1], Expr::zero());
    assert_eq!(eom.mass[1][1], e("m*l^2"));
    assert_eq!(eom.potential, e("m*g*l*sin(b)"));
    // The vertical angular momentum is the azimuth's momentum dT/da'.
    assert_eq!(eom.outputs[0].1, e("m*l^2*cos(b)^2*a_dot"));
}

#[test]
fn misuse_is_reported() {
    for (text, message) in [
        (
            "cross([a, b], [a, b])",
            "`cross` takes two 3-vectors, found a 2-vector and a 2-vector",
        ),
        ("rot_x(a, b)", "`rot_x` takes 1 argument"),
        ("cross([a, b, c])", "`cross` takes 2 arguments"),
    ] {
        let source = format!(
            "model bad; coord a; coord b; coord c;
             kinetic = 1/2*a_dot^2 + 1/2*b_dot^2 + 1/2*c_dot^2;
             let v = {text};"
        );
        let errors = EquationsOfMotion::from_source(&source).unwrap_err();
        let rendered = errors.render("bad.flex", &source);
        assert!(rendered.contains(message), "{rendered}");
    }
}
