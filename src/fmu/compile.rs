//! The FMU's shared library, compiled from its `sources/` by the system C compiler (`cc`, or
//! the one `CC` names) in a scratch directory that is removed afterwards.

use std::path::PathBuf;
use std::process::Command;

use super::version::FmiVersion;

/// Why the shared library was not built.
#[derive(Debug, thiserror::Error)]
pub enum CompileError {
    /// The compiler does not start: not installed, or not on `PATH`.
    #[error(
        "no C compiler `{compiler}` ({source}); install one (e.g. `gcc`), set `CC`, or pass \
         `--source-only` to ship the sources alone"
    )]
    NoCompiler {
        /// The compiler's command.
        compiler: String,
        /// Why it did not start.
        source: std::io::Error,
    },
    /// The compiler ran and failed.
    #[error("`{compiler}` failed to compile the FMU's sources:\n{stderr}")]
    Failed {
        /// The compiler's command.
        compiler: String,
        /// What it printed.
        stderr: String,
    },
    /// The scratch directory cannot be used.
    #[error("cannot use the scratch directory `{path}`: {source}")]
    Scratch {
        /// The directory.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// Where a platform's binary goes inside an FMU, and its file extension.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Platform {
    /// `linux`, `darwin` or `win`.
    pub os: &'static str,
    /// `x86_64`, `aarch64`, ...
    pub arch: &'static str,
    /// `so`, `dylib` or `dll`.
    pub extension: &'static str,
}

impl Platform {
    /// The platform this program runs on.
    pub fn host() -> Platform {
        let (os, extension) = match std::env::consts::OS {
            "macos" => ("darwin", "dylib"),
            "windows" => ("win", "dll"),
            _ => ("linux", "so"),
        };
        Platform {
            os,
            arch: std::env::consts::ARCH,
            extension,
        }
    }

    /// The folder under `binaries/`: FMI 2 names it by the pointer width (`linux64`), FMI 3
    /// by architecture and system (`x86_64-linux`).
    pub fn folder(&self, version: FmiVersion) -> String {
        match version {
            FmiVersion::Two => {
                let bits = if cfg!(target_pointer_width = "64") {
                    "64"
                } else {
                    "32"
                };
                format!("{}{bits}", self.os)
            }
            FmiVersion::Three => {
                let os = if self.os == "win" { "windows" } else { self.os };
                format!("{}-{os}", self.arch)
            }
        }
    }
}

/// The compiler's command: `CC` when set, otherwise `cc`.
pub fn compiler() -> String {
    std::env::var("CC")
        .ok()
        .filter(|c| !c.trim().is_empty())
        .unwrap_or_else(|| "cc".into())
}

/// Compiles the `.c` files among `sources` (name, contents) into a shared library and returns
/// its bytes.
pub fn shared_library(
    name: &str,
    sources: &[(String, &[u8])],
    platform: &Platform,
) -> Result<Vec<u8>, CompileError> {
    let dir = scratch_dir(name);
    let result = compile_in(&dir, name, sources, platform);
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// [`shared_library`] in the scratch directory `dir`.
fn compile_in(
    dir: &std::path::Path,
    name: &str,
    sources: &[(String, &[u8])],
    platform: &Platform,
) -> Result<Vec<u8>, CompileError> {
    let scratch = |source| CompileError::Scratch {
        path: dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(scratch)?;
    for (file, data) in sources {
        std::fs::write(dir.join(file), data).map_err(scratch)?;
    }
    let cc = compiler();
    // `CC` may carry flags (`CC="gcc -m64"`): the first word is the program.
    let mut words = cc.split_whitespace();
    let program = words.next().unwrap_or("cc").to_string();
    let library = dir.join(format!("{name}.{}", platform.extension));
    let mut command = Command::new(&program);
    command
        .args(words)
        .args(["-std=c99", "-O2", "-shared", "-fPIC", "-fvisibility=hidden"])
        .arg("-o")
        .arg(&library)
        .current_dir(dir);
    for (file, _) in sources.iter().filter(|(f, _)| f.ends_with(".c")) {
        command.arg(file);
    }
    command.arg("-lm");
    let output = command
        .output()
        .map_err(|source| CompileError::NoCompiler {
            compiler: cc.clone(),
            source,
        })?;
    if !output.status.success() {
        return Err(CompileError::Failed {
            compiler: cc,
            stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
        });
    }
    std::fs::read(&library).map_err(scratch)
}

/// A fresh scratch directory for one compilation.
fn scratch_dir(name: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, Ordering::Relaxed);
    std::env::temp_dir().join(format!("flexlink-fmu-{name}-{}-{n}", std::process::id()))
}
