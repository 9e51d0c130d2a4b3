//! A slewing beam of five cubic Hermite elements carrying a sliding particle (exact
//! kinematics, gravity along -y): ten elastic coordinates whose highest modes are far faster
//! than the slew, the stiff case for HHT-alpha.
model beam5;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Particle mass.
param m: "kg";
/// Gravitational acceleration.
param g: "m/s^2";

/// Particle position along the beam, from the hub.
coord u: "m";
/// Hub angle from the horizontal.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;
/// Axial force between beam and particle.
input f: "N" -> u;

space x in 0..l elements 5;
field w = hermite(x, q);

let p = rot(theta) * [x, w];
let particle = at(p, x, u);

kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);

/// The beam in the inertial plane, from the hub to the tip.
shape beam: "m" = p over x;
/// The particle.
shape payload: "m" = particle;
