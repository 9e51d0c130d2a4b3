model zero_denominator;
param l: "m";
coord q: "m";
kinetic = 1/2*q_dot^2 + 1/2*(q/0)^2;
potential = q^2/l + q^(10^30);
