//! A hub-driven beam of two Hermite elements with Kelvin-Voigt damping in the beam and viscous
//! friction at the hub: the test model of the dissipation kernels.
model damped_beam;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Kelvin-Voigt damping constant (E I times the retardation time).
param c: "N m^2 s";
/// Viscous friction at the hub.
param b: "N m s";
/// Beam length.
param l: "m";
/// Hub inertia.
param j_h: "kg m^2";

/// Hub angle.
coord theta: "rad";
/// Hub torque.
input tau: "N m" -> theta;

space x in 0..l elements 2;
field w = hermite(x, q);

let v = theta_dot*[-w, x] + dt([x, w]);
kinetic = 1/2*j_h*theta_dot^2 + integral(1/2*rho_a*dot(v, v));
potential = integral(1/2*ei*d(w, x, 2)^2);
dissipation = integral(1/2*c*d(dt(w), x, 2)^2) + 1/2*b*theta_dot^2;

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
