//! The function plan: what every printer prints, decided once per model from the lowered
//! DAGs. Uses [`crate::lower`] and [`crate::mechanics`]; nothing here is Rust or C.
//!
//! - [`program`]: the straight-line statements of one DAG over named places, split into parts
//!   when a function would grow too large.
//! - [`functions`]: the kernel functions as data (name, arguments, destination, doc) and the
//!   program of each with its outputs assigned.
//! - [`element`]: the programs of a mesh's element kernels and of the terms outside the
//!   elements, and the table of the assembled functions.
//! - [`assembly`]: the functions assembled over a mesh from its element kernels.
//! - [`mesh`]: a mesh of elements as printed: its sizes, the degree-of-freedom rule and the
//!   program of its nodes.

pub(crate) mod assembly;
pub(crate) mod element;
pub(crate) mod functions;
pub(crate) mod mesh;
pub(crate) mod program;
