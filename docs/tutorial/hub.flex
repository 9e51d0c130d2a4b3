//! Step 1 of docs/tutorial.md: a rigid hub turned by a motor.
model hub;

/// Hub inertia.
param j_h: "kg m^2";

/// Hub angle.
coord theta: "rad";

/// Motor torque on the hub.
input tau: "N m" -> theta;

kinetic = 1/2*j_h*theta_dot^2;
