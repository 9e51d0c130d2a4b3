//! The large runs, built and run in release by `.ci/run` (`cargo test --release --test
//! at_scale`): every shipped scenario over its whole duration and models of any size on the path
//! `flexlink simulate` picks, each closing its energy balance to its method's bound
//! (`tests/common/balance.rs`). `cargo test --workspace` leaves this binary out (`test = false`
//! in Cargo.toml): in a debug build its interpreted runs take minutes.
#![allow(missing_docs, unreachable_pub)] // test support code, not an API

#[path = "../common/balance.rs"]
mod balance;

mod any_size;
mod scenarios;
mod term_by_term;
