//! Exact algebra: the bottom layer, using nothing else in the crate.
//!
//! - [`rational`]: exact rationals, small (`i64` pairs) or big, always reduced.
//! - [`poly`]: canonical sparse Laurent polynomials over atoms (symbols and `sin`/`cos` of
//!   symbols), with their evaluation; `arith`, their arithmetic operators and the bulk
//!   construction of their maps.
//! - `product`: products of polynomials with many terms, summed by a hash of their factors.
//! - [`fast_hash`]: the hash of those sums (and of the CSE's maps).
//! - [`limits`]: the term and product limits of one polynomial operation and the count of
//!   work done, which bound the work of hostile input.
//! - [`calculus`]: `d/dx`, the total time derivative `d/dt` by the chain rule over
//!   [`calculus::TimeCoordinate`]s, exact integrals, substitution and truncation.
//! - [`point`]: values at a moving point (the field at a particle) kept as symbols, with the
//!   chain rule through them and their expansion.
//! - [`trig`]: `sin` and `cos` of integer combinations of symbols, expanded into single-symbol
//!   atoms.

mod arith;
pub(crate) mod calculus;
mod checked;
pub(crate) mod error;
pub(crate) mod fast_hash;
pub(crate) mod limits;
pub(crate) mod parallel;
pub(crate) mod point;
pub(crate) mod poly;
mod product;
pub(crate) mod rational;
pub(crate) mod trig;
