//! Snapshots of `flexlink derive`'s successful output for every shipped model (`model/*.flex`),
//! in its three formats: a change of the derivation or of a printer shows up in review as a
//! diff (CI runs with `INSTA_UPDATE=no`: a changed or missing snapshot fails). The JSON is
//! stored pretty-printed so that its diff reads entry by entry.

use std::process::Command;

/// `flexlink derive model/MODEL.flex --format FORMAT`, run from the workspace root, checked to
/// succeed with nothing on stderr.
fn derive(model: &str, format: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(["derive", &format!("model/{model}.flex"), "--format", format])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run flexlink: {e}"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stderr.is_empty(),
        "{model} {format}: {stderr}"
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// The three formats of one model, snapshot as `tests/snapshots/derive__MODEL_FORMAT.snap`.
/// `v` with every object's keys in alphabetical order: the snapshot holds what the JSON says,
/// whatever order the command prints its keys in.
fn sorted(v: serde_json::Value) -> serde_json::Value {
    match v {
        serde_json::Value::Object(map) => {
            let mut entries: Vec<(String, serde_json::Value)> = map.into_iter().collect();
            entries.sort_by(|a, b| a.0.cmp(&b.0));
            serde_json::Value::Object(entries.into_iter().map(|(k, v)| (k, sorted(v))).collect())
        }
        serde_json::Value::Array(items) => items.into_iter().map(sorted).collect(),
        other => other,
    }
}

fn snapshots(model: &str) {
    let settings = {
        let mut s = insta::Settings::clone_current();
        s.set_snapshot_path("../../snapshots");
        s.set_prepend_module_to_snapshot(false);
        s
    };
    settings.bind(|| {
        insta::assert_snapshot!(format!("derive__{model}_text"), derive(model, "text"));
        insta::assert_snapshot!(format!("derive__{model}_latex"), derive(model, "latex"));
        let json: serde_json::Value = serde_json::from_str(&derive(model, "json"))
            .unwrap_or_else(|e| panic!("{model}: not JSON: {e}"));
        let pretty = serde_json::to_string_pretty(&sorted(json)).unwrap();
        insta::assert_snapshot!(format!("derive__{model}_json"), pretty);
    });
}

#[test]
fn every_shipped_model_has_a_snapshot() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("model");
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            let stem = p.file_stem()?.to_str()?.to_string();
            (p.extension()? == "flex").then_some(stem)
        })
        .collect();
    found.sort();
    assert_eq!(
        found,
        [
            "beam_particle",
            "beam_particle_8",
            "beam_particle_seed",
            "flexible_link",
            "spatial_arm",
            "two_link_flexible"
        ],
        "a model was added or removed: give it a test below"
    );
}

#[test]
fn beam_particle() {
    snapshots("beam_particle");
}

#[test]
fn beam_particle_seed() {
    snapshots("beam_particle_seed");
}

#[test]
fn flexible_link() {
    snapshots("flexible_link");
}

#[test]
fn two_link_flexible() {
    snapshots("two_link_flexible");
}

#[test]
fn spatial_arm() {
    snapshots("spatial_arm");
}

/// 18 coordinates and the terms of each of the eight elements the particle may be in: about
/// 320 kB of text.
#[test]
fn beam_particle_8() {
    snapshots("beam_particle_8");
}
