//! The syntax tree of the expression language shared by model files, scenario files and tests.
//!
//! Parsed with syn's token-level API so that the same grammar works on a file's text and inside
//! the proc macro, with `^` as a right-associative power that binds tighter than `*` (unlike
//! Rust's `^`). Every node keeps the line and column where it was written.

use std::fmt;

use proc_macro2::Span as TokenSpan;
use syn::parse::{ParseStream, Parser};
use syn::{Ident, Lit, Token};

use crate::algebra::rational::Rational;
use crate::lang::numeric::numeric_function;

/// A 1-based line and column in the text an expression came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Pos {
    /// Line, counted from 1.
    pub line: usize,
    /// Column in characters, counted from 1.
    pub column: usize,
}

/// Where a piece of text starts and ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Span {
    /// First character.
    pub start: Pos,
    /// One past the last character.
    pub end: Pos,
}

impl Span {
    /// The file's first character (line 1, column 1), for what belongs to no one place, such
    /// as a missing `model NAME;`.
    pub fn file_start() -> Span {
        let start = Pos { line: 1, column: 1 };
        Span { start, end: start }
    }

    /// The location of a token.
    pub(crate) fn of(span: TokenSpan) -> Span {
        let (start, end) = (span.start(), span.end());
        Span {
            start: Pos {
                line: start.line,
                column: start.column + 1,
            },
            end: Pos {
                line: end.line,
                column: end.column + 1,
            },
        }
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`, integer powers
    Pow,
}

/// A node of the syntax tree.
#[derive(Clone, Debug, PartialEq)]
pub enum AstKind {
    /// An exact number; decimal literals are read exactly (`0.6` is `3/5`).
    Number(Rational),
    /// A name: a symbol, a parameter, a coordinate, a local definition.
    Name(String),
    /// Unary minus.
    Neg(Box<Ast>),
    /// `lhs op rhs`.
    Binary(BinOp, Box<Ast>, Box<Ast>),
    /// `name(arg, ...)`.
    Call(String, Vec<Ast>),
    /// `[a, b, ...]`, a column vector.
    Vector(Vec<Ast>),
    /// `v[i]`, a component of a vector (counted from 0).
    Index(Box<Ast>, Box<Ast>),
}

/// An expression with its location.
#[derive(Clone, Debug, PartialEq)]
pub struct Ast {
    /// What it is.
    pub kind: AstKind,
    /// Where it was written.
    pub span: Span,
}

/// A comparison `lhs op rhs`, as used for events such as `u > l`.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// Left side.
    pub lhs: Ast,
    /// The comparison.
    pub op: CmpOp,
    /// Right side.
    pub rhs: Ast,
}

/// A comparison operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CmpOp {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

/// A syntax error with its location.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{pos}: {message}")]
pub struct ParseError {
    /// Where the text stops making sense.
    pub pos: Pos,
    /// What was expected.
    pub message: String,
}

impl ParseError {
    /// Converts syn's error, keeping its location.
    pub(crate) fn from_syn(err: &syn::Error) -> ParseError {
        ParseError {
            pos: Span::of(err.span()).start,
            message: err.to_string(),
        }
    }
}

/// An error evaluating an expression numerically.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// A name with no value; usually a misspelt symbol or a missing parameter.
    #[error("{pos}: unknown name `{name}`")]
    UnknownName {
        /// The name.
        name: String,
        /// Where it was used.
        pos: Pos,
    },
    /// A function the numeric evaluator does not know, or one called with the wrong arity.
    #[error("{pos}: unknown function `{name}` with {arity} argument(s); known: sin, cos, tan, sqrt, exp, ln, abs, min, max, sign")]
    UnknownFunction {
        /// The name.
        name: String,
        /// How many arguments it was given.
        arity: usize,
        /// Where it was used.
        pos: Pos,
    },
    /// A vector where a number is needed.
    #[error("{pos}: a vector cannot be used as a number here")]
    VectorValue {
        /// Where the vector was written.
        pos: Pos,
    },
}

impl Ast {
    /// Parses an expression from text, reporting the position of the first error.
    pub fn parse_str(text: &str) -> Result<Ast, ParseError> {
        parse_whole
            .parse_str(text)
            .map_err(|e| ParseError::from_syn(&e))
    }

    /// The names this expression mentions (excluding function names), in first-use order.
    pub fn names(&self) -> Vec<(&str, Pos)> {
        let mut out = Vec::new();
        self.collect_names(&mut out);
        out
    }

    fn collect_names<'a>(&'a self, out: &mut Vec<(&'a str, Pos)>) {
        match &self.kind {
            AstKind::Number(_) => {}
            AstKind::Name(n) => out.push((n, self.span.start)),
            AstKind::Neg(a) => a.collect_names(out),
            AstKind::Binary(_, a, b) => {
                a.collect_names(out);
                b.collect_names(out);
            }
            AstKind::Call(_, args) | AstKind::Vector(args) => {
                args.iter().for_each(|a| a.collect_names(out));
            }
            AstKind::Index(v, i) => {
                v.collect_names(out);
                i.collect_names(out);
            }
        }
    }

    /// Evaluates numerically with IEEE semantics (`x/0` is infinite, not an error).
    pub fn eval_f64(&self, env: &dyn Fn(&str) -> Option<f64>) -> Result<f64, EvalError> {
        Ok(match &self.kind {
            AstKind::Number(q) => q.to_f64(),
            AstKind::Name(n) => env(n).ok_or_else(|| EvalError::UnknownName {
                name: n.clone(),
                pos: self.span.start,
            })?,
            AstKind::Neg(a) => -a.eval_f64(env)?,
            AstKind::Binary(op, a, b) => {
                let (a, b) = (a.eval_f64(env)?, b.eval_f64(env)?);
                match op {
                    BinOp::Add => a + b,
                    BinOp::Sub => a - b,
                    BinOp::Mul => a * b,
                    BinOp::Div => a / b,
                    BinOp::Pow if b.fract() == 0.0 && b.abs() <= i32::MAX as f64 => {
                        a.powi(b as i32)
                    }
                    BinOp::Pow => a.powf(b),
                }
            }
            AstKind::Call(name, args) => {
                let values = args
                    .iter()
                    .map(|a| a.eval_f64(env))
                    .collect::<Result<Vec<f64>, _>>()?;
                call_f64(name, &values).ok_or_else(|| EvalError::UnknownFunction {
                    name: name.clone(),
                    arity: values.len(),
                    pos: self.span.start,
                })?
            }
            AstKind::Vector(_) | AstKind::Index(..) => {
                return Err(EvalError::VectorValue {
                    pos: self.span.start,
                })
            }
        })
    }
}

/// A numeric function of the language applied to its arguments; `None` for an unknown name or
/// the wrong arity.
fn call_f64(name: &str, args: &[f64]) -> Option<f64> {
    numeric_function(name, args.len())?.apply(args)
}

impl Condition {
    /// Parses `lhs op rhs` with op one of `< <= > >=`.
    pub fn parse_str(text: &str) -> Result<Condition, ParseError> {
        parse_condition
            .parse_str(text)
            .map_err(|e| ParseError::from_syn(&e))
    }

    /// Whether the condition holds.
    pub fn holds(&self, env: &dyn Fn(&str) -> Option<f64>) -> Result<bool, EvalError> {
        let (a, b) = (self.lhs.eval_f64(env)?, self.rhs.eval_f64(env)?);
        Ok(match self.op {
            CmpOp::Lt => a < b,
            CmpOp::Le => a <= b,
            CmpOp::Gt => a > b,
            CmpOp::Ge => a >= b,
        })
    }
}

/// `lhs op rhs`, the whole input.
fn parse_condition(input: ParseStream) -> syn::Result<Condition> {
    let lhs = parse_sum(input)?;
    let op = if input.peek(Token![<=]) {
        input.parse::<Token![<=]>()?;
        CmpOp::Le
    } else if input.peek(Token![>=]) {
        input.parse::<Token![>=]>()?;
        CmpOp::Ge
    } else if input.peek(Token![<]) {
        input.parse::<Token![<]>()?;
        CmpOp::Lt
    } else if input.peek(Token![>]) {
        input.parse::<Token![>]>()?;
        CmpOp::Gt
    } else {
        return Err(input.error("expected a comparison `<`, `<=`, `>` or `>=`"));
    };
    let rhs = parse_sum(input)?;
    if !input.is_empty() {
        return Err(input.error("unexpected text after the condition"));
    }
    Ok(Condition { lhs, op, rhs })
}

/// A whole expression: the input must be used up.
fn parse_whole(input: ParseStream) -> syn::Result<Ast> {
    let ast = parse_sum(input)?;
    if !input.is_empty() {
        return Err(input.error("expected an operator `+ - * / ^` or the end of the expression"));
    }
    Ok(ast)
}

/// Parses one expression from a stream, stopping at any token that cannot continue it
/// (a `;`, a `,`, a closing bracket), for use inside larger grammars.
pub(crate) fn parse_expr(input: ParseStream) -> syn::Result<Ast> {
    parse_sum(input)
}

fn binary(op: BinOp, lhs: Ast, rhs: Ast) -> Ast {
    let span = lhs.span.join(rhs.span);
    Ast {
        kind: AstKind::Binary(op, Box::new(lhs), Box::new(rhs)),
        span,
    }
}

fn parse_sum(input: ParseStream) -> syn::Result<Ast> {
    let mut lhs = parse_product(input)?;
    loop {
        let op = if input.peek(Token![+]) && !input.peek(Token![+=]) {
            input.parse::<Token![+]>()?;
            BinOp::Add
        } else if input.peek(Token![-]) && !input.peek(Token![->]) && !input.peek(Token![-=]) {
            input.parse::<Token![-]>()?;
            BinOp::Sub
        } else {
            return Ok(lhs);
        };
        let rhs = parse_product(input)?;
        lhs = binary(op, lhs, rhs);
    }
}

fn parse_product(input: ParseStream) -> syn::Result<Ast> {
    let mut lhs = parse_unary(input)?;
    loop {
        let op = if input.peek(Token![*]) && !input.peek(Token![*=]) {
            input.parse::<Token![*]>()?;
            BinOp::Mul
        } else if input.peek(Token![/]) && !input.peek(Token![/=]) {
            input.parse::<Token![/]>()?;
            BinOp::Div
        } else {
            return Ok(lhs);
        };
        let rhs = parse_unary(input)?;
        lhs = binary(op, lhs, rhs);
    }
}

fn parse_unary(input: ParseStream) -> syn::Result<Ast> {
    if input.peek(Token![-]) {
        let minus: Token![-] = input.parse()?;
        let operand = parse_unary(input)?;
        let span = Span::of(minus.span).join(operand.span);
        return Ok(Ast {
            kind: AstKind::Neg(Box::new(operand)),
            span,
        });
    }
    if input.peek(Token![+]) {
        input.parse::<Token![+]>()?;
        return parse_unary(input);
    }
    parse_power(input)
}

fn parse_power(input: ParseStream) -> syn::Result<Ast> {
    let mut base = parse_primary(input)?;
    while input.peek(syn::token::Bracket) {
        let content;
        let bracket = syn::bracketed!(content in input);
        let index = parse_whole(&content)?;
        let span = base.span.join(Span::of(bracket.span.join()));
        base = Ast {
            kind: AstKind::Index(Box::new(base), Box::new(index)),
            span,
        };
    }
    if input.peek(Token![^]) && !input.peek(Token![^=]) {
        input.parse::<Token![^]>()?;
        // Right-associative, and the exponent may carry its own sign: `l^-1`, `x^2^3`.
        let exponent = parse_unary(input)?;
        return Ok(binary(BinOp::Pow, base, exponent));
    }
    Ok(base)
}

fn parse_primary(input: ParseStream) -> syn::Result<Ast> {
    if input.peek(syn::token::Paren) {
        let content;
        syn::parenthesized!(content in input);
        let inner = parse_whole(&content)?;
        return Ok(inner);
    }
    if input.peek(syn::token::Bracket) {
        let content;
        let bracket = syn::bracketed!(content in input);
        let items = parse_list(&content)?;
        let span = Span::of(bracket.span.join());
        return Ok(Ast {
            kind: AstKind::Vector(items),
            span,
        });
    }
    if input.peek(Lit) {
        let lit: Lit = input.parse()?;
        let span = Span::of(lit.span());
        let value = match &lit {
            Lit::Int(i) => Rational::from_decimal(i.base10_digits()),
            Lit::Float(f) => Rational::from_decimal(f.base10_digits()),
            _ => None,
        };
        if let Lit::Int(i) = &lit {
            if !i.suffix().is_empty() {
                return Err(syn::Error::new(lit.span(), "numbers take no type suffix"));
            }
        }
        return match value {
            Some(q) => Ok(Ast {
                kind: AstKind::Number(q),
                span,
            }),
            None => Err(syn::Error::new(lit.span(), "expected a decimal number")),
        };
    }
    if input.peek(Ident) {
        let ident: Ident = input.parse()?;
        let mut span = Span::of(ident.span());
        let name = ident.to_string();
        if input.peek(syn::token::Paren) {
            let content;
            let paren = syn::parenthesized!(content in input);
            let args = parse_list(&content)?;
            span = span.join(Span::of(paren.span.join()));
            return Ok(Ast {
                kind: AstKind::Call(name, args),
                span,
            });
        }
        return Ok(Ast {
            kind: AstKind::Name(name),
            span,
        });
    }
    Err(input.error("expected a number, a name, `(` or `[`"))
}

fn parse_list(content: ParseStream) -> syn::Result<Vec<Ast>> {
    let mut items = Vec::new();
    while !content.is_empty() {
        items.push(parse_sum(content)?);
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    Ok(items)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str) -> f64 {
        Ast::parse_str(text)
            .unwrap()
            .eval_f64(&|n| if n == "x" { Some(2.0) } else { None })
            .unwrap()
    }

    #[test]
    fn power_binds_tighter_than_product_and_minus() {
        assert_eq!(eval("3*x^2 - 2*x^3"), 12.0 - 16.0);
        assert_eq!(eval("-x^2"), -4.0);
        assert_eq!(eval("2^-1"), 0.5);
        assert_eq!(eval("2^3^2"), 512.0);
        assert_eq!(eval("1/2*x"), 1.0);
        assert_eq!(eval("0.2*sin(3*x) + max(x, 1)"), 0.2 * 6f64.sin() + 2.0);
    }

    #[test]
    fn errors_have_positions() {
        let err = Ast::parse_str("3 * (x + )").unwrap_err();
        assert_eq!(
            err.pos,
            Pos {
                line: 1,
                column: 10
            }
        );
        let err = Ast::parse_str("x y").unwrap_err();
        assert_eq!(err.pos.column, 3);
        let unknown = Ast::parse_str("x + yy")
            .unwrap()
            .eval_f64(&|_| None)
            .unwrap_err();
        assert!(unknown.to_string().contains("`x`"));
    }

    #[test]
    fn conditions() {
        let c = Condition::parse_str("x >= 2").unwrap();
        assert!(c.holds(&|_| Some(2.0)).unwrap());
        assert!(!Condition::parse_str("x < 2")
            .unwrap()
            .holds(&|_| Some(2.0))
            .unwrap());
        assert!(Condition::parse_str("x").is_err());
    }
}
