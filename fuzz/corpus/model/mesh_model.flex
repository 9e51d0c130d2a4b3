//! A rotating beam of two Hermite elements carrying a sliding particle.
model mesh_model;
param rho_a; param ei; param l; param m; param g;
coord u; coord theta;
input tau -> theta;
input f -> u;
space x in 0..l elements 2;
field w = hermite(x, q);
let p = rot(theta) * [x, w];
let particle = at(p, x, u);
kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];
output tip = at(w, x, l);
