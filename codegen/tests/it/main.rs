//! The generator's tests, one binary: exact identities and property tests of the algebra,
//! derivations checked against hand results, meshes, Jacobians, diagnostics, stubs, the
//! limits that bound the work of hostile input, snapshots of the emitted code and the
//! staleness check of `generated/`.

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
mod snapshots;
mod space;
mod stubs;
mod trig;
mod up_to_date;
