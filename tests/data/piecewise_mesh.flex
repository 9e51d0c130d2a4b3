//! A rotating beam of three elements carrying a particle, every term derived on the whole mesh
//! (the tip spring reads the field outside the integrals, so there are no element equations):
//! the kernels hold one piece per element and select it by `u`.
model piecewise_mesh;
param rho_a; param ei; param l; param m; param g;
space x in 0..l elements 3;
field w = hermite(x, q);
coord u; coord theta; input tau -> theta; input f -> u;
let p = rot(theta) * [x, w];
let particle = at(p, x, u);
kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1] + 1/2*ei*at(w, x, l)^2;
output tip = at(w, x, l);
