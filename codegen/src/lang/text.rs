//! Reading canonical expressions from the math-like text form that `Display` prints.

use crate::algebra::poly::{AlgebraError, Expr};
use crate::lang::ast::{Ast, AstKind, BinOp, ParseError, Pos};

/// An error reading an expression: bad syntax, or an operation the canonical form cannot hold.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExprError {
    /// The text is not an expression.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// The expression is well formed but not representable (e.g. division by a sum).
    #[error("{pos}: {error}")]
    Algebra {
        /// Where the offending operation was written.
        pos: Pos,
        /// What is wrong.
        error: AlgebraError,
    },
    /// A construct that has no meaning as a plain expression (vectors, unknown functions).
    #[error("{pos}: {message}")]
    Unsupported {
        /// Where it was written.
        pos: Pos,
        /// What is wrong.
        message: String,
    },
}

impl Expr {
    /// Parses the text form, e.g. `3*x^2 - 1/2*l^-1*sin(theta)`.
    pub fn parse(text: &str) -> Result<Expr, ExprError> {
        Expr::from_ast(&Ast::parse_str(text)?)
    }

    /// Lowers a syntax tree with every name a free symbol and only `sin`/`cos` as functions.
    pub fn from_ast(ast: &Ast) -> Result<Expr, ExprError> {
        let at = |error| ExprError::Algebra {
            pos: ast.span.start,
            error,
        };
        Ok(match &ast.kind {
            AstKind::Number(q) => Expr::constant(q.clone()),
            AstKind::Name(n) => Expr::symbol(n),
            AstKind::Neg(a) => -Expr::from_ast(a)?,
            AstKind::Binary(op, a, b) => {
                let lhs = Expr::from_ast(a)?;
                if *op == BinOp::Pow {
                    let exponent = Expr::from_ast(b)?;
                    let n = integer_exponent(&exponent).map_err(|error| ExprError::Algebra {
                        pos: b.span.start,
                        error,
                    })?;
                    return lhs.pow(n).map_err(at);
                }
                let rhs = Expr::from_ast(b)?;
                match op {
                    BinOp::Add => lhs + rhs,
                    BinOp::Sub => lhs - rhs,
                    BinOp::Mul => lhs * rhs,
                    BinOp::Div => lhs.div(&rhs).map_err(|error| ExprError::Algebra {
                        pos: b.span.start,
                        error,
                    })?,
                    BinOp::Pow => unreachable_pow(),
                }
            }
            AstKind::Call(name, args) => match (name.as_str(), args.as_slice()) {
                ("sin" | "cos", [arg]) => {
                    let inner = Expr::from_ast(arg)?;
                    trig(name, &inner).map_err(at)?
                }
                _ => {
                    return Err(ExprError::Unsupported {
                        pos: ast.span.start,
                        message: format!(
                            "unknown function `{name}` with {} argument(s); known: sin(a), cos(a) of an integer combination of symbols",
                            args.len()
                        ),
                    })
                }
            },
            AstKind::Vector(_) | AstKind::Index(..) => {
                return Err(ExprError::Unsupported {
                    pos: ast.span.start,
                    message: "a vector cannot be used as a number here".into(),
                })
            }
        })
    }
}

fn unreachable_pow() -> Expr {
    // Powers return early above; kept total so no panic path exists.
    Expr::zero()
}

/// The largest exponent magnitude of a power: `x^1024` is one term, and a larger power of a sum
/// is beyond the term limit anyway.
pub(crate) const MAX_EXPONENT: u32 = 1024;

/// The exponent as a small integer, or an error naming it.
pub(crate) fn integer_exponent(exponent: &Expr) -> Result<i32, AlgebraError> {
    let not_integer = || AlgebraError::NonIntegerExponent {
        exponent: exponent.to_string(),
    };
    let q = exponent.as_constant().ok_or_else(not_integer)?;
    if !q.is_integer() {
        return Err(not_integer());
    }
    q.to_i64()
        .and_then(|n| i32::try_from(n).ok())
        .filter(|n| n.unsigned_abs() <= MAX_EXPONENT)
        .ok_or_else(|| AlgebraError::ExponentTooLarge {
            exponent: exponent.to_string(),
            limit: MAX_EXPONENT,
        })
}

/// `sin(arg)` or `cos(arg)` for a single-symbol or zero argument.
pub(crate) fn trig(function: &str, arg: &Expr) -> Result<Expr, AlgebraError> {
    if function == "sin" {
        Expr::sin_of(arg)
    } else {
        Expr::cos_of(arg)
    }
}
