//! Snapshots of the emitted code of every model, so that any change of the generator's output
//! shows up in review as a diff (CI runs with `INSTA_UPDATE=no`: a changed or missing snapshot
//! fails).

use flexlink_codegen::{kernel_file, EquationsOfMotion};

fn emitted(file: &str) -> String {
    let source = format!("model/{file}");
    let path = format!("{}/{source}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let eom = EquationsOfMotion::from_source(&text)
        .unwrap_or_else(|d| panic!("{}", d.render(&source, &text)));
    kernel_file(&eom, &source).unwrap_or_else(|e| panic!("{source}: {e}"))
}

#[test]
fn beam_particle_kernel() {
    insta::assert_snapshot!("beam_particle", emitted("beam_particle.flex"));
}

#[test]
fn beam_particle_seed_kernel() {
    insta::assert_snapshot!("beam_particle_seed", emitted("beam_particle_seed.flex"));
}

#[test]
fn flexible_link_kernel() {
    insta::assert_snapshot!("flexible_link", emitted("flexible_link.flex"));
}
