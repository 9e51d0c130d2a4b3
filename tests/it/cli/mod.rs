//! The conventions every command of the `flexlink` binary follows: defaults and the names
//! defaulted, every bad name reported at once, one JSON form of complex numbers, vectors in
//! model order, exit codes; and the evaluators of the commands that evaluate a model.

mod conventions;
mod evaluator;

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the binary in the source tree.
pub(crate) fn flexlink(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("flexlink runs")
}

/// A fresh scratch directory for one test.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "flexlink-conventions-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// The JSON on stdout of a run that must succeed.
pub(crate) fn json(args: &[&str]) -> serde_json::Value {
    let out = flexlink(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

/// The text on stdout of a run that must succeed.
pub(crate) fn text(args: &[&str]) -> String {
    let out = flexlink(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The exit code and stderr of a run.
pub(crate) fn failing(args: &[&str]) -> (Option<i32>, String) {
    let out = flexlink(args);
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
