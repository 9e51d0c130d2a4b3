//! flexlink: exact equations of motion for flexible manipulators, and the runtime that simulates,
//! analyses and estimates with them.
//!
//! The generator lives in `flexlink-codegen`; this crate holds what runs: evaluation of derived
//! models, integrators, modal analysis, state space, strain-gauge estimation and the CLI.
#![forbid(unsafe_code)]

pub mod assembly;
pub mod assign;
pub mod dynamics;
pub mod eigen;
pub mod evaluator;
pub mod fmu;
pub mod integrate;
pub mod kernels;
pub mod linalg;
pub mod linearize;
pub mod link;
pub mod model;
pub mod rheonomic;
pub mod simulate;
pub use evaluator::Evaluator;
pub use flexlink_codegen as codegen;
pub use kernels::Compiled;
