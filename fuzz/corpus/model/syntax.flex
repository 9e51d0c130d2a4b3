model syntax;
coord x;
kinetic = 1/2*x_dot^2 +;
potential = 1/2*x^;
forse x = 0;
