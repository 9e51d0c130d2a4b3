//! The integration tests of the `flexlink` crate and CLI, one binary grouped by subject (one
//! link step instead of one per file). The counting-allocator tests are separate binaries
//! (`tests/alloc_steps.rs`, `tests/generated_alloc.rs`): a global allocator owns its binary.
#![allow(missing_docs, unreachable_pub)] // test and bench support code, not an API

mod analysis;
mod cli;
mod fmu;
mod generated;
mod link;
mod readme_benches;
mod simulate;
