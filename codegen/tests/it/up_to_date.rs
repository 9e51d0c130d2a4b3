//! The checked-in kernels in `generated/` must be exactly what `flexlink generate` writes now.

use std::path::Path;

use flexlink_codegen::printers::generate_workspace;

#[test]
fn generated_kernels_are_up_to_date() {
    // The repository: `generated/` and `model/` sit beside `codegen/`.
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let files = match generate_workspace(root) {
        Ok(files) => files,
        Err(e) => panic!("cannot generate the kernels: {e}"),
    };
    let stale: Vec<&str> = files
        .iter()
        .filter(|f| {
            std::fs::read_to_string(root.join(&f.path)).ok().as_deref() != Some(&f.contents)
        })
        .map(|f| f.path.as_str())
        .collect();
    let listed: Vec<&str> = files.iter().map(|f| f.path.as_str()).collect();
    let mut orphans = Vec::new();
    for entry in std::fs::read_dir(root.join("generated/src"))
        .into_iter()
        .flatten()
        .flatten()
    {
        let path = format!("generated/src/{}", entry.file_name().to_string_lossy());
        if !listed.contains(&path.as_str()) {
            orphans.push(path);
        }
    }
    assert!(
        stale.is_empty() && orphans.is_empty(),
        "generated/ is stale: run `cargo run -- generate` (differs: {stale:?}; no model: {orphans:?})"
    );
}
