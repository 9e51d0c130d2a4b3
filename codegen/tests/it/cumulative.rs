//! `cumulative(f, x)`, the integral along a space from its start, element by element on a
//! mesh; the foreshortened beam it states, `[x - cumulative(1/2*d(w, x)^2, x), w]`; and
//! `truncate` with a field's name.

use flexlink_codegen::{EquationsOfMotion, Expr};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap()
}

fn derive(text: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(text)
        .unwrap_or_else(|d| panic!("{}", d.render("cumulative.flex", text)))
}

fn output<'a>(eom: &'a EquationsOfMotion, name: &str) -> &'a Expr {
    &eom.outputs
        .iter()
        .find(|(d, _)| d.name.name == name)
        .unwrap_or_else(|| panic!("no output `{name}`"))
        .1
}

/// A clamped beam of `n` elements with the outputs under test.
fn beam_with_outputs(n: usize, outputs: &str) -> EquationsOfMotion {
    derive(&format!(
        "model beam; param rho_a; param ei; param l; coord theta;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         kinetic = integral(1/2*rho_a*dt(w)^2) + 1/2*theta_dot^2;
         potential = integral(1/2*ei*d(w, x, 2)^2);
         {outputs}"
    ))
}

#[test]
fn cumulative_integrals_on_a_mesh() {
    for n in [1, 2, 3, 5] {
        let eom = beam_with_outputs(
            n,
            "output tip = at(cumulative(1/2*d(w, x)^2, x), x, l);
             output whole = integral(1/2*d(w, x)^2);
             output slope_back = at(cumulative(d(w, x), x), x, l);
             output deflection = at(w, x, l);
             output residue = integral((cumulative(d(w, x), x) - w)^2);
             output length = at(cumulative(1, x), x, l);
             output first_moment = integral(cumulative(1, x));
             output by_parts = integral(x*cumulative(1/2*d(w, x)^2, x));
             output weighted = integral(1/4*(l^2 - x^2)*d(w, x)^2);",
        );
        // At the far end it is the whole integral.
        assert_eq!(output(&eom, "tip"), output(&eom, "whole"), "n = {n}");
        // The field is clamped, so the cumulative slope is the field itself, on every
        // element: the squared difference integrates to exactly zero.
        assert_eq!(
            output(&eom, "slope_back"),
            output(&eom, "deflection"),
            "n = {n}"
        );
        assert_eq!(output(&eom, "residue"), &Expr::zero(), "n = {n}");
        assert_eq!(output(&eom, "length"), &e("l"));
        assert_eq!(output(&eom, "first_moment"), &e("1/2*l^2"));
        // Integration by parts: int_0^l x int_0^x f = int_0^l f (l^2 - x^2)/2.
        assert_eq!(
            output(&eom, "by_parts"),
            output(&eom, "weighted"),
            "n = {n}"
        );
    }
}

#[test]
fn cumulative_at_a_node_sums_the_elements_before_it() {
    // First element of two, h = l/2, clamped at 0: 1/2 int w'^2 is half the geometric
    // stiffness form (36 w^2 - 6 h w s + 4 h^2 s^2) / (30 h) of the node's deflection w = q1
    // and slope s = q2.
    let eom = beam_with_outputs(
        2,
        "output first = at(cumulative(1/2*d(w, x)^2, x), x, l/2);
         output second = at(cumulative(1/2*d(w, x)^2, x), x, l) - at(cumulative(1/2*d(w, x)^2, x), x, l/2);
         output at_clamp = at(cumulative(1/2*d(w, x)^2, x), x, 0);",
    );
    assert_eq!(
        output(&eom, "first"),
        &e("6/5*q1^2/l - 1/10*q1*q2 + 1/30*l*q2^2")
    );
    // The second element's own integral: the same form in the differences of its nodes.
    assert_eq!(
        output(&eom, "second"),
        &e("6/5*(q3 - q1)^2/l - 1/10*(q3 - q1)*(q2 + q4) + 1/30*l*(q2^2 + q4^2) - 1/60*l*q2*q4")
    );
    assert_eq!(output(&eom, "at_clamp"), &Expr::zero());
}

/// The spinning beam of Kane, Ryan and Banerjee in the plane, written with the foreshortened
/// centerline, or (`hand`) with the linear one and the second-order stiffening term added by
/// hand, as the models before `cumulative` had to.
fn spinning_beam(n: usize, hand: bool, truncate: &str) -> String {
    let (position, extra) = if hand {
        (
            "[x, w]",
            " - integral(1/4*rho_a*theta_dot^2*(l^2 - x^2)*d(w, x)^2)",
        )
    } else {
        ("[x - cumulative(1/2*d(w, x)^2, x), w]", "")
    };
    format!(
        "model spin; param rho_a; param ei; param l; param j_hub;
         coord theta; input tau -> theta;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         let p = rot(theta) * {position};
         kinetic = 1/2*j_hub*theta_dot^2 + integral(1/2*rho_a*dot(dt(p), dt(p))){extra};
         potential = integral(1/2*ei*d(w, x, 2)^2);
         {truncate}"
    )
}

#[test]
fn the_foreshortened_beam_to_first_order_is_the_hand_stiffened_one() {
    for n in [1, 2, 3] {
        let derived = derive(&spinning_beam(n, false, "truncate w above 1;"));
        let hand = derive(&spinning_beam(n, true, "truncate w above 1;"));
        assert_eq!(derived.mass, hand.mass, "n = {n}");
        assert_eq!(derived.stiffness, hand.stiffness, "n = {n}");
        assert_eq!(derived.rhs, hand.rhs, "n = {n}");
        // The energies are kept whole: the derived one has the cubic and quartic terms of the
        // foreshortening, which the first-order equations leave out.
        assert_ne!(derived.kinetic, hand.kinetic);
    }
}

#[test]
fn the_whole_foreshortened_beam_keeps_the_higher_orders() {
    let n = 2;
    let whole = derive(&spinning_beam(n, false, ""));
    let hand = derive(&spinning_beam(n, true, ""));
    let small: Vec<String> = (1..=2 * n)
        .flat_map(|k| [format!("q{k}"), format!("q{k}_dot")])
        .collect();
    let small: Vec<&str> = small.iter().map(String::as_str).collect();
    // Up to second order the kinetic energies agree; the foreshortening adds terms of the
    // third order (Coriolis, theta' (w s' - s w')) and the fourth (s'^2 and theta'^2 s^2).
    let (a, b) = (&whole.kinetic, &hand.kinetic);
    assert_eq!(a.truncate(&small, 2), b.truncate(&small, 2));
    let rest = a - &a.truncate(&small, 2);
    assert!(!rest.is_zero());
    assert!(rest.truncate(&small, 2).is_zero());
    assert!(!rest.truncate(&small, 3).is_zero());
    assert!(!(&rest - &rest.truncate(&small, 3)).is_zero());
    // The elastic mass block gains the foreshortening's inertia, of second order.
    let q1 = whole
        .coordinate_names()
        .iter()
        .position(|c| *c == "q1")
        .unwrap();
    assert_ne!(whole.mass[q1][q1], hand.mass[q1][q1]);
    assert_eq!(
        whole.mass[q1][q1].truncate(&small, 1),
        hand.mass[q1][q1].truncate(&small, 1)
    );
}

#[test]
fn truncating_a_field_truncates_all_its_coordinates_and_their_rates() {
    let names: Vec<String> = (1..=6)
        .flat_map(|k| [format!("q{k}"), format!("q{k}_dot")])
        .collect();
    let by_field = derive(&spinning_beam(3, false, "truncate w above 1;"));
    let by_name = derive(&spinning_beam(
        3,
        false,
        &format!("truncate {} above 1;", names.join(", ")),
    ));
    assert_eq!(by_field.mass, by_name.mass);
    assert_eq!(by_field.rhs, by_name.rhs);
    let sorted = |eom: &EquationsOfMotion| {
        let (mut names, order) = eom.truncation.clone().unwrap();
        names.sort();
        (names, order)
    };
    assert_eq!(sorted(&by_field), sorted(&by_name));
}

/// A spinning beam in the plane whose centerline is `[offset + x - cumulative(1/2*d(w, x)^2,
/// x), w]` with the mass per length `rho` and the bodies `bodies`, or (`hand`) the linear
/// centerline `[offset + x, w]` with `stiffening` added to the kinetic energy by hand; both
/// truncated to first order.
fn stiffened(n: usize, offset: &str, rho: &str, bodies: &str, hand: Option<&str>) -> String {
    let centerline = match hand {
        Some(_) => format!("[{offset} + x, w]"),
        None => format!("[{offset} + x - cumulative(1/2*d(w, x)^2, x), w]"),
    };
    let extra = hand.map_or(String::new(), |s| format!("kinetic = {s};"));
    format!(
        "model spin; param rho0; param rho1; param ei; param l; param r; param m;
         coord theta; input tau -> theta;
         space x in 0..l elements {n};
         field w = hermite(x, q);
         let p = rot(theta) * {centerline};
         kinetic = 1/2*theta_dot^2 + integral(1/2*({rho})*dot(dt(p), dt(p)));
         {bodies}
         {extra}
         potential = integral(1/2*ei*d(w, x, 2)^2);
         truncate w above 1;"
    )
}

/// The first-order equations of the foreshortened model and of the hand-stiffened one agree
/// exactly.
fn assert_same_first_order(derived: &str, hand: &str) {
    let (derived, hand) = (derive(derived), derive(hand));
    assert_eq!(derived.mass, hand.mass);
    assert_eq!(derived.stiffness, hand.stiffness);
    assert_eq!(derived.rhs, hand.rhs);
}

#[test]
fn a_hub_offset_adds_the_tension_of_the_hub_side_mass() {
    // Root at radius r: the centrifugal tension at x is rho theta'^2 int_x^l (r + s) ds, so the
    // stiffening energy is -1/2 rho theta'^2 int (r (l - x) + (l^2 - x^2)/2) w'^2.
    for n in [1, 3] {
        assert_same_first_order(
            &stiffened(n, "r", "rho0", "", None),
            &stiffened(
                n,
                "r",
                "rho0",
                "",
                Some("-integral(1/2*rho0*theta_dot^2*(r*(l - x) + 1/2*(l^2 - x^2))*d(w, x)^2)"),
            ),
        );
    }
}

#[test]
fn a_tapered_beam_is_tensioned_by_the_mass_outside_each_point() {
    // rho = rho0 + rho1 x: the tension at x is theta'^2 int_x^l s (rho0 + rho1 s) ds =
    // theta'^2 (rho0 (l^2 - x^2)/2 + rho1 (l^3 - x^3)/3).
    for n in [1, 2] {
        assert_same_first_order(
            &stiffened(n, "0", "rho0 + rho1*x", "", None),
            &stiffened(
                n,
                "0",
                "rho0 + rho1*x",
                "",
                Some(
                    "-integral(1/2*theta_dot^2*(1/2*rho0*(l^2 - x^2) + 1/3*rho1*(l^3 - x^3))*d(w, x)^2)",
                ),
            ),
        );
    }
}

#[test]
fn a_particle_tensions_the_beam_inside_of_it_only() {
    // A particle m at the middle node of two elements (h = l/2) pulls with m theta'^2 l/2 on
    // the first element alone: its share of the stiffening is -1/2 m theta'^2 (l/2) int_0^(l/2)
    // w'^2, the first element's geometric form in its node's deflection q1 and slope q2.
    let particle = "kinetic = 1/2*m*dot(at(dt(p), x, l/2), at(dt(p), x, l/2));";
    let beam = "-integral(1/4*rho0*theta_dot^2*(l^2 - x^2)*d(w, x)^2)";
    let inside = "-m*theta_dot^2*l/2*(6/5*q1^2/l - 1/10*q1*q2 + 1/30*l*q2^2)";
    assert_same_first_order(
        &stiffened(2, "0", "rho0", particle, None),
        &stiffened(
            2,
            "0",
            "rho0",
            particle,
            Some(&format!("{beam} + {inside}")),
        ),
    );
    // At the tip of three elements it tensions the whole beam: -1/2 m theta'^2 l int_0^l w'^2.
    let particle = "kinetic = 1/2*m*dot(at(dt(p), x, l), at(dt(p), x, l));";
    let whole = "-integral(1/2*m*theta_dot^2*l*d(w, x)^2)";
    assert_same_first_order(
        &stiffened(3, "0", "rho0", particle, None),
        &stiffened(3, "0", "rho0", particle, Some(&format!("{beam} + {whole}"))),
    );
}
