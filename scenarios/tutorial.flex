//! The tutorial's arm (docs/tutorial.md): a hub turning in the horizontal plane, a flexible
//! beam of two cubic Hermite elements clamped to it, a point mass at the beam's tip and
//! viscous friction in the hub's bearing.
model tutorial;

/// Hub inertia.
param j_h: "kg m^2";
/// Viscous friction of the hub's bearing.
param b: "N m s";
/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Tip mass.
param m_tip: "kg";

/// Hub angle.
coord theta: "rad";

/// Motor torque on the hub.
input tau: "N m" -> theta;

space x in 0..l elements 2;
field w = hermite(x, q);

let p = rot(theta) * [x, w];
let tip = at(p, x, l);

kinetic = 1/2*j_h*theta_dot^2 + integral(1/2*rho_a*dot(dt(p), dt(p)));
kinetic = 1/2*m_tip*dot(dt(tip), dt(tip));
potential = integral(1/2*ei*d(w, x, 2)^2);
dissipation = 1/2*b*theta_dot^2;

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);

shape beam: "m" = p over x;
shape tip_mass: "m" = tip;
