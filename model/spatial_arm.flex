//! A flexible link in space on an azimuth joint and an elevation joint, carrying a payload,
//! under gravity: the link bends in both of its transverse planes and twists.
//!
//! The inertial frame has z up. The azimuth `psi` turns the link about z; the elevation `beta`
//! raises it from the horizontal (a turn by `-beta` about the link's horizontal y axis), so the
//! link frame is `R = rot_z(psi) * rot_y(-beta)` and a point at arc length `x` of the
//! centerline is at `R [x, v, w]`: `v` along the link's y axis (horizontal, the lag plane),
//! `w` along its z axis (the plane of elevation), both in two cubic Hermite elements; the
//! twist `phi` of the sections about the link axis is in linear elements on the same space.
//! Velocities are written in the link frame, `omega x r + dt(r)` with the frame's angular
//! velocity `omega = [sin(beta) psi', -beta', cos(beta) psi']`, the same length as in the
//! inertial frame and far smaller expressions. A section turns by the small angles
//! `[phi, -w', v']` from the link frame, so its angular velocity is `omega - [phi, -w', v'] x
//! omega + dt([phi, -w', v'])` to first order in the deflection; the sections carry their
//! polar inertia about the link axis (bending rotary inertia is neglected, Euler-Bernoulli),
//! the payload its whole inertia (axial `j_px`, transverse `j_pt`). The axial stretch and the
//! foreshortening of the bent link are neglected (docs/multi-link.md).
model spatial_arm;

/// Link mass per unit length.
param rho_a: "kg/m";
/// Polar mass moment of inertia of the link's sections per unit length, rho J.
param rho_j: "kg m";
/// Flexural rigidity for bending along the link's y axis (the lag plane).
param ei_v: "N m^2";
/// Flexural rigidity for bending along the link's z axis (the plane of elevation).
param ei_w: "N m^2";
/// Torsional rigidity G J.
param gj: "N m^2";
/// Link length.
param l: "m";
/// Inertia about the vertical of what turns with the azimuth joint alone (column, elevation hub).
param j_h: "kg m^2";
/// Inertia of the elevation hub about the elevation axis.
param j_e: "kg m^2";
/// Payload mass at the tip.
param m_p: "kg";
/// Payload inertia about the link axis.
param j_px: "kg m^2";
/// Payload inertia about either transverse axis of the link.
param j_pt: "kg m^2";
/// Gravitational acceleration, along -z.
param g: "m/s^2";

/// Azimuth, about the vertical z axis.
coord psi: "rad";
/// Elevation of the link above the horizontal.
coord beta: "rad";

/// Azimuth motor torque.
input tau_psi: "N m" -> psi;
/// Elevation motor torque.
input tau_beta: "N m" -> beta;

space x in 0..l elements 2;
/// Deflection along the link's y axis (horizontal, the lag plane).
field v = hermite(x, a);
/// Deflection along the link's z axis (the plane of elevation).
field w = hermite(x, b);
/// Twist of the sections about the link axis.
field phi = linear(x, c);

let frame = rot_z(psi) * rot_y(-beta);
let r = [x, v, w];
let p = frame * r;
let omega = [sin(beta)*psi_dot, -beta_dot, cos(beta)*psi_dot];
let vel = cross(omega, r) + dt(r);
let turn = [phi, -d(w, x), d(v, x)];
let spin = omega - cross(turn, omega) + dt(turn);
let tip_vel = at(vel, x, l);
let tip_spin = at(spin, x, l);

kinetic = 1/2*j_h*psi_dot^2 + 1/2*j_e*beta_dot^2;
kinetic = integral(1/2*rho_a*dot(vel, vel) + 1/2*rho_j*spin[0]^2);
kinetic = 1/2*m_p*dot(tip_vel, tip_vel);
kinetic = 1/2*j_px*tip_spin[0]^2 + 1/2*j_pt*(tip_spin[1]^2 + tip_spin[2]^2);

potential = integral(1/2*ei_v*d(v, x, 2)^2 + 1/2*ei_w*d(w, x, 2)^2 + 1/2*gj*d(phi, x)^2);
potential = integral(rho_a*g*p[2]) + m_p*g*at(p, x, l)[2];

/// Payload position along the inertial x axis.
output tip_x: "m" = at(p, x, l)[0];
/// Payload position along the inertial y axis.
output tip_y: "m" = at(p, x, l)[1];
/// Payload height.
output tip_z: "m" = at(p, x, l)[2];
/// Tip deflection along the link's y axis.
output tip_v: "m" = at(v, x, l);
/// Tip deflection along the link's z axis.
output tip_w: "m" = at(w, x, l);
/// Twist of the tip section.
output tip_twist: "rad" = at(phi, x, l);

/// The link in space, from the joints to the payload.
shape link: "m" = p over x;
/// The payload at the tip.
shape payload: "m" = at(p, x, l);
