model not_integrable;
param l;
coord q;
space x in 0..l;
let w = sin(x)*q;
kinetic = integral(1/2*dt(w)^2);
potential = 1/2*q^2/(q + l);
