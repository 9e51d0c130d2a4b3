//! flexlink-codegen: the exact symbolic engine, the model language, the Euler-Lagrange
//! derivation and the Rust emitter.
#![forbid(unsafe_code)]

mod ast;
mod calculus;
mod poly;
mod rational;
mod text;

pub use ast::{
    parse_expr, Ast, AstKind, BinOp, CmpOp, Condition, EvalError, ParseError, Pos, Span,
};
pub use calculus::TimeCoordinate;
pub use poly::{AlgebraError, Atom, Expr, Monomial, Name};
pub use rational::Rational;
pub use text::ExprError;
