// @generated from model/*.flex by flexlink generate; do not edit.
//! Generated dynamics kernels of the models in `model/`.
//!
//! Every module is emitted by `flexlink generate` and must not be edited by hand; a test in
//! the root package regenerates them in memory and fails when these files are stale.
//! Build without `std` with `--no-default-features --features libm`.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("flexlink-kernels needs the `std` or the `libm` feature for sin and cos");

/// Rotating flexible beam carrying a sliding particle (exact kinematics).
#[rustfmt::skip]
pub mod beam_particle;
/// Rotating flexible beam of eight cubic Hermite elements carrying a sliding particle (exact
/// kinematics).
#[rustfmt::skip]
pub mod beam_particle_8;
/// Rotating flexible beam carrying a sliding particle, with the kinematics of the seed's
/// printed matrices.
#[rustfmt::skip]
pub mod beam_particle_seed;
/// Motor-driven single flexible link, assumed modes (the seed's middle section), with two
/// flexible modes: `q1` is the hub angle and `q2`, `q3` the amplitudes of the first two
/// clamped-free modes `phi_k`, normalised so that `int_0^l phi_k^2 dx = 1`.
#[rustfmt::skip]
pub mod flexible_link;
/// Planar arm of two flexible links, a motor at each joint and a payload (exact kinematics).
#[rustfmt::skip]
pub mod two_link_flexible;
