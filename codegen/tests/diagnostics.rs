//! The diagnostics users see for broken models: every `model/fail/*.flex` is rendered and
//! compared with its committed `.stderr` (set `UPDATE_DIAGNOSTICS=1` to rewrite them, then review).

use flexlink_codegen::EquationsOfMotion;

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
            Ok(_) => panic!("{name} must not derive"),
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
