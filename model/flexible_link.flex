//! Motor-driven single flexible link, assumed modes (the seed's middle section), with two
//! flexible modes: `q1` is the hub angle and `q2`, `q3` the amplitudes of the first two
//! clamped-free modes `phi_k`, normalised so that `int_0^l phi_k^2 dx = 1`.
//!
//! The Lagrangian is the seed's
//! `L = 1/2 (I_h + I_b) q1'^2 + rho_a/2 sum q_k'^2 + rho_a q1' sum gamma_k q_k' - rho_a/2 sum omega_k^2 q_k^2`
//! with `gamma_k = int_0^l x phi_k dx`; `flexlink modes --length L --ei EI --rho-a RA --json`
//! prints `omega`, `gamma` and `phi_tip` for each mode. For another number of modes, copy this
//! file and add or remove a coordinate `qk` with its parameters `omega_k`, `gamma_k`, `phik_tip`.
model flexible_link;

/// Hub inertia of the motor.
param i_h: "kg m^2";
/// Beam mass per unit length.
param rho_a: "kg/m";
/// Beam length.
param l: "m";
/// Natural frequency of the first clamped-free mode.
param omega2: "rad/s";
/// Natural frequency of the second clamped-free mode.
param omega3: "rad/s";
/// `int_0^l x phi_2 dx` of the normalised first mode.
param gamma2: "m^(3/2)";
/// `int_0^l x phi_3 dx` of the normalised second mode.
param gamma3: "m^(3/2)";
/// `phi_2(l)`, the first mode's tip value.
param phi2_tip: "m^(-1/2)";
/// `phi_3(l)`, the second mode's tip value.
param phi3_tip: "m^(-1/2)";

/// Hub (motor) angle.
coord q1: "rad";
/// First flexible mode amplitude.
coord q2: "m^(1/2)";
/// Second flexible mode amplitude.
coord q3: "m^(1/2)";

/// Motor torque.
input tau: "N m" -> q1;

/// Inertia of the rigid beam about the hub.
let i_b = rho_a*l^3/3;

kinetic = 1/2*(i_h + i_b)*q1_dot^2 + rho_a/2*(q2_dot^2 + q3_dot^2) + rho_a*q1_dot*(gamma2*q2_dot + gamma3*q3_dot);
potential = rho_a/2*(omega2^2*q2^2 + omega3^2*q3^2);

/// Tip deflection `w(l)` relative to the rotating frame.
output tip_deflection: "m" = phi2_tip*q2 + phi3_tip*q3;
/// Tip position `y = l q1 + w(l)`.
output tip_position: "m" = l*q1 + phi2_tip*q2 + phi3_tip*q3;
/// Reflected tip output `y_r = l q1 - w(l)`.
output reflected_tip: "m" = l*q1 - phi2_tip*q2 - phi3_tip*q3;

// The link drawn in the inertial plane. The clamped-free modes are not polynomials, so the
// picture interpolates the deflection along the link by the static cantilever curve through the
// exact tip deflection `w(l)`: the tip is where the model puts it, the points between are a
// sketch of the bending, not the modal shape.
space x in 0..l;
/// The link from the hub to the tip (tip exact, interior interpolated).
shape link: "m" = rot(q1) * [x, (3*(x/l)^2 - (x/l)^3)/2*(phi2_tip*q2 + phi3_tip*q3)] over x;
