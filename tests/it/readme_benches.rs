//! Every benchmark a row of README.md's performance table names exists in `benches/*.rs` (or
//! `codegen/benches/*.rs` for `-p flexlink-codegen`): the commands `cargo bench [-p CRATE]
//! --bench FILE [-- FILTER]` and the ids written `FILE/group/function`. A renamed bench then
//! fails here instead of leaving the README pointing at nothing.

use std::path::{Path, PathBuf};

/// One benchmark a README row names: the bench file and the id filter (empty for all).
#[derive(Debug, PartialEq)]
struct Named {
    file: PathBuf,
    filter: String,
}

/// The last cell (the command) and the figure cell of every row of the performance table.
fn performance_rows(readme: &str) -> Vec<String> {
    let section = readme
        .split("\n## Performance")
        .nth(1)
        .expect("README.md has a `## Performance` section");
    let section = section.split("\n## ").next().unwrap_or(section);
    section
        .lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("|---") && !l.starts_with("| what |"))
        .map(str::to_string)
        .collect()
}

/// The code spans of a row.
fn code_spans(row: &str) -> Vec<&str> {
    row.split('`').skip(1).step_by(2).collect()
}

/// The benchmarks a row names, from its code spans.
fn named(root: &Path, row: &str) -> Vec<Named> {
    let mut found = Vec::new();
    let benches = |krate: Option<&str>| match krate {
        Some("flexlink-codegen") => root.join("codegen/benches"),
        Some(other) => panic!("bench of an unknown crate `{other}`"),
        None => root.join("benches"),
    };
    for span in code_spans(row) {
        for command in span.split(';').map(str::trim) {
            if let Some(args) = command.strip_prefix("cargo bench") {
                let (args, filter) = args.split_once(" -- ").unwrap_or((args, ""));
                let words: Vec<&str> = args.split_whitespace().collect();
                let after = |flag: &str| {
                    let i = words.iter().position(|w| *w == flag)?;
                    words.get(i + 1).copied()
                };
                let file = after("--bench").expect("`cargo bench` names `--bench FILE`");
                found.push(Named {
                    file: benches(after("-p")).join(format!("{file}.rs")),
                    filter: filter.trim().trim_matches('"').to_string(),
                });
            } else if let Some((file, id)) = command.split_once('/') {
                // `kernels/beam_particle/fused`: a bench file, then the id.
                let path = benches(None).join(format!("{file}.rs"));
                let plain = command
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/');
                if plain && path.exists() {
                    found.push(Named {
                        file: path,
                        filter: format!("{id}$"),
                    });
                }
            }
        }
    }
    found
}

/// The '/'-separated pieces of the names a bench file gives its groups and functions (string
/// literals passed to `benchmark_group`, `bench_function`, `BenchmarkId::new` (and its
/// parameter) or a helper's label); a `{...}` in a `format!` is any run of digits and letters
/// after a prefix, a number alone.
fn name_pieces(source: &str) -> Vec<String> {
    let calls = [
        "benchmark_group(",
        "bench_function(",
        "bench_function(format!(",
        "benchmark_group(format!(",
        "BenchmarkId::new(",
        "bench_model(",
    ];
    let mut pieces = Vec::new();
    for call in calls {
        for (i, _) in source.match_indices(call) {
            // rustfmt may break the call over lines; a helper takes the `Criterion` first.
            let rest = source[i + call.len()..].trim_start();
            let rest = rest.strip_prefix("c,").map_or(rest, str::trim_start);
            let Some(literal) = rest.strip_prefix('"').and_then(|r| r.split('"').next()) else {
                continue;
            };
            pieces.extend(literal.split('/').map(str::to_string));
            if call == "BenchmarkId::new(" {
                // `BenchmarkId::new("generate", n)` is `generate/{n}`.
                pieces.push("{parameter}".into());
            }
        }
    }
    pieces
}

/// Whether `piece` (possibly with `{...}` holes) matches `segment` of a filter: whole, or as a
/// prefix unless `anchored` (criterion filters are regular expressions searched in the id).
fn piece_matches(piece: &str, segment: &str, anchored: bool) -> bool {
    let (head, hole) = match piece.split_once('{') {
        Some((head, _)) => (head, true),
        None => (piece, false),
    };
    if hole {
        // A bare hole (`BenchmarkId`'s parameter, `format!("{n}")`) is a number.
        let allowed =
            |c: char| c.is_ascii_digit() || (!head.is_empty() && c.is_ascii_alphanumeric());
        let tail = segment.strip_prefix(head);
        return tail.is_some_and(|t| !t.is_empty() && t.chars().all(allowed));
    }
    if anchored {
        piece == segment
    } else {
        piece.starts_with(segment)
    }
}

/// The ids a filter stands for: `a/(b\|c)$` is `a/b$` and `a/c$`.
fn alternatives(filter: &str) -> Vec<String> {
    let filter = filter.replace("\\|", "|");
    match (filter.find('('), filter.find(')')) {
        (Some(open), Some(close)) if open < close => filter[open + 1..close]
            .split('|')
            .map(|alt| format!("{}{alt}{}", &filter[..open], &filter[close + 1..]))
            .collect(),
        _ => vec![filter],
    }
}

/// Why a named benchmark does not exist, if it does not.
fn missing(named: &Named) -> Option<String> {
    let Ok(source) = std::fs::read_to_string(&named.file) else {
        return Some(format!("no bench file `{}`", named.file.display()));
    };
    let pieces = name_pieces(&source);
    for alt in alternatives(&named.filter) {
        if alt.is_empty() {
            continue;
        }
        let anchored = alt.ends_with('$');
        let segments: Vec<&str> = alt.trim_end_matches('$').split('/').collect();
        for (k, segment) in segments.iter().enumerate() {
            let last = k + 1 == segments.len();
            let exact = anchored || !last;
            if !pieces.iter().any(|p| piece_matches(p, segment, exact)) {
                return Some(format!(
                    "`{}` names `{alt}`, and no benchmark there is called `{segment}`",
                    named.file.display()
                ));
            }
        }
    }
    None
}

#[test]
fn every_bench_a_readme_row_names_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let rows = performance_rows(&readme);
    assert!(rows.len() >= 10, "{} rows", rows.len());
    let all: Vec<Named> = rows.iter().flat_map(|r| named(root, r)).collect();
    // The table names the five bench files of the runtime and the generator's core bench.
    assert!(all.len() >= 12, "{all:?}");
    let problems: Vec<String> = all.iter().filter_map(missing).collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_row_naming_a_bench_that_does_not_exist_is_caught() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let row =
        "| x | 1 ns | `cargo bench --bench kernels -- \"beam_particle/(generated\\|nowhere)$\"`; \
               `kernels/beam_particle/fusedd`; `cargo bench --bench nothing` |";
    let found = named(root, row);
    assert_eq!(found.len(), 3, "{found:?}");
    let problems: Vec<String> = found.iter().filter_map(missing).collect();
    assert_eq!(problems.len(), 3, "{problems:?}");
    assert!(problems[0].contains("`nowhere`"), "{}", problems[0]);
    assert!(problems[1].contains("`fusedd`"), "{}", problems[1]);
    assert!(problems[2].contains("no bench file"), "{}", problems[2]);
    // And the ones that exist pass, with prefixes and `format!` holes.
    let scaling = Named {
        file: root.join("benches/scaling.rs"),
        filter: "scaling/generate/(64\\|many)$".into(),
    };
    assert!(missing(&scaling).is_some_and(|m| m.contains("`many`")));
    for filter in [
        "beam_particle/accel",
        "beam_particle_batch/lanes_4$",
        "beam_particle_8",
    ] {
        let n = Named {
            file: root.join("benches/kernels.rs"),
            filter: filter.into(),
        };
        assert_eq!(missing(&n), None, "{filter}");
    }
}
