//! A rotating beam carrying a tip mass, with one misspelt name (`thta`) on line 20.
model arm;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Tip mass.
param m: "kg";
/// Hub angle.
coord theta: "rad";
/// Tip deflection.
coord q: "m";
/// Hub torque.
input tau: "N m" -> theta;
space x in 0..l;
let w = (3*(x/l)^2 - 2*(x/l)^3)*q;
potential = integral(1/2*ei*d(w, x, 2)^2) + thta;
let p = rot(theta) * [x, w];
let tip = at(p, x, l);
kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(tip), dt(tip));
/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
