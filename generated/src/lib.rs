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
///
/// One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
/// slope. The hub angle `theta` is measured from the horizontal and gravity points along the
/// inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
/// `m` sits at `P(u)` with `u` a free coordinate, so its velocity includes the convective term
/// `w'(u) u'` of sliding along the deformed beam.
#[rustfmt::skip]
pub mod beam_particle;
/// Rotating flexible beam of eight cubic Hermite elements carrying a sliding particle (exact
/// kinematics).
///
/// The beam is clamped at the hub; `q(2k-1)` and `q(2k)` are the deflection and slope of node
/// `k`, counted from the hub, so `q15` is the tip deflection. The hub angle `theta` is measured
/// from the horizontal and gravity points along the inertial -y axis. A beam point sits at
/// `P(x) = R(theta) [x, w(x, t)]`; the particle of mass `m` sits at `P(u)` with `u` a free
/// coordinate, so its velocity includes the convective term `w'(u) u'` of sliding along the
/// deformed beam. Its terms depend on the element that holds `u`; `u` must stay in `[0, l]`.
#[rustfmt::skip]
pub mod beam_particle_8;
/// Rotating flexible beam carrying a sliding particle, with the kinematics of the seed's printed matrices.
///
/// One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
/// slope. The hub angle `theta` is measured from the horizontal and gravity points along the
/// inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
/// `m` sits at `P(u)` with `u` a free coordinate. As in the seed, its velocity omits the
/// convective term `w'(u) u'`: it slides along the undeformed axis, `v_p = (dP/dt at fixed x)(u) + R [u', 0]`.
#[rustfmt::skip]
pub mod beam_particle_seed;
/// Motor-driven single flexible link, assumed modes (the seed's middle section), with two
/// flexible modes: `q1` is the hub angle and `q2`, `q3` the amplitudes of the first two
/// clamped-free modes `phi_k`, normalised so that `int_0^l phi_k^2 dx = 1`.
///
/// The Lagrangian is the seed's
/// `L = 1/2 (I_h + I_b) q1'^2 + rho_a/2 sum q_k'^2 + rho_a q1' sum gamma_k q_k' - rho_a/2 sum omega_k^2 q_k^2`
/// with `gamma_k = int_0^l x phi_k dx`; `flexlink modes --length L --ei EI --rho-a RA --json`
/// prints `omega`, `gamma` and `phi_tip` for each mode. For another number of modes, copy this
/// file and add or remove a coordinate `qk` with its parameters `omega_k`, `gamma_k`, `phik_tip`.
#[rustfmt::skip]
pub mod flexible_link;
/// A flexible link in space on an azimuth joint and an elevation joint, carrying a payload,
/// under gravity: the link bends in both of its transverse planes and twists.
///
/// The inertial frame has z up. The azimuth `psi` turns the link about z; the elevation `beta`
/// raises it from the horizontal (a turn by `-beta` about the link's horizontal y axis), so the
/// link frame is `R = rot_z(psi) * rot_y(-beta)` and a point at arc length `x` of the
/// centerline is at `R [x, v, w]`: `v` along the link's y axis (horizontal, the lag plane),
/// `w` along its z axis (the plane of elevation), both in two cubic Hermite elements; the
/// twist `phi` of the sections about the link axis is in linear elements on the same space.
/// Velocities are written in the link frame, `omega x r + dt(r)` with the frame's angular
/// velocity `omega = [sin(beta) psi', -beta', cos(beta) psi']`, the same length as in the
/// inertial frame and far smaller expressions. A section turns by the small angles
/// `[phi, -w', v']` from the link frame, so its angular velocity is `omega - [phi, -w', v'] x
/// omega + dt([phi, -w', v'])` to first order in the deflection; the sections carry their
/// polar inertia about the link axis (bending rotary inertia is neglected, Euler-Bernoulli),
/// the payload its whole inertia (axial `j_px`, transverse `j_pt`). The axial stretch and the
/// foreshortening of the bent link are neglected (docs/multi-link.md).
#[rustfmt::skip]
pub mod spatial_arm;
/// Planar arm of two flexible links, a motor at each joint and a payload (exact kinematics).
///
/// Each link is a beam of two cubic Hermite elements clamped in its own base frame: link 1's
/// nodes carry `a1..a4` (deflection and slope of nodes 1 and 2), link 2's `b1..b4`. The hub
/// angle `theta1` is measured from the horizontal; the joint angle `theta2` from the tangent of
/// link 1 at its tip, so link 2's base frame turns by `theta1 + a4 + theta2` (`a4` is link 1's
/// tip slope). The joint-2 motor is a body of mass `m_j` and inertia `j_j` fixed to link 1's
/// deformed tip and turning with its tangent; the payload `m_p`, `j_p` is fixed to link 2's
/// deformed tip and turns with its tangent. Gravity points along the inertial -y axis. Axial
/// stretching and the foreshortening of the bent links are neglected (docs/multi-link.md).
#[rustfmt::skip]
pub mod two_link_flexible;
