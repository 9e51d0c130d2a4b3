//! The model language: syntax, meaning and the errors users see. Uses [`crate::algebra`] only.
//!
//! - [`ast`]: the expression syntax tree and its syn-based parser (the same grammar in a file,
//!   a scenario and inside the macro), and numeric evaluation of a tree.
//! - [`text`]: reading canonical polynomials back from their printed form.
//! - [`parse`]: the model file grammar, recovering at `;` so every broken item is reported.
//! - [`positions`]: real line and column numbers for text parsed inside the macro.
//! - [`sema`]: semantic analysis, from parsed items to a [`sema::Model`] of exact energies.
//! - [`diagnostic`]: errors with `file:line:col` spans and their rendering.
//! - [`latex`]: LaTeX printing of symbols and polynomials.
//! - [`numeric`]: the table of numeric functions every `f64` evaluator of the language uses.
//! - [`spelling`]: hints for misspelt names (close names, non-ASCII look-alike letters).

pub(crate) mod ast;
pub(crate) mod diagnostic;
pub(crate) mod latex;
pub(crate) mod numeric;
pub(crate) mod parse;
pub(crate) mod positions;
pub(crate) mod sema;
pub mod spelling;
pub(crate) mod text;
