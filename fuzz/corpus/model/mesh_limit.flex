model mesh_limit;
param l;
space x in 0..l elements 100000;
field w = hermite(x, q);
kinetic = integral(1/2*dt(w)^2, x);
