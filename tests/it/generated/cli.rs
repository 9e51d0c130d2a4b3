//! `flexlink generate`: writes, checks, and refuses to run outside a workspace root.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn flexlink(dir: &Path, args: &[&str]) -> Output {
    match Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .current_dir(dir)
        .output()
    {
        Ok(out) => out,
        Err(e) => panic!("cannot run flexlink: {e}"),
    }
}

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        panic!("cannot create {}: {e}", dir.display());
    }
    dir
}

#[test]
fn check_passes_on_the_checked_in_kernels() {
    let out = flexlink(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        &["generate", "--check"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("up to date"));
}

#[test]
fn generate_writes_what_check_then_accepts() {
    let dir = scratch_dir("generate");
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("model/beam_particle.flex");
    let setup = std::fs::create_dir_all(dir.join("model"))
        .and_then(|()| std::fs::create_dir_all(dir.join("generated/src")))
        .and_then(|()| std::fs::copy(&model, dir.join("model/beam_particle.flex")));
    if let Err(e) = setup {
        panic!("cannot set up {}: {e}", dir.display());
    }

    let stale = flexlink(&dir, &["generate", "--check"]);
    assert_eq!(stale.status.code(), Some(1));
    let message = String::from_utf8_lossy(&stale.stderr);
    assert!(
        message.contains("generated/src/beam_particle.rs"),
        "{message}"
    );
    assert!(message.contains("run `cargo run -- generate`"), "{message}");
    assert!(
        !dir.join("generated/src/beam_particle.rs").exists(),
        "--check must not write"
    );

    let written = flexlink(&dir, &["generate"]);
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    let text =
        std::fs::read_to_string(dir.join("generated/src/beam_particle.rs")).unwrap_or_default();
    assert!(text.starts_with(
        "// @generated from model/beam_particle.flex by flexlink generate; do not edit.\n"
    ));
    let lib = std::fs::read_to_string(dir.join("generated/src/lib.rs")).unwrap_or_default();
    assert!(lib.contains("pub mod beam_particle;"), "{lib}");

    let ok = flexlink(&dir, &["generate", "--check"]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generate_outside_a_workspace_root_fails_clearly() {
    let dir = scratch_dir("no-root");
    let out = flexlink(&dir, &["generate"]);
    assert_eq!(out.status.code(), Some(1));
    let message = String::from_utf8_lossy(&out.stderr);
    assert!(
        message.contains("run `flexlink generate` from the workspace root"),
        "{message}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
