//! The single flexible link: modes, assumed-modes model, state space, zeros, estimation.

mod cli;
mod estimate;
mod model;
mod modes;
mod scenario;
mod statespace;
