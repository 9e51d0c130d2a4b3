//! The documented commands, run: every shell command shown in README.md, docs/*.md,
//! scenarios/README.md and examples/*/README.md runs against the built `flexlink`, and the
//! output the docs show is compared with what it prints, so a doc that drifts fails the suite.
//!
//! What counts as a command: an indented (4-space) block or a fenced `sh` block whose first line
//! starts with `$ ` or with a command word (`cargo`, `flexlink`, `sh`, `python3`, `cc`, ...).
//! Synopses and listings that are not meant to be run go in a `text` fence. In a block:
//!
//! - a line `$ COMMAND` is followed by the output the command prints (stdout, then stderr);
//!   a block without any `$ ` line is a script whose output is not shown, run as one (`sh -e`);
//! - a line ending in `\` continues on the next;
//! - an output line `...` stands for any number of lines the doc leaves out;
//! - a number written `~1.23` in an output is a measurement (a time, a count that depends on the
//!   host) and matches any number;
//! - a last output line `(exit code N)` is the exit status the command must end with; without
//!   it, 0.
//!
//! `cargo run --release -- ARGS` and `target/release/flexlink ARGS` run the binary cargo built
//! for this test with `ARGS` (a script's `cargo build --release` is left out for the same
//! reason); paths under `/tmp/` go to a temporary directory. Each doc file's
//! commands run in order in a temporary directory of their own holding copies of the
//! repository's `model/`, `scenarios/`, `examples/`, `generated/`, `docs/` and `tests/data/`,
//! so a command can read any of them and write anything without touching the repository.
//! Commands that cannot run here are in [`SKIPPED`], each with the reason.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Commands not run, by the start of their text in the doc, and why.
const SKIPPED: &[(&str, &str)] = &[
    (
        "cargo test --release --test it generated::scaling",
        "the scaling report builds generated modules with rustc at -O3: minutes",
    ),
    (
        "cargo test",
        "the test suite itself: this test is part of it",
    ),
    (
        "cargo bench",
        "criterion benches take minutes; they measure, there is nothing to compare",
    ),
    (
        "cargo +nightly fuzz",
        "needs a nightly toolchain and runs until stopped",
    ),
    (
        "cargo build --release; mkdir -p /tmp/m8",
        "the eight-element comparison: a dopri5 reference run of 5 million steps, minutes",
    ),
    (
        "cargo run --release --example",
        "a measurement: the fastest of many timed runs",
    ),
    (
        "sh benches/",
        "benches: needs SymPy (`pip install sympy`) and takes minutes",
    ),
    (
        "python3 benches/",
        "the SymPy baseline: needs SymPy (`pip install sympy`)",
    ),
    ("valgrind", "a measurement of instructions, needs valgrind"),
    (
        "FLEXLINK_SCALING_N=",
        "builds generated modules with rustc at -O3: minutes",
    ),
    (
        "/usr/bin/time -v target/release/flexlink simulate scenarios/default_64_elements.toml",
        "a measurement of the release build, minutes in the test profile",
    ),
];

/// The build step a script may start with: the test runs the binary cargo built for it, so the
/// step is left out.
const BUILD_STEP: &str = "cargo build --release";

/// Commands that need a tool besides `sh` and `flexlink`, by the start of their text, and the
/// tool: skipped when it is not installed, except under `CI=true`, where every one must run.
const NEEDS_TOOL: &[(&str, &str)] = &[
    ("cc ", "cc"),
    ("/tmp/beam_particle_c", "cc"),
    ("python3 ", "python3"),
    ("/usr/bin/time ", "/usr/bin/time"),
];

/// Words a command block may start with.
const COMMAND_WORDS: &[&str] = &[
    "cargo ",
    "flexlink ",
    "sh ",
    "python3 ",
    "cc ",
    "/usr/bin/time ",
    "valgrind ",
    "FLEXLINK_",
    "mkdir ",
];

/// The repository's directories a documented command may read.
const COPIED: &[&str] = &[
    "model",
    "scenarios",
    "examples",
    "generated",
    "docs",
    "tests/data",
];

/// One documented command and what the doc says it prints.
#[derive(Debug)]
struct DocCommand {
    /// The doc file, relative to the repository.
    file: String,
    /// The line of the command in the doc (1-based).
    line: usize,
    /// The command as the doc shows it, continuation lines joined.
    text: String,
    /// The output the doc shows, with the line of its first row, if any.
    output: Option<(usize, Vec<String>)>,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// README.md, docs/*.md, scenarios/README.md and examples/*/README.md.
fn doc_files() -> Vec<String> {
    let root = repo();
    let mut files = vec!["README.md".to_owned(), "scenarios/README.md".to_owned()];
    let names = |dir: &str| -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(root.join(dir))
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .collect();
        names.sort();
        names
    };
    for name in names("docs") {
        if name.ends_with(".md") {
            files.push(format!("docs/{name}"));
        }
    }
    for name in names("examples") {
        if root
            .join("examples")
            .join(&name)
            .join("README.md")
            .is_file()
        {
            files.push(format!("examples/{name}/README.md"));
        }
    }
    files
}

/// The code blocks of a markdown text that are shell commands: `(first line, lines)`.
fn command_blocks(text: &str) -> Vec<(usize, Vec<String>)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut blocks = Vec::new();
    let mut i = 0;
    let mut previous_blank = true;
    while i < lines.len() {
        let line = lines[i];
        if let Some(info) = line.trim_start().strip_prefix("```") {
            let shell = matches!(info.trim(), "sh" | "shell" | "console" | "bash");
            let start = i + 1;
            i += 1;
            while i < lines.len() && !lines[i].trim_start().starts_with("```") {
                i += 1;
            }
            if shell {
                let body = lines[start..i].iter().map(|l| l.to_string()).collect();
                blocks.push((start + 1, body));
            }
            i += 1;
            previous_blank = false;
            continue;
        }
        if previous_blank && line.starts_with("    ") {
            let start = i;
            let mut end = i;
            while i < lines.len() && (lines[i].starts_with("    ") || lines[i].trim().is_empty()) {
                if !lines[i].trim().is_empty() {
                    end = i + 1;
                }
                i += 1;
            }
            let body: Vec<String> = lines[start..end]
                .iter()
                .map(|l| l.get(4..).unwrap_or("").to_string())
                .collect();
            let first = body[0].strip_prefix("$ ").unwrap_or(&body[0]);
            if body[0].starts_with("$ ") || COMMAND_WORDS.iter().any(|w| first.starts_with(w)) {
                blocks.push((start + 1, body));
            }
            i = end;
            previous_blank = false;
            continue;
        }
        previous_blank = line.trim().is_empty();
        i += 1;
    }
    blocks
}

/// The commands of one block: each `$ ` line with the output shown after it, or, in a block
/// without prompts, the whole block as one script.
fn commands_of(file: &str, first_line: usize, block: &[String]) -> Vec<DocCommand> {
    if !block.iter().any(|l| l.starts_with("$ ")) {
        return vec![DocCommand {
            file: file.to_owned(),
            line: first_line,
            text: block.join("\n"),
            output: None,
        }];
    }
    let mut commands: Vec<DocCommand> = Vec::new();
    let mut i = 0;
    while i < block.len() {
        let line = &block[i];
        let Some(command) = line.strip_prefix("$ ") else {
            if let Some((_, out)) = commands.last_mut().and_then(|c| c.output.as_mut()) {
                out.push(line.trim_end().to_owned());
            }
            i += 1;
            continue;
        };
        let start = i;
        let mut text = command.trim_end().to_owned();
        while text.ends_with('\\') && i + 1 < block.len() {
            i += 1;
            text.push('\n');
            text.push_str(block[i].trim_end());
        }
        i += 1;
        commands.push(DocCommand {
            file: file.to_owned(),
            line: first_line + start,
            text,
            output: Some((first_line + i, Vec::new())),
        });
    }
    for command in &mut commands {
        if let Some((_, out)) = &mut command.output {
            while out.last().is_some_and(|l| l.is_empty()) {
                out.pop();
            }
        }
    }
    commands
}

/// Whether `actual` matches one expected line: literal text, `~NUMBER` for any number.
fn line_matches(expected: &str, actual: &str) -> bool {
    let mut rest = actual.trim_end();
    let mut pieces = expected.trim_end().split('~');
    let first = pieces.next().unwrap_or("");
    let Some(after) = rest.strip_prefix(first) else {
        return false;
    };
    rest = after;
    for piece in pieces {
        // `piece` starts with the number the doc shows; skip it and the one printed.
        let shown = number_len(piece);
        if shown == 0 {
            // A `~` that is not a marker.
            let Some(after) = rest.strip_prefix('~').and_then(|r| r.strip_prefix(piece)) else {
                return false;
            };
            rest = after;
            continue;
        }
        let printed = number_len(rest);
        if printed == 0 {
            return false;
        }
        let Some(after) = rest[printed..].strip_prefix(&piece[shown..]) else {
            return false;
        };
        rest = after;
    }
    rest.is_empty()
}

/// The length of the number at the start of `s` (`-1.5e-3`, `12`, `0.54`), 0 if none.
fn number_len(s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'-' || b[i] == b'+') {
        i += 1;
    }
    let digits_start = i;
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i == digits_start || !b[digits_start..i].iter().any(u8::is_ascii_digit) {
        return 0;
    }
    if i < b.len() && b[i] == b'e' {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'-' || b[j] == b'+') {
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            i = j;
        }
    }
    i
}

/// Whether the expected lines (with `...` for any run of lines) match the actual ones; if not,
/// the index of the first expected line that could not be matched.
fn lines_match(expected: &[String], actual: &[&str]) -> Result<(), usize> {
    fn go(e: &[String], a: &[&str], at: usize, worst: &mut usize) -> bool {
        match e.first() {
            None => {
                if !a.is_empty() {
                    *worst = (*worst).max(at);
                }
                a.is_empty()
            }
            Some(line) if line.trim() == "..." => {
                (0..=a.len()).any(|k| go(&e[1..], &a[k..], at + 1, worst))
            }
            Some(line) => {
                if a.first().is_some_and(|first| line_matches(line, first)) {
                    go(&e[1..], &a[1..], at + 1, worst)
                } else {
                    *worst = (*worst).max(at);
                    false
                }
            }
        }
    }
    let mut worst = 0;
    if go(expected, actual, 0, &mut worst) {
        Ok(())
    } else {
        Err(worst)
    }
}

/// Copies `from` into `to`, leaving out `target/` directories.
fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let path = entry.path();
        let dest = to.join(entry.file_name());
        if path.is_dir() {
            if entry.file_name() != "target" {
                copy_tree(&path, &dest);
            }
        } else {
            std::fs::copy(&path, &dest).unwrap();
        }
    }
}

/// A fresh working directory with the repository's inputs copied in and `flexlink` on a
/// `bin/` of its own.
fn workdir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexlink-docs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in COPIED {
        copy_tree(&repo().join(sub), &dir.join("work").join(sub));
    }
    std::fs::create_dir_all(dir.join("bin")).unwrap();
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_flexlink"), dir.join("bin/flexlink")).unwrap();
    dir
}

/// Why a command (or script) is not run, if it is not: when one of its lines is skipped, or
/// needs a tool that is not installed (outside CI).
fn skip_reason(text: &str, ci: bool) -> Option<String> {
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    for line in &lines {
        if let Some((_, why)) = SKIPPED.iter().find(|(start, _)| line.starts_with(start)) {
            return Some((*why).to_owned());
        }
        for (start, tool) in NEEDS_TOOL {
            if line.starts_with(start) && !ci && !installed(tool) {
                return Some(format!(
                    "needs `{tool}`, not installed here (CI=true runs it)"
                ));
            }
        }
    }
    None
}

/// Whether `tool` runs (`--version` is answered by cc, python3 and GNU time alike).
fn installed(tool: &str) -> bool {
    Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The command line the shell runs for a documented one.
fn shell_text(text: &str, tmp: &Path) -> String {
    let text: Vec<String> = text
        .lines()
        .map(|l| match l.trim_start().strip_prefix(BUILD_STEP) {
            Some(rest) => format!("true{rest}"),
            None => l.to_owned(),
        })
        .collect();
    let text = text
        .join("\n")
        .replace("cargo run --release -- ", "flexlink ")
        .replace("target/release/flexlink", "flexlink");
    text.replace("/tmp/", &format!("{}/", tmp.display()))
}

/// Runs the commands of one doc file in order; returns the differences found.
fn check_file(file: &str, ci: bool) -> (Vec<String>, usize, Vec<String>) {
    let text = std::fs::read_to_string(repo().join(file)).unwrap();
    let commands: Vec<DocCommand> = command_blocks(&text)
        .iter()
        .flat_map(|(line, block)| commands_of(file, *line, block))
        .collect();
    let mut failures = Vec::new();
    let mut skipped = Vec::new();
    let mut ran = 0;
    if commands.is_empty() {
        return (failures, ran, skipped);
    }
    let dir = workdir(&file.replace('/', "_"));
    let path = format!(
        "{}:{}",
        dir.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    for command in &commands {
        if let Some(why) = skip_reason(&command.text, ci) {
            let first = command.text.lines().next().unwrap_or("");
            skipped.push(format!(
                "{}:{}: `{first}`: {why}",
                command.file, command.line
            ));
            continue;
        }
        ran += 1;
        let output = Command::new("sh")
            .arg("-ec")
            .arg(shell_text(&command.text, &dir.join("tmp")))
            .current_dir(dir.join("work"))
            .env("PATH", &path)
            .env("NO_COLOR", "1")
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&output.stdout);
        let stderr = String::from_utf8_lossy(&output.stderr);
        let printed = format!("{stdout}{stderr}");
        let mut expected_status = 0;
        let mut shown: Option<(usize, &[String])> = None;
        if let Some((line, out)) = &command.output {
            let mut out = out.as_slice();
            if let Some(code) = out
                .last()
                .and_then(|l| l.strip_prefix("(exit code "))
                .and_then(|l| l.strip_suffix(')'))
            {
                expected_status = code.parse().unwrap();
                out = &out[..out.len() - 1];
            }
            shown = Some((*line, out));
        }
        let shown_text = command
            .text
            .lines()
            .map(str::trim)
            .collect::<Vec<_>>()
            .join(" ");
        let where_ = format!("{}:{}: `{shown_text}`", command.file, command.line);
        let status = output.status.code().unwrap_or(-1);
        if status != expected_status {
            failures.push(format!(
                "{where_}: exit status {status}, the doc says {expected_status}\n{}",
                indent(&printed)
            ));
            continue;
        }
        if let Some((line, out)) = shown {
            let actual: Vec<&str> = printed.lines().map(str::trim_end).collect();
            let mut actual = actual.as_slice();
            while actual.last().is_some_and(|l| l.is_empty()) {
                actual = &actual[..actual.len() - 1];
            }
            if let Err(at) = lines_match(out, actual) {
                let mut msg = format!(
                    "{}:{}: the output of `{shown_text}` (line {}) differs from the doc's:\n  doc:     {}\n",
                    command.file,
                    line + at,
                    command.line,
                    out.get(at).map_or("(end of the output)", String::as_str),
                );
                let _ = write!(msg, "  printed:\n{}", indent(&printed));
                failures.push(msg);
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    (failures, ran, skipped)
}

fn indent(s: &str) -> String {
    s.lines().map(|l| format!("    | {l}\n")).collect()
}

#[test]
fn every_documented_command_runs_and_prints_what_the_doc_shows() {
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    let files = doc_files();
    let results: Vec<(Vec<String>, usize, Vec<String>)> = std::thread::scope(|s| {
        let handles: Vec<_> = files
            .iter()
            .map(|file| s.spawn(move || check_file(file, ci)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let ran: usize = results.iter().map(|r| r.1).sum();
    for (_, _, skipped) in &results {
        for s in skipped {
            eprintln!("skipped {s}");
        }
    }
    let failures: Vec<&String> = results.iter().flat_map(|r| &r.0).collect();
    assert!(
        ran >= 20,
        "only {ran} documented commands found: is the extraction broken?"
    );
    assert!(
        failures.is_empty(),
        "{} of {ran} documented commands disagree with their docs:\n\n{}",
        failures.len(),
        failures
            .iter()
            .map(|f| f.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn the_output_matcher_reads_the_markers() {
    let e = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(line_matches("wall time ~0.54 s", "wall time 1.37 s"));
    assert!(line_matches(
        "steps ~4024, ~3 rejected",
        "steps 4100, 0 rejected"
    ));
    assert!(!line_matches("wall time 0.54 s", "wall time 1.37 s"));
    assert!(!line_matches("wall time ~0.54 s", "wall time fast s"));
    assert!(line_matches("a ~ b", "a ~ b"));
    assert!(lines_match(&e(&["a", "...", "z"]), &["a", "b", "c", "z"]).is_ok());
    assert!(lines_match(&e(&["a", "...", "z"]), &["a", "z"]).is_ok());
    assert_eq!(lines_match(&e(&["a", "b"]), &["a", "c"]), Err(1));
    assert_eq!(lines_match(&e(&["a"]), &["a", "extra"]), Err(1));
}
