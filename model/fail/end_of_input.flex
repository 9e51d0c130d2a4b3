model end_of_input;
coord q;
kinetic = 1/2*q_dot^2;
output tip: "m" = q
