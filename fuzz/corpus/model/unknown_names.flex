model unknown_names;
param l: "m";
coord theta: "rad";
input tau: "N m" -> thta;
kinetic = 1/2*l^2*theta_dot^2 + 1/2*mass*theta_dot^2;
potential = 0;
