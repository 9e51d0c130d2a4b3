//! flexlink-codegen: the exact symbolic engine, the model language, the Euler-Lagrange
//! derivation and the Rust emitter.
#![forbid(unsafe_code)]

mod ast;
mod rational;

pub use ast::{parse_expr, Ast, AstKind, BinOp, CmpOp, Condition, EvalError, ParseError, Pos, Span};
pub use rational::Rational;
