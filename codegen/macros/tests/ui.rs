//! What users see when `flexlink_macros::model!` meets a broken model or is misused: one
//! message at the literal, the model's diagnostic exactly as `flexlink derive` renders it, and
//! no further error from the code using the module.

use std::path::Path;

/// The model files the cases expand, relative to this package and to the crate trybuild builds
/// them in.
const MODELS: [&str; 2] = ["tests/ui/arm_misspelt.flex", "tests/ui/arm_syntax.flex"];

/// A cargo configuration for trybuild's crate: the generator compiles without the optimisation
/// this workspace's tests give it. trybuild builds in a target directory of its own, so it
/// compiles the generator again either way, and the cases only run it on models that fail at
/// their first error: optimised, the compile costs far more than it saves.
const CARGO_CONFIG: &str = "[profile.dev.package.flexlink-codegen]\nopt-level = 0\n";

/// trybuild builds the cases as a crate of its own in `<target>/tests/trybuild/flexlink-macros/`, the
/// `CARGO_MANIFEST_DIR` that `model!` resolves paths against; the models are copied there under
/// the same relative paths, so the cases name them as a user's crate would name its own, and
/// [`CARGO_CONFIG`] goes to its `.cargo/config.toml`.
fn place_models() {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("the temporary directory is inside the target directory");
    let crate_dir = target.join("tests/trybuild/flexlink-macros");
    let config = crate_dir.join(".cargo/config.toml");
    let dir = config.parent().expect("a file has a directory");
    std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    std::fs::write(&config, CARGO_CONFIG).unwrap_or_else(|e| panic!("{}: {e}", config.display()));
    for model in MODELS {
        let to = crate_dir.join(model);
        let dir = to.parent().expect("a file has a directory");
        std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let from = Path::new(env!("CARGO_MANIFEST_DIR")).join(model);
        std::fs::copy(&from, &to).unwrap_or_else(|e| panic!("{}: {e}", from.display()));
    }
}

#[test]
fn macro_misuse_reports_one_error_at_the_literal() {
    place_models();
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/misspelt_name.rs");
    t.compile_fail("tests/ui/syntax_error.rs");
    t.compile_fail("tests/ui/missing_model.rs");
    t.compile_fail("tests/ui/not_a_string.rs");
}
