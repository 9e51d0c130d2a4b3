//! A uniform cantilever spinning about its root (hub radius zero) and bending out of its plane
//! of rotation (flapwise), on ten cubic Hermite elements: the classical rotating-beam problem
//! (Wright et al., 1982; Banerjee, 2000). The centerline is inextensible: a point at `x` lies
//! `s(x) = 1/2 int_0^x w'^2` closer to the axis, and the centrifugal stiffening follows from
//! the kinetic energy of the spin with no term added by hand.
//!
//! About the steady spin (`flexlink linearize scenarios/rotating_beam.flex --param
//! rho_a=1,ei=1,l=1 --qd theta=OMEGA --freeze theta`) the poles are the flapwise frequencies;
//! with `rho_a = ei = l = 1`, `OMEGA` is the dimensionless rate `Omega L^2 sqrt(rho A / EI)`.
model rotating_beam;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I (flapwise).
param ei: "N m^2";
/// Beam length.
param l: "m";

/// Hub angle, about the vertical axis z.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;

space x in 0..l elements 10;
/// Flapwise deflection, along z.
field w = hermite(x, q);

let s = cumulative(1/2*d(w, x)^2, x);
let p = [cos(theta)*(x - s), sin(theta)*(x - s), w];

kinetic = integral(1/2*rho_a*dot(dt(p), dt(p)));
potential = integral(1/2*ei*d(w, x, 2)^2);

/// Tip deflection out of the plane of rotation.
output tip_deflection: "m" = at(w, x, l);
