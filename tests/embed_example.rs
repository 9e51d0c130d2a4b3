//! `examples/embed` works from outside this repository: copied to a temporary directory with
//! its path dependencies made absolute, it builds and runs, and its energy balance closes.
//!
//! It builds in this workspace's target directory with this workspace's profiles appended to
//! its manifest, so the registry crates the workspace's own tests compiled (nalgebra, syn and
//! the rest) are reused instead of built again. This workspace's own crates do compile again:
//! outside their workspace cargo gives them other metadata (it hashes a path dependency's
//! path relative to the workspace root). As they compile anyway, they compile without the
//! optimisation the workspace's tests give them: the example derives one small model and runs
//! it for 5 s, and optimising the generator and the runtime costs more than it saves.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Copies the files of `from` (not its `target/` or lock file) into `to`.
fn copy_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let name = entry.file_name();
        if name == "target" || name == "Cargo.lock" {
            continue;
        }
        let path = entry.path();
        if path.is_dir() {
            copy_tree(&path, &to.join(&name))?;
        } else {
            std::fs::copy(&path, to.join(&name))?;
        }
    }
    Ok(())
}

/// The manifest with every `path = "..."` made absolute against `base`.
fn absolute_paths(manifest: &str, base: &Path) -> String {
    let mut out = String::with_capacity(manifest.len());
    let mut rest = manifest;
    while let Some(at) = rest.find("path = \"") {
        let (head, tail) = rest.split_at(at + "path = \"".len());
        out.push_str(head);
        let end = tail.find('"').unwrap_or(tail.len());
        let absolute = base.join(&tail[..end]);
        let absolute = absolute.canonicalize().unwrap_or(absolute);
        out.push_str(&absolute.display().to_string());
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// The `[profile...]` tables of a manifest, so that a crate built with them compiles its
/// registry dependencies exactly as the workspace does; the tables of the workspace's own
/// crates (`[profile.dev.package.flexlink...]`) are left out, see the module's comment.
fn profiles(manifest: &str) -> String {
    let mut out = String::from("\n");
    let mut inside = false;
    for line in manifest.lines() {
        if line.starts_with('[') {
            inside =
                line.starts_with("[profile.") && !line.starts_with("[profile.dev.package.flexlink");
        }
        if inside {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

#[test]
fn the_embed_example_builds_and_runs_outside_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let example = root.join("examples/embed");
    // Outside this repository, so that nothing resolves against it by accident.
    let scratch: PathBuf =
        std::env::temp_dir().join(format!("flexlink-embed-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    if let Err(e) = copy_tree(&example, &scratch) {
        panic!(
            "cannot copy {} to {}: {e}",
            example.display(),
            scratch.display()
        );
    }
    let manifest = std::fs::read_to_string(example.join("Cargo.toml")).unwrap_or_default();
    let mut rewritten = absolute_paths(&manifest, &example);
    assert!(!rewritten.contains("\"../"), "{rewritten}");
    // The features this workspace's own dependencies unify to (its dev-dependencies enable
    // `serde/alloc` and `approx/std`): with them the example's graph compiles serde, approx and
    // nalgebra exactly as the workspace did, and reuses them. Nothing of the example uses them.
    rewritten = rewritten.replacen(
        "[dependencies]\n",
        "[dependencies]\napprox = \"0.5\"\nserde = { version = \"1\", features = [\"alloc\"] }\n",
        1,
    );
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap_or_default();
    rewritten.push_str(&profiles(&workspace));
    // The workspace's lock file pins the versions its own tests ran with.
    let written = std::fs::write(scratch.join("Cargo.toml"), &rewritten)
        .and_then(|()| std::fs::copy(root.join("Cargo.lock"), scratch.join("Cargo.lock")));
    if let Err(e) = written {
        panic!("cannot write the manifest in {}: {e}", scratch.display());
    }

    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("the temporary directory is inside the target directory");
    let out = Command::new(cargo)
        .args(["run", "--quiet"])
        .current_dir(&scratch)
        .env("CARGO_TARGET_DIR", target)
        .output();
    let out = match out {
        Ok(out) => out,
        Err(e) => panic!("cannot run cargo: {e}"),
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );

    // The final state, then `energy change .. = motor .. + damper ..` and its error.
    assert!(stdout.contains("state at t = 5:"), "{stdout}");
    assert!(stdout.contains("theta = "), "{stdout}");
    let number_after = |label: &str| -> f64 {
        stdout
            .split(label)
            .nth(1)
            .and_then(|s| s.split_whitespace().next())
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::NAN)
    };
    let motor = number_after("motor ");
    let damper = number_after("damper ");
    let error = number_after("balance error ");
    assert!(motor > 0.0 && damper < 0.0, "{stdout}");
    assert!(error.abs() < 1e-8 * motor, "{stdout}");
    let _ = std::fs::remove_dir_all(&scratch);
}
