//! A `;` left out at the end of a `param` item, before a documented item: the error is at the
//! item it ends, not at the doc comment or the item that follows.
model missing_semicolon;
/// The position.
coord x: "m";
/// The mass.
param m: "kg"
/// The stiffness.
param k: "N/m";
kinetic = 1/2*m*x_dot^2;
potential = 1/2*k*x^2;
