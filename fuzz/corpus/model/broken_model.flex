//! A model with one mistake: the kinetic energy names a coordinate that is not declared.
model broken;

param m: "kg";
coord theta: "rad";

kinetic = 1/2*m*thta_dot^2;
potential = 0;
