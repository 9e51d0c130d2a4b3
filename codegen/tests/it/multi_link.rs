//! Arms of several flexible links (`model/two_link_flexible.flex`), checked exactly: the
//! link-frame kinetic energy against the inertial one, the rigid limit against the closed-form
//! two-link arm, locked joints against one uniform beam, one link alone against
//! `beam_particle`, the energy balance with inputs and dissipation, and the diagnostics of
//! several spaces.

use flexlink_codegen::{EquationsOfMotion, Expr, Model};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap_or_else(|err| panic!("{text}: {err}"))
}

fn derive(source: &str) -> EquationsOfMotion {
    EquationsOfMotion::from_source(source)
        .unwrap_or_else(|d| panic!("{}", d.render("test.flex", source)))
}

fn model_text(name: &str) -> String {
    let path = format!("{}/../model/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).expect("model file")
}

/// `e` with every `(symbol, value)` substituted in turn.
fn subs(e: &Expr, pairs: &[(&str, Expr)]) -> Expr {
    pairs.iter().fold(e.clone(), |acc, (name, value)| {
        acc.subs(name, value)
            .unwrap_or_else(|err| panic!("{name}: {err}"))
    })
}

const ELASTIC: [&str; 8] = ["a1", "a2", "a3", "a4", "b1", "b2", "b3", "b4"];

fn index(eom: &EquationsOfMotion, name: &str) -> usize {
    eom.coordinate_names()
        .iter()
        .position(|c| *c == name)
        .unwrap_or_else(|| panic!("no coordinate `{name}`"))
}

#[test]
fn the_model_declares_the_names_other_tools_use() {
    let eom = derive(&model_text("two_link_flexible.flex"));
    assert_eq!(
        eom.parameter_names(),
        ["rho_a1", "ei1", "l1", "rho_a2", "ei2", "l2", "j_h", "m_j", "j_j", "m_p", "j_p", "g"]
    );
    let mut coords = vec!["theta1", "theta2"];
    coords.extend(ELASTIC);
    assert_eq!(eom.coordinate_names(), coords);
    assert_eq!(eom.input_names(), ["tau1", "tau2"]);
    let on: Vec<usize> = eom.inputs.iter().map(|(_, i)| *i).collect();
    assert_eq!(on, [0, 1]);
    let outputs: Vec<&str> = eom
        .outputs
        .iter()
        .map(|(d, _)| d.name.name.as_str())
        .collect();
    assert_eq!(
        outputs,
        [
            "payload_x",
            "payload_y",
            "tip_deflection1",
            "tip_deflection2"
        ]
    );
    assert!(eom.regions().is_none());
}

/// The model writes each link's velocities in its own base frame; their length is the
/// inertial one, so the kinetic energy equals `1/2 rho_a |dP/dt|^2` integrated exactly.
#[test]
fn link_frame_velocities_give_the_inertial_kinetic_energy() {
    let text = model_text("two_link_flexible.flex");
    let local = Model::from_source(&text).expect("model checks");
    let kept: Vec<&str> = text.lines().filter(|l| !l.starts_with("kinetic")).collect();
    let inertial = kept.join("\n")
        + "
        let tip1 = at(p1, x1, l1);
        let tip2 = at(p2, x2, l2);
        kinetic = 1/2*j_h*theta1_dot^2 + integral(1/2*rho_a1*dot(dt(p1), dt(p1)), x1);
        kinetic = integral(1/2*rho_a2*dot(dt(p2), dt(p2)), x2);
        kinetic = 1/2*m_j*dot(dt(tip1), dt(tip1)) + 1/2*j_j*dt(turn1)^2;
        kinetic = 1/2*m_p*dot(dt(tip2), dt(tip2)) + 1/2*j_p*dt(end2)^2;";
    let inertial = Model::from_source(&inertial).expect("inertial model checks");
    assert_eq!(local.kinetic, inertial.kinetic);
    assert_eq!(local.potential, inertial.potential);
}

/// With every elastic coordinate at zero the arm is rigid: two uniform links (masses
/// `rho_a1 l1`, `rho_a2 l2`), a hub inertia, the joint-2 motor as a point mass with inertia
/// turning with link 1, and the payload as a point mass with inertia at link 2's end.
#[test]
fn rigid_limit_is_the_closed_form_two_link_arm() {
    let eom = derive(&model_text("two_link_flexible.flex"));
    let zero: Vec<(&str, Expr)> = ELASTIC.iter().map(|c| (*c, Expr::zero())).collect();
    let m = |i: usize, j: usize| subs(&eom.mass[i][j], &zero);
    let link2 = "rho_a2*(1/3*l2^3 + l1^2*l2 + l1*l2^2*cos(theta2))";
    let payload = "m_p*(l1^2 + l2^2 + 2*l1*l2*cos(theta2))";
    let m11 = format!("j_h + 1/3*rho_a1*l1^3 + m_j*l1^2 + j_j + {link2} + {payload} + j_p");
    let m12 = "rho_a2*(1/3*l2^3 + 1/2*l1*l2^2*cos(theta2)) + m_p*(l2^2 + l1*l2*cos(theta2)) + j_p";
    let m22 = "1/3*rho_a2*l2^3 + m_p*l2^2 + j_p";
    assert_eq!(m(0, 0), e(&m11));
    assert_eq!(m(0, 1), e(m12));
    assert_eq!(m(1, 0), e(m12));
    assert_eq!(m(1, 1), e(m22));
    // Gravity on the rigid arm: the weights of both links and both bodies.
    let (c1, c12) = (
        "cos(theta1)",
        "(cos(theta1)*cos(theta2) - sin(theta1)*sin(theta2))",
    );
    let g1 = format!(
        "-g*((1/2*rho_a1*l1^2 + (m_j + rho_a2*l2 + m_p)*l1)*{c1} + (1/2*rho_a2*l2^2 + m_p*l2)*{c12})"
    );
    let rest: Vec<(&str, Expr)> = zero
        .iter()
        .cloned()
        .chain(["theta1_dot", "theta2_dot", "tau1", "tau2"].map(|v| (v, Expr::zero())))
        .chain(ELASTIC.map(|c| (c, Expr::zero())))
        .collect();
    let velocities: Vec<(String, Expr)> = ELASTIC
        .iter()
        .map(|c| (format!("{c}_dot"), Expr::zero()))
        .collect();
    let mut all = rest.clone();
    all.extend(velocities.iter().map(|(n, v)| (n.as_str(), v.clone())));
    assert_eq!(subs(&eom.rhs[0], &all), e(&g1));
    assert_eq!(
        subs(&eom.rhs[1], &all),
        e(&format!("-g*(1/2*rho_a2*l2^2 + m_p*l2)*{c12}"))
    );
}

/// With both joints locked at zero, no bodies and two equal links, the arm is one clamped
/// beam of length `2 l` cut into four equal elements: the same Hermite space in other nodal
/// coordinates (link 2's deflections are measured from link 1's tip tangent), so
/// `M = T^T M_beam T` and `K = T^T K_beam T` exactly, and the frequencies agree.
#[test]
fn locked_joints_make_one_uniform_beam() {
    let eom = derive(&model_text("two_link_flexible.flex"));
    let beam = derive(
        "model beam; param rho_a; param ei; param l;
         space x in 0..2*l elements 4;
         field w = hermite(x, q);
         kinetic = integral(1/2*rho_a*dt(w)^2);
         potential = integral(1/2*ei*d(w, x, 2)^2);",
    );
    let mut same: Vec<(&str, Expr)> = vec![
        ("rho_a1", e("rho_a")),
        ("rho_a2", e("rho_a")),
        ("ei1", e("ei")),
        ("ei2", e("ei")),
        ("l1", e("l")),
        ("l2", e("l")),
    ];
    same.extend(["j_h", "m_j", "j_j", "m_p", "j_p", "theta1", "theta2"].map(|n| (n, Expr::zero())));
    same.extend(ELASTIC.map(|c| (c, Expr::zero())));
    // Beam nodes l/2, l, 3l/2, 2l: deflection and slope of each from the link coordinates.
    let t: [[&str; 8]; 8] = [
        ["1", "0", "0", "0", "0", "0", "0", "0"],
        ["0", "1", "0", "0", "0", "0", "0", "0"],
        ["0", "0", "1", "0", "0", "0", "0", "0"],
        ["0", "0", "0", "1", "0", "0", "0", "0"],
        ["0", "0", "1", "l/2", "1", "0", "0", "0"],
        ["0", "0", "0", "1", "0", "1", "0", "0"],
        ["0", "0", "1", "l", "0", "0", "1", "0"],
        ["0", "0", "0", "1", "0", "0", "0", "1"],
    ];
    let t: Vec<Vec<Expr>> = t
        .iter()
        .map(|row| row.iter().map(|s| e(s)).collect())
        .collect();
    let congruent = |m: &[Vec<Expr>]| -> Vec<Vec<Expr>> {
        (0..8)
            .map(|i| {
                (0..8)
                    .map(|j| {
                        let mut s = Expr::zero();
                        for k in 0..8 {
                            for n in 0..8 {
                                s += &(&(&t[k][i] * &m[k][n]) * &t[n][j]);
                            }
                        }
                        s
                    })
                    .collect()
            })
            .collect()
    };
    let block = |m: &[Vec<Expr>]| -> Vec<Vec<Expr>> {
        let rows: Vec<usize> = ELASTIC.iter().map(|c| index(&eom, c)).collect();
        rows.iter()
            .map(|&i| rows.iter().map(|&j| subs(&m[i][j], &same)).collect())
            .collect()
    };
    assert_eq!(block(&eom.mass), congruent(&beam.mass));
    assert_eq!(block(&eom.stiffness), congruent(&beam.stiffness));
}

/// Link 1 of the model alone (its lines of the file, one element) is the beam of
/// `beam_particle` without the particle: the same M, K, r, T and V.
#[test]
fn one_link_alone_reproduces_the_beam_of_beam_particle() {
    let text = model_text("two_link_flexible.flex");
    let start = text.find("\n// Link 1").expect("link 1 section");
    let end = text.find("\n// Link 2").expect("link 2 section");
    let link1 = text[start..end]
        .replace("elements 2", "elements 1")
        .replace("hermite(x1, a)", "hermite(x1, q)");
    let one = format!(
        "model one_link; param rho_a1; param ei1; param l1; param g;
         {link1}
         coord theta1; input tau1 -> theta1;
         kinetic = integral(1/2*rho_a1*dot(v1, v1), x1);
         potential = integral(1/2*ei1*d(w1, x1, 2)^2 + rho_a1*g*p1[1], x1);"
    );
    let one = derive(&one);
    assert_eq!(one.coordinate_names(), ["q1", "q2", "theta1"]);
    let particle = derive(&model_text("beam_particle.flex"));
    let rename: Vec<(&str, Expr)> = vec![
        ("m", Expr::zero()),
        ("f", Expr::zero()),
        ("rho_a", e("rho_a1")),
        ("ei", e("ei1")),
        ("l", e("l1")),
        ("theta", e("theta1")),
        ("theta_dot", e("theta1_dot")),
        ("tau", e("tau1")),
    ];
    let rows = [0, 1, 3]; // q1, q2, theta of beam_particle
    for (i, &pi) in rows.iter().enumerate() {
        for (j, &pj) in rows.iter().enumerate() {
            assert_eq!(one.mass[i][j], subs(&particle.mass[pi][pj], &rename));
            assert_eq!(
                one.stiffness[i][j],
                subs(&particle.stiffness[pi][pj], &rename)
            );
        }
        assert_eq!(one.rhs[i], subs(&particle.rhs[pi], &rename), "r[{i}]");
    }
    assert_eq!(one.kinetic, subs(&particle.kinetic, &rename));
    assert_eq!(one.potential, subs(&particle.potential, &rename));
}

/// The two-link arm with Kelvin-Voigt damping in both links and viscous friction in both
/// joints (the model file plus two `dissipation` items).
fn damped() -> EquationsOfMotion {
    let text = model_text("two_link_flexible.flex")
        + "
        param c1: \"N m^2 s\"; param c2: \"N m^2 s\"; param d1: \"N m s\"; param d2: \"N m s\";
        dissipation = integral(1/2*c1*d(dt(w1), x1, 2)^2, x1) + integral(1/2*c2*d(dt(w2), x2, 2)^2, x2);
        dissipation = 1/2*d1*theta1_dot^2 + 1/2*d2*theta2_dot^2;";
    derive(&text)
}

/// `d(T + V)/dt = sum_i q_i' (residual_i + Q_i) - P` identically in the accelerations, where
/// `residual = M q'' + K q - r` and `P = q' . dD/dq'` is the dissipated power: the inputs are
/// the only source and the dissipation the only sink.
#[test]
fn energy_balance_is_an_identity_with_inputs_and_dissipation() {
    for eom in [derive(&model_text("two_link_flexible.flex")), damped()] {
        let coords = eom.time_coordinates();
        let energy = &eom.kinetic + &eom.potential;
        let power: Expr = eom
            .residual()
            .iter()
            .zip(&eom.forces)
            .zip(&coords)
            .map(|((res, q), c)| &(res + q) * &Expr::symbol(&c.velocity))
            .sum();
        assert_eq!(
            energy.time_derivative(&coords),
            &power - &eom.dissipated_power
        );
    }
}

#[test]
fn dissipation_forces_enter_the_right_hand_side() {
    let plain = derive(&model_text("two_link_flexible.flex"));
    let eom = damped();
    assert!(plain.dissipation.is_zero() && plain.dissipated_power.is_zero());
    // A quadratic Rayleigh function dissipates twice itself.
    assert_eq!(eom.dissipated_power, eom.dissipation.scale(&2.into()));
    let extra = |name: &str| {
        let i = index(&eom, name);
        &eom.rhs[i] - &plain.rhs[i]
    };
    assert_eq!(extra("theta1"), e("-d1*theta1_dot"));
    assert_eq!(extra("theta2"), e("-d2*theta2_dot"));
    // Kelvin-Voigt damping is the link stiffness with `ei` replaced by `c` acting on rates.
    let k = &plain.stiffness;
    for name in ["a1", "a4", "b2"] {
        let i = index(&eom, name);
        let link = if name.starts_with('a') {
            ("ei1", "c1")
        } else {
            ("ei2", "c2")
        };
        let want: Expr = ELASTIC
            .iter()
            .map(|c| {
                let j = index(&eom, c);
                let kij = subs(&k[i][j], &[(link.0, e(link.1))]);
                -&(&kij * &e(&format!("{c}_dot")))
            })
            .sum();
        assert_eq!(extra(name), want, "{name}");
    }
    // The generalized forces Q stay those of the inputs.
    assert_eq!(eom.forces, plain.forces);
}

#[test]
fn spaces_must_be_named_when_there_are_several() {
    let text = model_text("two_link_flexible.flex")
        + "output bad: \"m\" = integral(w1);\noutput worse: \"m\" = integral(w1, x2);";
    let err = EquationsOfMotion::from_source(&text).unwrap_err();
    let messages: Vec<&str> = err.items.iter().map(|d| d.message.as_str()).collect();
    assert_eq!(messages.len(), 2, "{messages:?}");
    assert!(
        messages[0].contains("`integral(f)` is ambiguous: the model has the spaces `x1`, `x2`"),
        "{}",
        messages[0]
    );
    assert!(messages[1].contains("integral(f, x1)"), "{}", messages[1]);
}

/// The block of `docs/multi-link.md` that adds a third link, appended to the file as a user
/// would: a 15-coordinate arm whose rigid limit keeps link 3 turning with `theta3`.
#[test]
fn third_link_from_the_documentation_derives() {
    let doc = std::fs::read_to_string(format!(
        "{}/../docs/multi-link.md",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("docs/multi-link.md");
    let start = doc
        .find("<!-- third-link -->\n```text\n")
        .expect("block start");
    let block = &doc[start..];
    let block = &block[block.find("```text\n").unwrap() + 8..];
    let block = &block[..block.find("```").expect("block end")];
    let eom = derive(&(model_text("two_link_flexible.flex") + block));
    assert_eq!(eom.coordinates.len(), 15);
    assert_eq!(eom.input_names(), ["tau1", "tau2", "tau3"]);
    let i = index(&eom, "theta3");
    let mut zero: Vec<(&str, Expr)> = ELASTIC.iter().map(|c| (*c, Expr::zero())).collect();
    zero.extend(["c1", "c2", "c3", "c4"].map(|c| (c, Expr::zero())));
    assert_eq!(subs(&eom.mass[i][i], &zero), e("1/3*rho_a3*l3^3"));
}
