//! `field u = linear(x, q)`: continuous linear elements (torsion, axial stretch), one
//! coordinate per free node, checked against the textbook bar element.

use flexlink_codegen::{EquationsOfMotion, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap()
}

fn derive(text: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("linear.flex", text)))
}

#[test]
fn two_linear_elements_are_the_assembled_bar() {
    // A bar clamped at 0 in two elements of h = l/2: element stiffness ea/h [[1, -1], [-1, 1]]
    // and mass rho_a h/6 [[2, 1], [1, 2]], assembled over nodes 1 and 2.
    let eom = derive(
        "model bar; param rho_a; param ea; param l;
         space x in 0..l elements 2;
         field u = linear(x, c);
         kinetic = integral(1/2*rho_a*dt(u)^2);
         potential = integral(1/2*ea*d(u, x)^2);
         output tip = at(u, x, l);
         output middle = at(u, x, l/2);",
    );
    assert_eq!(eom.coordinate_names(), ["c1", "c2"]);
    assert_eq!(eom.stiffness[0][0], e("4*ea/l"));
    assert_eq!(eom.stiffness[0][1], e("-2*ea/l"));
    assert_eq!(eom.stiffness[1][1], e("2*ea/l"));
    assert_eq!(eom.mass[0][0], e("1/3*rho_a*l"));
    assert_eq!(eom.mass[0][1], e("1/12*rho_a*l"));
    assert_eq!(eom.mass[1][1], e("1/6*rho_a*l"));
    assert_eq!(eom.outputs[0].1, e("c2"));
    assert_eq!(eom.outputs[1].1, e("c1"));
    assert_eq!(
        eom.coordinates[1].doc.as_deref(),
        Some("value of node 2 of `u`")
    );
}

#[test]
fn a_shaft_twists_and_bends_on_one_space() {
    // Torsion `phi` (linear) beside bending `w` (Hermite) on one mesh, with a tip disc of
    // polar inertia j_p: the two fields are independent at small motion, and the twist's
    // tip is its last node.
    let eom = derive(
        "model shaft; param rho_a; param ei; param gj; param rho_j; param j_p; param l;
         space x in 0..l elements 3;
         field w = hermite(x, q);
         field phi = linear(x, a);
         kinetic = integral(1/2*rho_a*dt(w)^2 + 1/2*rho_j*dt(phi)^2) + 1/2*j_p*at(dt(phi), x, l)^2;
         potential = integral(1/2*ei*d(w, x, 2)^2 + 1/2*gj*d(phi, x)^2);
         truncate phi above 1;",
    );
    let names = eom.coordinate_names();
    assert_eq!(names.len(), 6 + 3);
    assert_eq!(&names[6..], ["a1", "a2", "a3"]);
    // Node 3 is the tip: the disc adds to its mass alone; nothing couples w and phi.
    assert_eq!(eom.mass[8][8], e("1/9*rho_j*l + j_p"));
    assert_eq!(eom.mass[7][8], e("1/18*rho_j*l"));
    for i in 0..6 {
        for j in 6..9 {
            assert!(eom.mass[i][j].is_zero() && eom.stiffness[i][j].is_zero());
        }
    }
    assert_eq!(eom.stiffness[8][8], e("3*gj/l"));
    assert_eq!(eom.truncation.as_ref().unwrap().0.len(), 6);
}

#[test]
fn an_unknown_interpolation_is_reported() {
    let text = "model bad; param l; space x in 0..l elements 2; field u = cubic(x, c);";
    let rendered = EquationsOfMotion::from_source(text)
        .unwrap_err()
        .render("bad.flex", text);
    assert!(
        rendered.contains("expected `hermite(x, q)` or `linear(x, q)`"),
        "{rendered}"
    );
}
