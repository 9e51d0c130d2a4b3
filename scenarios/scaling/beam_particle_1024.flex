//! Rotating flexible beam of 1024 cubic Hermite elements carrying a sliding particle (exact
//! kinematics).
//!
//! The beam is clamped at the hub; `q(2k-1)` and `q(2k)` are the deflection and slope of node
//! `k`, counted from the hub, so `q2047` is the tip deflection. The hub angle `theta` is measured
//! from the horizontal and gravity points along the inertial -y axis. A beam point sits at
//! `P(x) = R(theta) [x, w(x, t)]`; the particle of mass `m` sits at `P(u)` with `u` a free
//! coordinate, so its velocity includes the convective term `w'(u) u'` of sliding along the
//! deformed beam. Its terms depend on the element that holds `u`; `u` must stay in `[0, l]`.
model beam_particle_1024;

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

/// The beam: 1024 cubic Hermite elements; `q1`..`q2048` are the deflection and slope of nodes
/// 1 to 1024 (node 0 is clamped at the hub).
space x in 0..l elements 1024;
field w = hermite(x, q);

/// Particle position along the beam, from the hub.
coord u: "m";
/// Hub angle from the horizontal.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;
/// Axial force between beam and particle.
input f: "N" -> u;

let p = rot(theta) * [x, w];
let v = dt(p);
let particle = at(p, x, u);
let vp = dt(particle);

kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp);
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);

/// The beam in the inertial plane, from the hub to the tip.
shape beam: "m" = p over x;
/// The particle.
shape payload: "m" = particle;
