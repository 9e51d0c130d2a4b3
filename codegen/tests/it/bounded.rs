//! Bounded work: models whose expressions blow up fail quickly with an error at the expression,
//! and the models in `model/` (and the 256-element mesh) stay far inside the limits.

use std::time::{Duration, Instant};

use flexlink_codegen::{
    equations::Form, language::MAX_DERIVATION_WORK, language::MAX_WORK, symbolic::work_done,
    EquationsOfMotion, Limits, Model,
};

/// Most time a refused blow-up may take, in the unoptimised test build.
const QUICK: Duration = Duration::from_secs(10);

/// The rendered diagnostics of `text`, and how long the refusal took.
fn refused(text: &str) -> (String, Duration) {
    refused_within(text, Limits::default())
}

fn refused_within(text: &str, limits: Limits) -> (String, Duration) {
    let start = Instant::now();
    let result = EquationsOfMotion::from_source_within(text, limits);
    let elapsed = start.elapsed();
    match result {
        Ok(_) => panic!("the model must be refused:\n{text}"),
        Err(d) => (d.render("m.flex", text), elapsed),
    }
}

const BEAM: &str = "model m; param l; coord q1; coord q2; space x in 0..l;
let w = (3*x^2/l^2 - 2*x^3/l^3)*q1 + (x^3/l^2 - x^2/l)*q2;
kinetic = 1/2*(q1_dot^2 + q2_dot^2);
potential = q1^2 + q2^2;
";

#[test]
fn a_power_of_a_field_in_an_output_fails_quickly_at_the_power() {
    let text = format!("{BEAM}output tip: \"m\" = at(w^99, x, l);\n");
    let (message, elapsed) = refused(&text);
    assert!(elapsed < QUICK, "took {elapsed:?}");
    assert!(
        message.starts_with("m.flex:5:22: error: expression too large: `^99` of a 4-term polynomial, up to 171700 distinct products of its terms, above the limit of 50000 terms"),
        "{message}"
    );
}

#[test]
fn a_power_of_a_long_sum_fails_quickly() {
    let text = "model m; param a; param b; param c; param d; param e; coord q;
kinetic = 1/2*q_dot^2; potential = (a + b + c + d + e + q)^40;";
    let (message, elapsed) = refused(text);
    assert!(elapsed < QUICK, "took {elapsed:?}");
    assert!(message.contains("2:37: error: expression too large: `^40` of a 6-term polynomial, up to 1221759 distinct"), "{message}");
}

#[test]
fn a_substitution_of_a_sum_into_a_high_power_fails_quickly() {
    let text = "model m; param a; param b; param c; coord q; space x in 0..a;
kinetic = 1/2*q_dot^2; potential = at(q^2*x^300, x, a + b + c + q);";
    let (message, elapsed) = refused(text);
    assert!(elapsed < QUICK, "took {elapsed:?}");
    assert!(message.contains("error: expression too large"), "{message}");
}

#[test]
fn repeated_large_products_exhaust_the_work_limit_once() {
    // Each line is within the per-product limit; together they exceed the analysis's work
    // (a small limit here keeps the test fast; the default is checked the same way).
    let mut text = String::from("model m; param a; param b; param c; param d; coord q;\nkinetic = 1/2*q_dot^2;\nlet s = (a + b + c + d + q)^3;\n");
    for k in 0..100 {
        text.push_str(&format!("potential = s*s*q^{k};\n"));
    }
    let limits = Limits {
        work: 50_000,
        ..Limits::default()
    };
    let (message, elapsed) = refused_within(&text, limits);
    assert!(elapsed < QUICK, "took {elapsed:?}");
    assert!(
        message.contains("error: the model needs more than 50000 term products to analyse; this expression crossed the limit"),
        "{message}"
    );
    assert!(message.ends_with("found 1 error"), "{message}");
    assert!(Model::from_source(&text).is_ok());
}

#[test]
fn a_derivation_beyond_its_limit_is_refused_at_the_first_energy() {
    let limits = Limits {
        derivation_work: 5,
        ..Limits::default()
    };
    let (message, _) = refused_within(BEAM, limits);
    assert!(
        message.starts_with("m.flex:3:11: error: the energies are too large to derive: about 20 term operations over 2 coordinates, above the limit of 5"),
        "{message}"
    );
}

#[test]
fn the_models_and_the_256_element_mesh_are_far_inside_the_limits() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../model");
    let mut texts = Vec::new();
    for name in [
        "beam_particle",
        "beam_particle_seed",
        "flexible_link",
        "two_link_flexible",
        "beam_particle_8",
    ] {
        texts.push(std::fs::read_to_string(dir.join(format!("{name}.flex"))).unwrap());
    }
    let mesh = texts[4].replace("elements 8;", "elements 256;");
    assert_ne!(mesh, texts[4]);
    texts.push(mesh);
    // A fifth of each limit is enough for every one of them.
    let fifth = Limits {
        work: MAX_WORK / 5,
        derivation_work: MAX_DERIVATION_WORK / 5,
    };
    for text in &texts {
        let before = work_done();
        let model = Model::from_source_within(text, fifth)
            .unwrap_or_else(|d| panic!("{}", d.render("m.flex", text)));
        let work = work_done() - before;
        assert!(
            work * 5 < MAX_WORK,
            "{} needs {work} term products",
            model.name
        );
    }
}

#[test]
fn a_mesh_of_1024_elements_derives_element_by_element_and_is_refused_term_by_term() {
    let text = include_str!("../../../model/beam_particle_8.flex");
    // (4096 elements run in release: tests/at_scale.)
    let mesh = text.replace("elements 8;", "elements 1024;");
    // The kernels' derivation is one element's whatever the mesh: far inside the limit.
    let fifth = Limits {
        derivation_work: MAX_DERIVATION_WORK / 5,
        ..Limits::default()
    };
    let model = Model::from_source_within(&mesh, fifth)
        .unwrap_or_else(|d| panic!("{}", d.render("m.flex", &mesh)));
    assert_eq!(model.coordinates.len(), 2 * 1024 + 2);
    let lean = EquationsOfMotion::from_source_for_kernels(&mesh).expect("derives");
    let Form::Elements { elements: el, .. } = &lean.form else {
        panic!("a mesh held as its generic element");
    };
    assert!(lean.mass.is_empty() && lean.stiffness.is_empty());
    // The terms outside the elements read the hub angle and the particle only.
    assert_eq!(el.rest_coordinates.len(), 2);
    assert_eq!(el.rest.mass.len(), 2);
    // Term by term, every element's piece is a matrix over all 2050 coordinates: refused
    // (after the analysis, whose work is linear in the mesh).
    let (message, _) = refused(&mesh);
    assert!(
        message.contains("error: the energies are too large to derive term by term (a mesh is derived element by element for simulation and emission): about"),
        "{message}"
    );
    assert!(message.contains("over 2050 coordinates"), "{message}");
}
