//! Run-time compilation of flexlink's lowered programs to native code with Cranelift, so that a
//! model file loaded at run time runs at the speed of a kernel compiled into the binary, with no
//! C compiler and no Rust toolchain at run time.
//!
//! The input is a [`Function`]: a straight-line [`flexlink_codegen::ir::Dag`] together with where
//! each of its inputs is read ([`Place`]: which argument slice, which entry), where each
//! output goes ([`Store`]) and which outputs are checked before anything is written
//! ([`Check`], the pivots of a fused `L D L^T` solve). [`compile`] turns a list of them into
//! one [`Module`] of callable [`CompiledFunction`]s.
//!
//! A compiled function takes its arguments as separate slices (parameters, coordinates,
//! velocities, inputs, ...), so no input vector is assembled per call, and it needs no scratch
//! memory: the program's values live in registers and on the machine stack. Every call is
//! length-checked against the places the function reads and writes, so the safe API cannot
//! read or write out of bounds. The machine code stays alive while any function of the module
//! is alive (an `Arc`) and is freed when the last one drops; functions are `Send + Sync` and
//! may run on several threads at once (the code is immutable and writes only through the
//! caller's `&mut` slices).
//!
//! All `unsafe` of the project's run-time compilation is in this crate, each block with the
//! reason it is sound.

mod compile;
mod function;
mod module;
mod schedule;

pub use compile::{compile, JitError, DUMP_VARIABLE, MAX_NODES, MAX_NODES_VARIABLE};
pub use function::{Check, Function, Place, Store, StoreKind, MAX_ARGUMENTS};
pub use module::{CallError, CompiledFunction, Module};
