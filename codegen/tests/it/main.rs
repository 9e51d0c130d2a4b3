//! The generator's tests, one binary: exact identities and property tests of the algebra,
//! derivations checked against hand results, meshes, Jacobians, diagnostics, stubs and the
//! limits that bound the work of hostile input.

mod bounded;
mod cumulative;
mod diagnostics;
mod element_equations;
mod element_jacobians;
mod identities;
mod jacobian;
mod linear_field;
mod mechanics;
mod mesh;
mod multi_link;
mod properties;
mod space;
mod stubs;
mod trig;
