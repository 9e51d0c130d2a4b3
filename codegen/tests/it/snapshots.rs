//! Snapshots of the emitted code of every model, so that any change of the generator's output
//! shows up in review as a diff (CI runs with `INSTA_UPDATE=no`: a changed or missing snapshot
//! fails).

use flexlink_codegen::{printers::kernel_file, EquationsOfMotion};

/// Asserts a snapshot stored as `codegen/tests/snapshots/generated_snapshots__NAME.snap`.
macro_rules! assert_generated_snapshot {
    ($name:literal, $value:expr) => {
        insta::with_settings!({
            snapshot_path => "../snapshots",
            prepend_module_to_snapshot => false,
        }, {
            insta::assert_snapshot!(concat!("generated_snapshots__", $name), $value);
        })
    };
}

fn emitted(file: &str) -> String {
    let source = format!("model/{file}");
    let path = format!("{}/../{source}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let eom = EquationsOfMotion::from_source(&text)
        .unwrap_or_else(|d| panic!("{}", d.render(&source, &text)));
    kernel_file(&eom, &source).unwrap_or_else(|e| panic!("{source}: {e}"))
}

#[test]
fn beam_particle_kernel() {
    assert_generated_snapshot!("beam_particle", emitted("beam_particle.flex"));
}

#[test]
fn beam_particle_seed_kernel() {
    assert_generated_snapshot!("beam_particle_seed", emitted("beam_particle_seed.flex"));
}

#[test]
fn flexible_link_kernel() {
    assert_generated_snapshot!("flexible_link", emitted("flexible_link.flex"));
}

#[test]
fn two_link_flexible_kernel() {
    assert_generated_snapshot!("two_link_flexible", emitted("two_link_flexible.flex"));
}

/// The eight-element model's file is too long to review as a snapshot (`generated/` and its
/// up-to-date test pin it); its header with the operation counts of the shared part and of
/// each element is what a change of the generator shows here.
#[test]
fn beam_particle_8_header() {
    let text = emitted("beam_particle_8.flex");
    let header: Vec<&str> = text.lines().take_while(|l| l.starts_with("// ")).collect();
    assert_generated_snapshot!("beam_particle_8_header", header.join("\n"));
}

/// The C header of `beam_particle` (`generate --model ... --lang c`): macros with units,
/// structs and prototypes with the Rust module's documentation. The source file holds the same
/// statements as the Rust module, which the snapshot above shows; the C test compares values.
#[test]
fn beam_particle_c_header() {
    let source = "model/beam_particle.flex";
    let path = format!("{}/../{source}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let files = flexlink_codegen::c_files_from_source(source, &text)
        .unwrap_or_else(|e| panic!("{source}: {e}"));
    assert_generated_snapshot!("beam_particle_c_header", files.header);
}
