//! A motor drives a flexible arm carrying a tip mass, in a horizontal plane.
//!
//! The hub has inertia `i_h` and a viscous bearing `c`; the beam is one cubic Hermite element
//! clamped at the hub, `q1` its tip deflection and `q2` its tip slope, `theta` the hub angle.
model arm;

/// Hub inertia of the motor.
param i_h: "kg m^2";
/// Viscous damping of the hub bearing.
param c: "N m s/rad";
/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Tip mass.
param m_tip: "kg";

/// Tip deflection.
coord q1: "m";
/// Tip slope.
coord q2: "rad";
/// Hub angle.
coord theta: "rad";

/// Motor torque.
input tau: "N m" -> theta;

space x in 0..l;

let xi = x / l;
let w = (3*xi^2 - 2*xi^3)*q1 + l*(xi^3 - xi^2)*q2;
let p = rot(theta) * [x, w];
let v = dt(p);
let vt = dt(at(p, x, l));

kinetic = 1/2*i_h*theta_dot^2 + integral(1/2*rho_a*dot(v, v)) + 1/2*m_tip*dot(vt, vt);
potential = integral(1/2*ei*d(w, x, 2)^2);

/// The bearing's viscous torque.
force theta = -c*theta_dot;

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
