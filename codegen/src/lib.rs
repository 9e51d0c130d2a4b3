//! flexlink-codegen: the exact symbolic engine, the model language, the Euler-Lagrange
//! derivation and the Rust emitter.
//!
//! The phases, each a module: `rational` and `poly` (exact arithmetic in canonical form),
//! `calculus` (derivatives, integrals, substitution), `trig` (sin and cos of sums), `ast` and
//! `text` (expression syntax), `parse` and `sema` (model files), `mechanics` (Euler-Lagrange),
//! `diagnostic` (errors with locations).
#![forbid(unsafe_code)]

mod ast;
mod body;
mod calculus;
mod cse;
mod dag;
mod diagnostic;
mod emit;
pub mod jacobian;
mod kernel;
mod latex;
mod mechanics;
mod parse;
mod poly;
mod rational;
mod sema;
mod text;
mod trig;
mod workspace;

pub use ast::{
    parse_expr, Ast, AstKind, BinOp, CmpOp, Condition, EvalError, ParseError, Pos, Span,
};
pub use body::MAX_OPERATIONS_PER_FUNCTION;
pub use calculus::TimeCoordinate;
pub use dag::{CseError, Dag, InputClass, Node, OpCount};
pub use diagnostic::{Diagnostic, Diagnostics};
pub use emit::{kernel_items, kernel_items_split, EmitError, Kernels};
pub use kernel::{locate, ElementKernels, Kernel, Slot};
pub use latex::latex_symbol;
pub use mechanics::{
    solve_positive_definite, EquationsOfMotion, ExactEquations, Linearization, NumericEquations,
    PieceEquations, RegionEquations,
};
pub use parse::{Declaration, Item, ModelFile, Named};
pub use poly::{AlgebraError, Atom, Expr, Monomial, Name};
pub use rational::Rational;
pub use sema::{Model, Regions};
pub use text::ExprError;
pub use trig::{
    sin_cos_multiple, Angle, AngleError, MAX_ANGLE_COEFFICIENT, MAX_ANGLE_EXPANSION_TERMS,
};
pub use workspace::{generate_workspace, kernel_file, GeneratedFile};
