//! Step 2 of docs/tutorial.md: the hub carries a flexible beam of two elements.
model beam;

/// Hub inertia.
param j_h: "kg m^2";
/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";

/// Hub angle.
coord theta: "rad";

/// Motor torque on the hub.
input tau: "N m" -> theta;

space x in 0..l elements 2;
field w = hermite(x, q);

let p = rot(theta) * [x, w];

kinetic = 1/2*j_h*theta_dot^2 + integral(1/2*rho_a*dot(dt(p), dt(p)));
potential = integral(1/2*ei*d(w, x, 2)^2);
