//! The emitted kernels: agreement with the exact expressions, the C kernels against the Rust
//! ones, snapshots, the macro, the `generate` command and the staleness check of `generated/`.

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
mod snapshots;
mod term_by_term;
mod up_to_date;
