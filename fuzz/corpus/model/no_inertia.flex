model no_inertia;
/// The motor angle, with inertia.
coord theta: "rad";
/// A spring coordinate the kinetic energy forgot.
coord z: "m";
param k: "N/m";
kinetic = 1/2*theta_dot^2;
potential = 1/2*k*z^2;
