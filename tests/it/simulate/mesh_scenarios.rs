//! The default slew on beams of 256, 1024 and 4096 elements: the model and scenario files in
//! `scenarios/scaling/` (measurement cases, outside the sweeps of every shipped scenario) are
//! `scenarios/beam_particle_64.flex` and `default_64_elements.toml` with `elements`
//! and the initial sag changed, and this test checks they are exactly what [`model`] and
//! [`scenario`] make (`FLEXLINK_WRITE_SCENARIOS=1` writes them).

use std::path::PathBuf;

/// The mesh sizes shipped besides 8 and 64.
const SIZES: [usize; 3] = [256, 1024, 4096];

/// `scenarios/beam_particle_64.flex` on `n` elements.
pub(crate) fn model(n: usize) -> String {
    let text = include_str!("../../../scenarios/beam_particle_64.flex");
    let tip = 2 * n - 1;
    text.replace("model beam_particle_64;", &format!("model beam_particle_{n};"))
        .replace("of 64 cubic Hermite", &format!("of {n} cubic Hermite"))
        .replace("so `q127` is the tip", &format!("so `q{tip}` is the tip"))
        .replace(
            "64 cubic Hermite elements; `q1`..`q128` are the deflection and slope of nodes\n/// 1 to 64",
            &format!(
                "{n} cubic Hermite elements; `q1`..`q{}` are the deflection and slope of nodes\n/// 1 to {n}",
                2 * n
            ),
        )
        .replace("elements 64;", &format!("elements {n};"))
}

/// `scenarios/default_64_elements.toml` on `n` elements: the beam on its static cantilever
/// sag under its own weight at every node (cubic Hermite elements are exact at the nodes).
pub(crate) fn scenario(n: usize) -> String {
    let text = include_str!("../../../scenarios/default_64_elements.toml");
    let start = text.find("q1 = ").expect("the sag starts at q1");
    let end = text
        .find("u = 0.2")
        .expect("the particle starts at u = 0.2");
    let (l, q, ei) = (1.0f64, 0.5 * 9.81, 20.0);
    let mut sag = String::new();
    for k in 1..=n {
        let x = k as f64 * l / n as f64;
        let w = -q * x * x * (6.0 * l * l - 4.0 * l * x + x * x) / (24.0 * ei);
        let slope = -q * x * (3.0 * l * l - 3.0 * l * x + x * x) / (6.0 * ei);
        sag.push_str(&format!(
            "q{} = {w:.8e}\nq{} = {slope:.8e}\n",
            2 * k - 1,
            2 * k
        ));
    }
    let head = text[..start]
        .replace(
            "a beam of 64 cubic Hermite elements",
            &format!("a beam of {n} cubic Hermite elements"),
        )
        .replace(
            "`beam_particle_64.flex` (128 elastic",
            &format!("`beam_particle_{n}.flex` ({} elastic", 2 * n),
        )
        .replace(
            "model = \"beam_particle_64.flex\"",
            &format!("model = \"beam_particle_{n}.flex\""),
        )
        .replace("x_k = k l / 64", &format!("x_k = k l / {n}"));
    // The sizes the default Newton settings do not yet carry to the end say so first.
    let warning = if n >= 1024 {
        format!(
            "# Does not run to the end yet: on {n} elements Newton's matrix becomes singular or the\n\
             # run outgrows its memory part way (docs/mesh.md, \"Scaling\"); a measurement case.\n"
        )
    } else {
        String::new()
    };
    format!("{warning}{head}{sag}{}", &text[end..])
}

fn scenarios_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/scaling")
}

#[test]
fn the_shipped_mesh_scenarios_are_the_64_element_slew_on_more_elements() {
    let write = std::env::var_os("FLEXLINK_WRITE_SCENARIOS").is_some();
    for n in SIZES {
        let files = [
            (format!("beam_particle_{n}.flex"), model(n)),
            (format!("default_{n}_elements.toml"), scenario(n)),
        ];
        for (name, want) in files {
            let path = scenarios_dir().join(&name);
            if write {
                std::fs::write(&path, &want).expect("writes the scenario");
            }
            let got = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                got == want,
                "scenarios/scaling/{name} is not what the generator makes; FLEXLINK_WRITE_SCENARIOS=1 cargo test --test it mesh_scenarios rewrites it"
            );
        }
    }
}

#[test]
fn the_generator_reproduces_the_64_element_files() {
    assert_eq!(
        model(64),
        include_str!("../../../scenarios/beam_particle_64.flex")
    );
    let shipped = include_str!("../../../scenarios/default_64_elements.toml");
    let made = scenario(64);
    // The same sag to the shipped file's nine digits.
    let values = |text: &str| -> Vec<f64> {
        text.lines()
            .filter(|l| l.starts_with('q'))
            .map(|l| {
                l.split('=')
                    .nth(1)
                    .expect("a value")
                    .trim()
                    .parse()
                    .expect("a number")
            })
            .collect()
    };
    let (a, b) = (values(shipped), values(&made));
    assert_eq!(a.len(), 128);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-6), "{x} against {y}");
    }
    let without_sag = |text: &str| -> String {
        text.lines()
            .filter(|l| !l.starts_with('q'))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(without_sag(shipped), without_sag(&made));
}
