//! The generator's tests, one binary: exact identities and property tests of the algebra,
//! derivations checked against hand results, meshes, Jacobians, diagnostics and stubs.

mod diagnostics;
mod element_equations;
mod identities;
mod jacobian;
mod mechanics;
mod mesh;
mod multi_link;
mod properties;
mod stubs;
mod trig;
