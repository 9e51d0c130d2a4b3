//! Rotating flexible beam carrying a sliding particle, with the kinematics of the seed's printed matrices.
//!
//! One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
//! slope. The hub angle `theta` is measured from the horizontal and gravity points along the
//! inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
//! `m` sits at `P(u)` with `u` a free coordinate. As in the seed, its velocity omits the
//! convective term `w'(u) u'`: it slides along the undeformed axis, `v_p = (dP/dt at fixed x)(u) + R [u', 0]`.
model beam_particle_seed;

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

/// Tip deflection.
coord q1: "m";
/// Tip slope.
coord q2: "rad";
/// Particle position along the beam, from the hub.
coord u: "m";
/// Hub angle from the horizontal.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;
/// Axial force between beam and particle.
input f: "N" -> u;

space x in 0..l;

let xi = x / l;
let n1 = 3*xi^2 - 2*xi^3;
let n2 = l*(xi^3 - xi^2);
let w = n1*q1 + n2*q2;
let p = rot(theta) * [x, w];
let v = dt(p);
let particle = at(p, x, u);
let vp = at(v, x, u) + rot(theta) * [u_dot, 0];

kinetic = integral(1/2*rho_a*dot(v, v)) + 1/2*m*dot(vp, vp);
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
/// Lateral deflection of the beam under the particle.
output particle_deflection: "m" = at(w, x, u);

/// The beam in the inertial plane, from the hub to the tip.
shape beam: "m" = p over x;
/// The particle.
shape payload: "m" = particle;
