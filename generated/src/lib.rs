//! Generated dynamics kernels of the models in `model/`.
//!
//! Every module here is emitted by `flexlink generate` and must not be edited by hand; a test in
//! the root package regenerates them in memory and fails when these files are stale.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
