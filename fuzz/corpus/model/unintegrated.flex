model unintegrated;
param rho_a;
coord q;
space x in 0..1;
kinetic = 1/2*rho_a*(x*q_dot)^2;
potential = tau*q;
input tau -> q;
