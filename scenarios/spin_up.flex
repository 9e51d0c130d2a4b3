//! A long slender beam clamped to a hub in the horizontal plane (no gravity), for spin-up
//! under a prescribed hub angle: four cubic Hermite elements and the centrifugal stiffening
//! of the rotating beam, switched by `c_s` so that one file gives both the model with it
//! (`c_s = 1`) and the usual linear-deflection model without it (`c_s = 0`).
//!
//! The stiffening is the second-order foreshortening of the deflected beam: a point at `x`
//! moves inward by `1/2 int_0^x w'^2`, which in the kinetic energy of the spin gives
//! `-1/4 rho_a theta'^2 int (l^2 - x^2) w'^2 dx`, the work of the centrifugal tension
//! `rho_a theta'^2 (l^2 - x^2) / 2` on the slope. Without it the beam's own
//! `1/2 rho_a theta'^2 w^2` softens each mode by `theta'^2`, and above the first bending
//! frequency the deflection diverges (Kane, Ryan and Banerjee, 1987).
model spin_up;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Hub inertia.
param j_hub: "kg m^2";
/// Centrifugal stiffening: 1 includes it, 0 leaves it out.
param c_s: "1";

/// Hub angle.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;

space x in 0..l elements 4;
field w = hermite(x, q);

let p = rot(theta) * [x, w];

kinetic = 1/2*j_hub*theta_dot^2 + integral(1/2*rho_a*dot(dt(p), dt(p)));
kinetic = integral(-1/4*c_s*rho_a*theta_dot^2*(l^2 - x^2)*d(w, x)^2);
potential = integral(1/2*ei*d(w, x, 2)^2);

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
