//! The command line's value lists, `NAME=V,...` (`--param a=1,b=2`): parsed into named finite
//! numbers, with errors that say which entry is wrong and why.

use std::collections::BTreeMap;

/// What is wrong with a value list; the flag is not part of it (the caller adds `--param`).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AssignError {
    /// An entry without `=`.
    #[error("`{entry}` is not NAME=VALUE")]
    NotAssignment {
        /// The entry as written.
        entry: String,
    },
    /// `=1`: an entry without a name.
    #[error("`{entry}` has no name before `=`")]
    EmptyName {
        /// The entry as written.
        entry: String,
    },
    /// A value that does not parse as a number (an empty one included).
    #[error("value of `{name}` is not a number: `{value}`")]
    NotNumber {
        /// The name.
        name: String,
        /// The value as written.
        value: String,
    },
    /// `nan`, `inf`, or a literal too large for a double.
    #[error("value of `{name}` must be finite, found `{value}`")]
    NotFinite {
        /// The name.
        name: String,
        /// The value as written.
        value: String,
    },
    /// The same name twice.
    #[error("`{name}` is given twice")]
    Duplicate {
        /// The name.
        name: String,
    },
}

/// Parses `a=1,b=2.5` into names and finite values; empty entries (`a=1,,b=2`, a trailing
/// comma) are skipped.
pub fn parse_assignments(text: &str) -> Result<BTreeMap<String, f64>, AssignError> {
    let mut out = BTreeMap::new();
    for entry in text.split(',').map(str::trim).filter(|e| !e.is_empty()) {
        let (name, value) = entry
            .split_once('=')
            .ok_or_else(|| AssignError::NotAssignment {
                entry: entry.to_string(),
            })?;
        let (name, value) = (name.trim(), value.trim());
        if name.is_empty() {
            return Err(AssignError::EmptyName {
                entry: entry.to_string(),
            });
        }
        let number: f64 = value.parse().map_err(|_| AssignError::NotNumber {
            name: name.to_string(),
            value: value.to_string(),
        })?;
        if !number.is_finite() {
            return Err(AssignError::NotFinite {
                name: name.to_string(),
                value: value.to_string(),
            });
        }
        if out.insert(name.to_string(), number).is_some() {
            return Err(AssignError::Duplicate {
                name: name.to_string(),
            });
        }
    }
    Ok(out)
}

/// The known names closest to `name` within two edits, for a "did you mean" hint (or the
/// name it spells with look-alike letters of another script).
pub fn similar<'a>(name: &str, known: &[&'a str]) -> Vec<&'a str> {
    flexlink_codegen::language::spelling::similar(name, known)
}

/// `did you mean `a` or `b`? ` for the known names close to `name`, after a note on any
/// non-ASCII look-alike letter in it, or nothing.
pub fn did_you_mean(name: &str, known: &[&str]) -> String {
    match flexlink_codegen::language::spelling::hint(name, known) {
        hint if hint.is_empty() => hint,
        hint => format!("{hint} "),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_of_finite_values() {
        let v = parse_assignments(" a = 1, b=2.5e-3,,").unwrap();
        assert_eq!(v.get("a"), Some(&1.0));
        assert_eq!(v.get("b"), Some(&2.5e-3));
        assert_eq!(parse_assignments("").unwrap().len(), 0);
    }

    #[test]
    fn malformed_entries_are_named() {
        let e = |t: &str| parse_assignments(t).unwrap_err().to_string();
        assert_eq!(e("a"), "`a` is not NAME=VALUE");
        assert_eq!(e("=1"), "`=1` has no name before `=`");
        assert_eq!(e("a="), "value of `a` is not a number: ``");
        assert_eq!(e("a=x"), "value of `a` is not a number: `x`");
        assert_eq!(e("a=nan"), "value of `a` must be finite, found `nan`");
        assert_eq!(e("a=-inf"), "value of `a` must be finite, found `-inf`");
        assert_eq!(e("a=1e999"), "value of `a` must be finite, found `1e999`");
        assert_eq!(e("a=1,a=2"), "`a` is given twice");
    }

    #[test]
    fn similar_names() {
        assert_eq!(similar("rho", &["rho_a", "rh", "l"]), vec!["rh"]);
        assert_eq!(similar("i_hh", &["i_h", "l"]), vec!["i_h"]);
        assert!(similar("x", &["l"]).len() <= 1);
    }
}
