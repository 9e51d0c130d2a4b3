//! Integrators, the simulation driver, scenarios and the `simulate` command.

mod any_size;
mod cli;
mod driver;
mod frequency;
mod geometry;
mod integrators;
mod loader;
mod mesh_convergence;
pub(crate) mod models;
mod pictures;
mod reference;
mod regions;
mod scenarios;
mod two_link;
