//! The emitted kernels: agreement with the exact expressions, snapshots, the macro, the
//! `generate` command and the staleness check of `generated/`.

mod accelerations;
mod assembly;
mod cli;
mod jacobians;
mod kernels;
mod macro_ui;
mod scaling;
mod snapshots;
mod up_to_date;
