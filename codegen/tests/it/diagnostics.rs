//! The diagnostics users see for broken models: every `model/fail/*.flex` is rendered and
//! compared with its committed `.stderr` (set `UPDATE_DIAGNOSTICS=1` to rewrite them, then review).
//! A file that derives must have warnings (a coordinate without inertia), rendered the same way.

use flexlink_codegen::{Diagnostics, EquationsOfMotion};

#[test]
fn failing_models_render_their_committed_diagnostics() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../model/fail");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("model/fail exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "flex"))
        .collect();
    files.sort();
    assert!(files.len() >= 5);
    let mut stale = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let name = format!("model/fail/{}", file.file_name().unwrap().to_string_lossy());
        let rendered = match EquationsOfMotion::from_source(&text) {
            Ok(eom) => {
                let items = eom.warnings();
                assert!(!items.is_empty(), "{name} must not derive without warnings");
                Diagnostics { items }.render_as("warning", &name, &text) + "\n"
            }
            Err(d) => d.render(&name, &text) + "\n",
        };
        let expected_path = file.with_extension("stderr");
        if std::env::var_os("UPDATE_DIAGNOSTICS").is_some() {
            std::fs::write(&expected_path, &rendered).unwrap();
            continue;
        }
        let expected = std::fs::read_to_string(&expected_path).unwrap_or_default();
        if expected != rendered {
            stale.push(format!(
                "{name}:\n--- expected\n{expected}--- got\n{rendered}"
            ));
        }
    }
    assert!(
        stale.is_empty(),
        "diagnostics changed:\n{}",
        stale.join("\n")
    );
}

/// `flexlink generate --model` and build scripts go through `kernel_file_from_path`: the same
/// rendering, against the path exactly as the caller wrote it (here relative to `codegen/`).
#[test]
fn generating_a_failing_model_renders_its_diagnostics_against_the_path_as_given() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../model/fail");
    for stem in ["syntax", "unknown_names", "shapes"] {
        let given = format!("../model/fail/{stem}.flex");
        let message =
            match flexlink_codegen::printers::kernel_file_from_path(std::path::Path::new(&given)) {
                Ok(_) => panic!("{given} must not generate"),
                Err(e) => e.to_string(),
            };
        let stderr = std::fs::read_to_string(dir.join(format!("{stem}.stderr"))).unwrap();
        let expected = stderr.replace("model/fail/", "../model/fail/");
        assert_eq!(message + "\n", expected, "{given}");
        let text = std::fs::read_to_string(dir.join(format!("{stem}.flex"))).unwrap();
        let items = flexlink_codegen::printers::kernel_items_from_source(&given, &text, 100);
        assert_eq!(
            items.map(|_| ()).map_err(|e| e.to_string() + "\n"),
            Err(expected)
        );
    }
    let missing =
        flexlink_codegen::printers::kernel_file_from_path(std::path::Path::new("model/none.flex"));
    let message = missing.map(|_| ()).map_err(|e| e.to_string());
    assert!(
        message
            .as_ref()
            .is_err_and(|m| m.starts_with("cannot read model `model/none.flex`: ")),
        "{message:?}"
    );
}

#[test]
fn a_model_file_generates_with_the_path_as_given_in_its_header() {
    let file = flexlink_codegen::printers::kernel_file_from_path(std::path::Path::new(
        "../tests/ui/mesh_model.flex",
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(file.starts_with(
        "// @generated from ../tests/ui/mesh_model.flex by flexlink generate; do not edit.\n"
    ));
}

/// An error of emission (not of the model language) names the file it comes from.
#[test]
fn an_emission_error_names_the_model_file() {
    let text = "model clash; coord n; potential = 1/2*n^2;";
    let e = flexlink_codegen::kernel_file_from_source("model/clash.flex", text)
        .map(|_| ())
        .map_err(|e| e.to_string());
    assert_eq!(
        e,
        Err("model/clash.flex: error: generated name `N` is used twice; rename the declaration that produces it".into())
    );
    let expansion = flexlink_codegen::expand_model("model/clash.flex", text, 100);
    assert_eq!(expansion.error, e.err());
}
