model too_large;
param l;
coord q1;
coord q2;
space x in 0..l;
let w = (3*x^2/l^2 - 2*x^3/l^3)*q1 + (x^3/l^2 - x^2/l)*q2;
kinetic = 1/2*(q1_dot^2 + q2_dot^2);
potential = q1^100000 + q2^(1/2);
output tip: "m" = at(w^99, x, l);
