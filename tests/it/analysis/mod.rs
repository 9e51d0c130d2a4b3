//! Evaluation, small oscillations and linearization of derived models, from the command line
//! and against independent references.

mod cli_pipe;
mod eigen_cli;
mod eval_reference;
mod linearize_cli;
mod linearize_reference;
mod rotating_beam;
mod spatial_arm;
