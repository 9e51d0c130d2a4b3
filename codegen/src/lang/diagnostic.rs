//! Diagnostics with a location in the model text, rendered as `file:line:col: message` with the
//! offending source line underneath.

use std::fmt::Write as _;

use crate::lang::ast::Span;

/// One problem found in a model, with where it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Where the offending text is.
    pub span: Span,
    /// What is wrong, lowercase, naming the offending item in backticks.
    pub message: String,
}

impl Diagnostic {
    /// A diagnostic at `span`.
    pub fn new(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            span,
            message: message.into(),
        }
    }
}

/// Every problem found in one model; never empty when returned as an error.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.render("<model>", ""))]
pub struct Diagnostics {
    /// The problems in source order.
    pub items: Vec<Diagnostic>,
}

impl Diagnostics {
    /// Renders every diagnostic as `file:line:col: error: message`, the source line and a caret
    /// line, then a count.
    pub fn render(&self, file: &str, source: &str) -> String {
        self.render_as("error", file, source)
    }

    /// [`Diagnostics::render`] with another label: `warning` for the warnings of a model that
    /// derives.
    pub fn render_as(&self, label: &str, file: &str, source: &str) -> String {
        let mut items = self.items.clone();
        items.sort_by_key(|d| (d.span.start, d.span.end));
        let lines: Vec<&str> = source.lines().collect();
        let mut out = String::new();
        for d in &items {
            let (line, col) = (d.span.start.line, d.span.start.column);
            let (line, col) = (line.max(1), col.max(1));
            let _ = writeln!(out, "{file}:{line}:{col}: {label}: {}", d.message);
            if let Some(text) = line.checked_sub(1).and_then(|i| lines.get(i)) {
                let width = if d.span.end.line == line && d.span.end.column > col {
                    d.span.end.column - col
                } else {
                    1
                };
                let gutter = line.to_string().len();
                let _ = writeln!(out, "{:gutter$} |", "");
                let _ = writeln!(out, "{line} | {text}");
                let _ = writeln!(
                    out,
                    "{:gutter$} | {:pad$}{}",
                    "",
                    "",
                    "^".repeat(width),
                    pad = col.saturating_sub(1)
                );
            }
        }
        let n = items.len();
        let _ = write!(out, "found {n} {label}{}", if n == 1 { "" } else { "s" });
        out
    }
}
