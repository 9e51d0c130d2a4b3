//! A long slender beam clamped to a hub in the horizontal plane (no gravity), for spin-up
//! under a prescribed hub angle: four cubic Hermite elements on an inextensible centerline.
//!
//! A point at `x` of the bent beam lies `1/2 int_0^x w'^2` closer to the hub than `x` (the
//! foreshortening, `cumulative` in the model); in the kinetic energy of the spin this gives,
//! to second order, `-1/2 rho_a theta'^2 int x s(x) = -1/4 rho_a theta'^2 int (l^2 - x^2)
//! w'^2`, the work of the centrifugal tension on the slope: the geometric stiffening. `c_s`
//! switches the foreshortening, so that one file gives both the inextensible beam (`c_s = 1`)
//! and the usual linear-deflection model (`c_s = 0`), in which the beam's own `1/2 rho_a
//! theta'^2 w^2` softens each mode by `theta'^2` and the deflection diverges above the first
//! bending frequency (Kane, Ryan and Banerjee, 1987).
model spin_up;

/// Beam mass per unit length.
param rho_a: "kg/m";
/// Flexural rigidity E I.
param ei: "N m^2";
/// Beam length.
param l: "m";
/// Hub inertia.
param j_hub: "kg m^2";
/// Foreshortening of the bent centerline (and with it the centrifugal stiffening): 1
/// includes it, 0 leaves it out.
param c_s: "1";

/// Hub angle.
coord theta: "rad";

/// Hub torque.
input tau: "N m" -> theta;

space x in 0..l elements 4;
field w = hermite(x, q);

let p = rot(theta) * [x - c_s*cumulative(1/2*d(w, x)^2, x), w];

kinetic = 1/2*j_hub*theta_dot^2 + integral(1/2*rho_a*dot(dt(p), dt(p)));
potential = integral(1/2*ei*d(w, x, 2)^2);

/// Tip deflection in the rotating frame.
output tip_deflection: "m" = at(w, x, l);
