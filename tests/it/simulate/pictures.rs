//! What a run shows people: CSV numbers as spreadsheets read them, units on every axis and in
//! the CSV header, several columns on one panel, and the arm picture's instants and
//! exaggeration.

use std::path::Path;

use flexlink::simulate::{self, csv_number, Report, Scenario};

fn run(extra_top: &str, extra_tables: &str) -> Result<Report, String> {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/model/beam_particle.flex");
    let text = format!(
        r#"model = "{model}"
t_end = 1.0
output_interval = 0.01
{extra_top}
[params]
rho_a = 0.5
ei = 20.0
l = 1.0
m = 0.1
g = 9.81
[initial]
q1 = -0.031
q2 = -0.041
u = 0.2
[inputs]
tau = "0.8*(0.8 - theta) - 0.6*theta_dot + (rho_a*l^2/2 + m*u)*g*cos(theta)"
[integrator]
method = "rk4"
step = 0.001
{extra_tables}
"#
    );
    let s = Scenario::parse(&text, "pictures.toml", Path::new(".")).map_err(|e| e.to_string())?;
    simulate::run(&s, &simulate::load_model, &mut |_| {}).map_err(|e| e.to_string())
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-pictures-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn csv_numbers_are_shortest_plain_decimals_unless_tiny_or_huge() {
    for (v, text) in [
        (0.0, "0"),
        (-0.0, "0"),
        (0.005, "0.005"),
        (-12.5, "-12.5"),
        (1.0, "1"),
        (0.1 + 0.2, "0.30000000000000004"),
        (123456.789, "123456.789"),
        (1e-5, "0.00001"),
        (9.99e-6, "9.99e-6"),
        (1.5e-7, "1.5e-7"),
        (-2.5e-300, "-2.5e-300"),
        (1e14, "100000000000000"),
        (1e15, "1e15"),
        (2e20, "2e20"),
        (f64::NAN, "NaN"),
    ] {
        assert_eq!(csv_number(v), text, "{v:e}");
    }
    // Every number reads back exactly.
    let mut x = 0x9e37_79b9_7f4a_7c15_u64;
    for _ in 0..10_000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let v = f64::from_bits(x);
        if v.is_finite() {
            let text = csv_number(v);
            assert_eq!(text.parse::<f64>().unwrap(), v, "{text}");
            assert!(!text.starts_with("-0") || text.starts_with("-0."), "{text}");
        }
    }
}

#[test]
fn columns_carry_the_units_of_the_model() {
    let r = run("", "").unwrap();
    let unit = |c: &str| {
        let i = r.columns.iter().position(|k| k == c).unwrap();
        r.units[i].as_str()
    };
    assert_eq!(r.units.len(), r.columns.len());
    for (column, expected) in [
        ("t", "s"),
        ("q1", "m"),
        ("q2", "rad"),
        ("theta", "rad"),
        ("theta_dot", "rad/s"),
        ("u_dot", "m/s"),
        ("kinetic", "J"),
        ("energy", "J"),
        ("input_work", "J"),
        ("energy_error", "J"),
        ("tau", "N m"),
        ("f", "N"),
        ("tip_deflection", "m"),
    ] {
        assert_eq!(unit(column), expected, "{column}");
    }
    let comment = simulate::csv_header_comment(&r);
    assert!(
        comment.starts_with("# model beam_particle (generated kernel")
            && comment.contains("scenario pictures.toml; units: t [s], q1 [m], q2 [rad]")
            && comment.contains("theta_dot [rad/s]"),
        "{comment}"
    );
}

/// The SVG and PNG panels label both axes with units; a panel of several columns names them
/// with their shared unit and draws a legend.
#[test]
fn axes_are_labelled_with_units_and_panels_hold_several_columns() {
    let r = run(r#"plot = [["q1", "tip_deflection"], "theta", ["energy", "kinetic", "potential"], ["q1", "q2"]]"#, "").unwrap();
    assert_eq!(
        r.plot,
        [
            vec!["q1", "tip_deflection"],
            vec!["theta"],
            vec!["energy", "kinetic", "potential"],
            vec!["q1", "q2"]
        ]
    );
    let dir = scratch("axes");
    let svg = dir.join("plot.svg");
    simulate::write_svg(&r, &svg).unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "t [s]",
        "theta [rad]",
        "q1, tip_deflection [m]",
        "energy, kinetic, potential [J]",
        "q1 [m], q2 [rad]",
    ] {
        assert!(text.contains(label), "no `{label}` on the plots");
    }
    // The x axis of every panel is labelled, not only the last one's.
    assert_eq!(text.matches("t [s]").count(), 4);
    let png = dir.join("plot.png");
    simulate::write_png_plot(&r, &png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(
        simulate::axis_label(&["a", "b"], &["m", "rad"]),
        "a [m], b [rad]"
    );
    assert_eq!(simulate::label("x", ""), "x");
}

#[test]
fn bad_panels_are_refused_with_their_location() {
    let e = run(r#"plot = ["theta", ["q1", "q9"]]"#, "").unwrap_err();
    assert!(
        e.contains("pictures.toml:4:") && e.contains("unknown column `q9` in `plot`"),
        "{e}"
    );
    let e = run(r#"plot = [["theta", "u:theta"]]"#, "").unwrap_err();
    assert!(e.contains("share a panel but not a horizontal axis"), "{e}");
    let e = run(r#"plot = [[]]"#, "").unwrap_err();
    assert!(e.contains("a panel names at least one column"), "{e}");
    let e = run("", "[arm]\ninstant = 3\n").unwrap_err();
    assert!(e.contains("unknown arm setting `instant`"), "{e}");
    let e = run("", "[arm]\nexaggeration = 0\n").unwrap_err();
    assert!(e.contains("must be positive"), "{e}");
    let e = run("", "[arm]\ninstants = 2.5\n").unwrap_err();
    assert!(e.contains("whole number of instants"), "{e}");
}

/// The strobe instants are evenly spaced by default or as listed; an exaggeration `k` moves
/// every position `k` times as far from the rigid arm (the same angles and particle position,
/// no deflection).
#[test]
fn the_arm_is_drawn_at_the_chosen_instants_with_deflections_exaggerated() {
    let even = run("", "").unwrap();
    let times: Vec<f64> = even.arm.strobe.iter().map(|f| f.t).collect();
    assert_eq!(times.len(), 9);
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 / 8.0).abs() < 0.006, "{times:?}");
    }
    let listed = run("", "[arm]\ninstants = [0.5, 0.1, 3.0]\nexaggeration = 4\n").unwrap();
    let times: Vec<f64> = listed.arm.strobe.iter().map(|f| f.t).collect();
    assert_eq!(times.len(), 2, "3.0 is past the end: {times:?}");
    assert!((times[0] - 0.1).abs() < 1e-9 && (times[1] - 0.5).abs() < 1e-9);
    assert_eq!(listed.arm.exaggeration, 4.0);
    let column = |r: &Report, c: &str| r.columns.iter().position(|k| k == c).unwrap();
    for frame in &listed.arm.strobe {
        let row = even
            .rows
            .iter()
            .find(|r| (r[0] - frame.t).abs() < 1e-9)
            .unwrap();
        let theta = row[column(&even, "theta")];
        let u = row[column(&even, "u")];
        let (s, c) = theta.sin_cos();
        // The far end: rigid at R(theta) [1, 0], actual at R(theta) [1, tip_deflection].
        let tip = row[column(&even, "tip_deflection")];
        let end = *frame.shapes[0].last().unwrap();
        let expected = [c - s * 4.0 * tip, s + c * 4.0 * tip];
        assert!(
            (end[0] - expected[0]).abs() < 1e-12 && (end[1] - expected[1]).abs() < 1e-12,
            "{end:?} != {expected:?}"
        );
        // The payload: R(theta) [u, 4 w(u)].
        let w = row[column(&even, "particle_deflection")];
        let p = frame.shapes[1][0];
        let expected = [c * u - s * 4.0 * w, s * u + c * 4.0 * w];
        assert!(
            (p[0] - expected[0]).abs() < 1e-12 && (p[1] - expected[1]).abs() < 1e-12,
            "{p:?} != {expected:?}"
        );
    }
    // The payload's path and the animation's frames cover the whole run.
    assert_eq!(even.arm.paths.len(), 1);
    assert_eq!(even.arm.paths[0].0, "payload");
    assert_eq!(even.arm.frames.first().map(|f| f.t), Some(0.0));
    assert_eq!(
        even.arm.frames.last().map(|f| f.t),
        even.rows.last().map(|r| r[0])
    );
}

#[test]
fn the_pictures_state_the_exaggeration_and_the_animation_needs_nothing_else() {
    let r = run("", "[arm]\nexaggeration = 5\n").unwrap();
    let dir = scratch("arm");
    let svg = dir.join("arm.svg");
    assert!(simulate::write_arm_svg(&r, &svg).unwrap());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("deflections exaggerated 5") && text.contains("hub"),
        "{text}"
    );
    for t in ["t = 0.00 s", "t = 0.50 s", "t = 1.00 s"] {
        assert!(text.contains(t), "no `{t}` in the legend");
    }
    assert!(text.contains("x [m]") && text.contains("y [m]"));
    let png = dir.join("arm.png");
    assert!(simulate::write_arm_png(&r, &png).unwrap());
    assert_eq!(&std::fs::read(&png).unwrap()[..4], b"\x89PNG");
    let animation = simulate::animation(&r).unwrap();
    assert!(
        animation.starts_with("<svg") && animation.contains("<animate attributeName=\"points\"")
    );
    assert!(animation.contains("dur=\"1.000s\""));
    for foreign in ["<script", "href=", "http://", "https://"] {
        let outside = animation.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
        assert!(
            !outside.contains(foreign),
            "the animation holds `{foreign}`"
        );
    }
}

/// An arm in space (`scenarios/spatial_slew.toml`) is drawn as a top view over a side view:
/// each panel's axes named, the side view's vertical axis the height z, the frames holding the
/// payload's height as the model's output does.
#[test]
fn an_arm_in_space_is_drawn_from_above_and_from_the_side() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/spatial_slew.toml");
    let mut s = simulate::read_scenario(Some(&path)).unwrap_or_else(|e| panic!("{e}"));
    s.t_end = 0.3;
    s.arm.exaggeration = 1.0;
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
    let views: Vec<[&str; 2]> = r.arm.views().iter().map(|v| v.axis_names()).collect();
    assert_eq!(views, [["x", "y"], ["x", "z"]]);
    let column = |c: &str| r.columns.iter().position(|k| k == c).unwrap();
    for frame in &r.arm.strobe {
        let row = r
            .rows
            .iter()
            .find(|row| (row[0] - frame.t).abs() < 1e-9)
            .unwrap();
        let payload = frame.shapes[1][0];
        for (k, name) in ["tip_x", "tip_y", "tip_z"].iter().enumerate() {
            assert!(
                (payload[k] - row[column(name)]).abs() < 1e-12,
                "{name} at {}",
                frame.t
            );
        }
    }
    let dir = scratch("space");
    let svg = dir.join("arm.svg");
    assert!(simulate::write_arm_svg(&r, &svg).unwrap());
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in ["top view", "side view", "x [m]", "y [m]", "z [m]"] {
        assert!(text.contains(label), "no `{label}` in the picture");
    }
    let animation = simulate::animation(&r).unwrap();
    assert!(animation.contains("top view (x to the right, y up)"));
    assert!(animation.contains("side view (x to the right, z up)"));
    assert_eq!(
        animation
            .matches("<animate attributeName=\"points\"")
            .count(),
        2
    );
}
