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

#[test]
fn generate_model_writes_the_macro_expansion_to_any_path_the_same_every_time() {
    let dir = scratch_dir("generate-model");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let setup = std::fs::create_dir_all(dir.join("model"))
        .and_then(|()| std::fs::create_dir_all(dir.join("src")))
        .and_then(|()| {
            std::fs::copy(
                root.join("model/beam_particle.flex"),
                dir.join("model/arm.flex"),
            )
        });
    if let Err(e) = setup {
        panic!("cannot set up {}: {e}", dir.display());
    }
    let args = [
        "generate",
        "--model",
        "model/arm.flex",
        "--out",
        "src/arm.rs",
    ];
    let first = flexlink(&dir, &args);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let written = std::fs::read(dir.join("src/arm.rs")).unwrap_or_default();
    // The same text `model!("model/arm.flex")` expands to, formatted under the header that
    // names the model as given (a unit test of the generator ties the two byte for byte).
    let text = std::fs::read_to_string(dir.join("model/arm.flex")).unwrap_or_default();
    let expected = flexlink::codegen::kernel_file_from_source("model/arm.flex", &text)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        written == expected.as_bytes(),
        "bytes differ from the expansion"
    );
    assert!(expected
        .starts_with("// @generated from model/arm.flex by flexlink generate; do not edit.\n"));
    // Everything but the model's path matches the checked-in module of the same model.
    let checked_in = std::fs::read_to_string(root.join("generated/src/beam_particle.rs"))
        .unwrap_or_default()
        .replacen("model/beam_particle.flex", "model/arm.flex", 1);
    assert!(
        checked_in == expected,
        "differs from generated/src/beam_particle.rs"
    );

    let second = flexlink(&dir, &args);
    assert!(second.status.success());
    assert!(std::fs::read(dir.join("src/arm.rs")).unwrap_or_default() == written);
    let check = flexlink(
        &dir,
        &[
            "generate",
            "--check",
            "--model",
            "model/arm.flex",
            "--out",
            "src/arm.rs",
        ],
    );
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generate_model_reports_a_broken_model_once_and_writes_nothing() {
    let dir = scratch_dir("generate-broken");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let setup = std::fs::create_dir_all(dir.join("model"))
        .and_then(|()| {
            std::fs::copy(
                root.join("model/fail/shapes.flex"),
                dir.join("model/shapes.flex"),
            )
        })
        .and_then(|_| std::fs::write(dir.join("shapes.rs"), "// an earlier version\n"));
    if let Err(e) = setup {
        panic!("cannot set up {}: {e}", dir.display());
    }
    let out = flexlink(
        &dir,
        &[
            "generate",
            "--model",
            "model/shapes.flex",
            "--out",
            "shapes.rs",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    // Exactly the committed rendering, the path as given.
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected = std::fs::read_to_string(root.join("model/fail/shapes.stderr"))
        .unwrap_or_default()
        .replace("model/fail/", "model/");
    assert_eq!(stderr, expected);
    assert!(String::from_utf8_lossy(&out.stdout).is_empty());
    let kept = std::fs::read_to_string(dir.join("shapes.rs")).unwrap_or_default();
    assert_eq!(
        kept, "// an earlier version\n",
        "the old output must survive"
    );

    let missing = flexlink(
        &dir,
        &["generate", "--model", "model/none.flex", "--out", "none.rs"],
    );
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr)
        .starts_with("error: cannot read model `model/none.flex`: "));
    assert!(!dir.join("none.rs").exists());
    let alone = flexlink(&dir, &["generate", "--model", "model/shapes.flex"]);
    assert_eq!(alone.status.code(), Some(2), "--model needs --out");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generate_model_lang_c_writes_a_header_and_a_source_that_check_accepts() {
    let dir = scratch_dir("generate-c");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let setup = std::fs::create_dir_all(dir.join("model"))
        .and_then(|()| std::fs::create_dir_all(dir.join("out")))
        .and_then(|()| {
            std::fs::copy(
                root.join("model/beam_particle.flex"),
                dir.join("model/beam_particle.flex"),
            )
        });
    if let Err(e) = setup {
        panic!("cannot set up {}: {e}", dir.display());
    }
    let args = [
        "generate",
        "--model",
        "model/beam_particle.flex",
        "--lang",
        "c",
        "--out",
        "out",
    ];
    let first = flexlink(&dir, &args);
    assert!(first.status.success(), "{first:?}");
    assert!(String::from_utf8_lossy(&first.stdout).starts_with("wrote "));
    let header = std::fs::read_to_string(dir.join("out/beam_particle.h")).unwrap_or_default();
    let source = std::fs::read_to_string(dir.join("out/beam_particle.c")).unwrap_or_default();
    let text = std::fs::read_to_string(root.join("model/beam_particle.flex")).unwrap_or_default();
    let files = flexlink_codegen::c_files_from_source("model/beam_particle.flex", &text)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((&header, &source), (&files.header, &files.source));
    for file in [&header, &source] {
        assert!(file.starts_with(
            "// @generated from model/beam_particle.flex by flexlink generate; do not edit.\n"
        ));
    }
    let again = flexlink(&dir, &args);
    assert!(String::from_utf8_lossy(&again.stdout).starts_with("unchanged: "));
    let mut check_args = args.to_vec();
    check_args.push("--check");
    assert!(flexlink(&dir, &check_args).status.success());
    let edited = std::fs::write(dir.join("out/beam_particle.c"), source.replace("t0", "t1"));
    assert!(edited.is_ok());
    let stale = flexlink(&dir, &check_args);
    assert_eq!(stale.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&stale.stderr).contains("beam_particle.c` is stale"));

    let not_a_dir = flexlink(
        &dir,
        &[
            "generate",
            "--model",
            "model/beam_particle.flex",
            "--lang",
            "c",
            "--out",
            "out/beam_particle.h",
        ],
    );
    assert_eq!(not_a_dir.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&not_a_dir.stderr).contains("is not a directory"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generate_model_lang_c_reports_a_broken_model_and_writes_nothing() {
    let dir = scratch_dir("generate-c-broken");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let setup = std::fs::create_dir_all(dir.join("model"))
        .and_then(|()| std::fs::create_dir_all(dir.join("out")))
        .and_then(|()| {
            std::fs::copy(
                root.join("model/fail/shapes.flex"),
                dir.join("model/shapes.flex"),
            )
        })
        .and_then(|_| std::fs::write(dir.join("out/shapes.h"), "/* an earlier version */\n"));
    if let Err(e) = setup {
        panic!("cannot set up {}: {e}", dir.display());
    }
    let out = flexlink(
        &dir,
        &[
            "generate",
            "--model",
            "model/shapes.flex",
            "--lang",
            "c",
            "--out",
            "out",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected = std::fs::read_to_string(root.join("model/fail/shapes.stderr"))
        .unwrap_or_default()
        .replace("model/fail/", "model/");
    assert_eq!(stderr, expected);
    let kept = std::fs::read_to_string(dir.join("out/shapes.h")).unwrap_or_default();
    assert_eq!(kept, "/* an earlier version */\n");
    assert!(!dir.join("out/shapes.c").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
