//! Integrators, the simulation driver, scenarios and the `simulate` command.

#[path = "../../common/balance.rs"]
pub(crate) mod balance;
mod cli;
mod driver;
mod events;
mod frequency;
mod geometry;
mod hht_control;
mod hostile;
mod integrators;
mod loader;
mod mesh_convergence;
mod mesh_scenarios;
pub(crate) mod models;
mod pictures;
mod prescribed;
mod radau;
mod reference;
mod regions;
mod scenarios;
mod spin_up;
mod structured_newton;
mod two_link;
