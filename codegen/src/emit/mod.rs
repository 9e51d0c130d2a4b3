//! Emission: printers of the lowered DAGs as Rust, token streams built with `quote!` and files
//! formatted by prettyplease. The top layer; uses [`crate::lower`], [`crate::mechanics`] and the
//! language's declarations for documentation.
//!
//! - [`body`]: the statements of one DAG, split into parts when a function would grow too large.
//! - [`tokens`]: identifiers, index constants, literals and doc attributes.
//! - [`items`]: every item of a model's kernel module.
//! - [`workspace`]: the files `flexlink generate` writes.

pub(crate) mod body;
pub(crate) mod items;
pub(crate) mod tokens;
pub(crate) mod workspace;
