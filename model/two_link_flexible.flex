//! Planar arm of two flexible links, a motor at each joint and a payload (exact kinematics).
//!
//! Each link is a beam of two cubic Hermite elements clamped in its own base frame: link 1's
//! nodes carry `a1..a4` (deflection and slope of nodes 1 and 2), link 2's `b1..b4`. The hub
//! angle `theta1` is measured from the horizontal; the joint angle `theta2` from the tangent of
//! link 1 at its tip, so link 2's base frame turns by `theta1 + a4 + theta2` (`a4` is link 1's
//! tip slope). The joint-2 motor is a body of mass `m_j` and inertia `j_j` fixed to link 1's
//! deformed tip and turning with its tangent; the payload `m_p`, `j_p` is fixed to link 2's
//! deformed tip and turns with its tangent. Gravity points along the inertial -y axis. Axial
//! stretching and the foreshortening of the bent links are neglected (docs/multi-link.md).
model two_link_flexible;

/// Link 1 mass per unit length.
param rho_a1: "kg/m";
/// Link 1 flexural rigidity E I.
param ei1: "N m^2";
/// Link 1 length.
param l1: "m";
/// Link 2 mass per unit length.
param rho_a2: "kg/m";
/// Link 2 flexural rigidity E I.
param ei2: "N m^2";
/// Link 2 length.
param l2: "m";
/// Inertia of motor 1 and the hub about joint 1.
param j_h: "kg m^2";
/// Mass of the joint-2 motor at link 1's tip.
param m_j: "kg";
/// Rotational inertia of the joint-2 motor.
param j_j: "kg m^2";
/// Payload mass at link 2's tip.
param m_p: "kg";
/// Payload rotational inertia.
param j_p: "kg m^2";
/// Gravitational acceleration.
param g: "m/s^2";

/// Hub angle of link 1 from the horizontal.
coord theta1: "rad";
/// Joint 2 angle, from the tangent of link 1 at its tip.
coord theta2: "rad";

/// Motor 1 torque.
input tau1: "N m" -> theta1;
/// Motor 2 torque.
input tau2: "N m" -> theta2;

// Link 1: clamped at the hub, base frame at the origin turned by theta1. Velocities are
// written in each link's base frame (same length as in the inertial frame, far smaller
// expressions): a point of link 1 moves with theta1_dot*[-w1, x1] + dt([x1, w1]).
space x1 in 0..l1 elements 2;
field w1 = hermite(x1, a);
let p1 = rot(theta1) * [x1, w1];
let v1 = theta1_dot*[-w1, x1] + dt([x1, w1]);
let turn1 = theta1 + at(d(w1, x1), x1, l1);

// Link 2: clamped at link 1's deformed tip, base frame turned by joint 2 from its tangent.
space x2 in 0..l2 elements 2;
field w2 = hermite(x2, b);
let turn2 = turn1 + theta2;
let p2 = at(p1, x1, l1) + rot(turn2) * [x2, w2];
let v2 = rot(theta1 - turn2) * at(v1, x1, l1) + dt(turn2)*[-w2, x2] + dt([x2, w2]);
let end2 = turn2 + at(d(w2, x2), x2, l2);

kinetic = 1/2*j_h*theta1_dot^2 + integral(1/2*rho_a1*dot(v1, v1), x1);
kinetic = integral(1/2*rho_a2*dot(v2, v2), x2);
kinetic = 1/2*m_j*dot(at(v1, x1, l1), at(v1, x1, l1)) + 1/2*j_j*dt(turn1)^2;
kinetic = 1/2*m_p*dot(at(v2, x2, l2), at(v2, x2, l2)) + 1/2*j_p*dt(end2)^2;

potential = integral(1/2*ei1*d(w1, x1, 2)^2 + rho_a1*g*p1[1], x1);
potential = integral(1/2*ei2*d(w2, x2, 2)^2 + rho_a2*g*p2[1], x2);
potential = m_j*g*at(p1, x1, l1)[1] + m_p*g*at(p2, x2, l2)[1];

/// Payload position along the inertial x axis.
output payload_x: "m" = at(p2, x2, l2)[0];
/// Payload position along the inertial y axis (up).
output payload_y: "m" = at(p2, x2, l2)[1];
/// Tip deflection of link 1 in its base frame.
output tip_deflection1: "m" = at(w1, x1, l1);
/// Tip deflection of link 2 in its base frame.
output tip_deflection2: "m" = at(w2, x2, l2);

/// Link 1 in the inertial plane, from the hub to its tip.
shape link1: "m" = p1 over x1;
/// Link 2, from joint 2 to the payload.
shape link2: "m" = p2 over x2;
/// The joint-2 motor at link 1's tip.
shape motor: "m" = at(p1, x1, l1);
/// The payload at link 2's tip.
shape payload: "m" = at(p2, x2, l2);
