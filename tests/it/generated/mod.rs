//! The emitted kernels at work: agreement with the exact expressions, the C kernels against the
//! Rust ones, the macro and the `generate` command (the snapshots of the emitted code and the
//! staleness check of `generated/` are the generator's own tests, `codegen/tests/it`).

mod accelerations;
pub(crate) mod assembly;
mod c_example;
mod c_kernels;
mod cli;
mod derive_output;
mod jacobians;
mod jit;
mod kernels;
mod mesh_jacobians;
mod scaling;
pub(crate) mod term_by_term;
