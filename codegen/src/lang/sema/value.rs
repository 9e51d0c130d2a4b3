//! Values of the model language and their algebra, as pure functions: every operation returns
//! its value or the one diagnostic that stops it, and the caller records the diagnostic.
//!
//! A [`Value::Piecewise`] is `base + pieces[e]` on element `e` of a mesh; the algebra keeps the
//! common part in `base`, so a beam's energy is not copied into every element when a particle
//! term is added to it.

use crate::algebra::parallel;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::lang::ast::{BinOp, Span};
use crate::lang::diagnostic::Diagnostic;
use crate::lang::text::integer_exponent;

/// A value, or the diagnostic that explains why there is none.
pub(super) type Checked<T> = Result<T, Diagnostic>;

/// The value of an expression in the model language.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Value {
    Scalar(Expr),
    Vector(Vec<Expr>),
    Matrix(Vec<Vec<Expr>>),
    /// `base + pieces[e]` on element `e` of a mesh in `var`; base and pieces are never
    /// piecewise themselves.
    Piecewise(Box<Piecewise>),
}

/// A value that differs per mesh element.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Piecewise {
    /// The variable whose element selects the piece: the space variable, or a coordinate
    /// once a field is evaluated `at` it.
    pub(super) var: String,
    /// The mesh nodes, increasing.
    pub(super) breaks: Vec<Expr>,
    /// The part every element shares.
    pub(super) base: Value,
    /// The part of each element.
    pub(super) pieces: Vec<Value>,
}

impl Piecewise {
    pub(super) fn same_mesh(&self, other: &Piecewise) -> bool {
        self.var == other.var && self.breaks == other.breaks
    }
}

impl Value {
    /// What the value is, for messages: `a scalar`, `a piecewise vector`.
    pub(super) fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a scalar",
            Value::Vector(_) => "a vector",
            Value::Matrix(_) => "a matrix",
            Value::Piecewise(p) => match p.base {
                Value::Scalar(_) => "a piecewise scalar",
                Value::Vector(_) => "a piecewise vector",
                _ => "a piecewise matrix",
            },
        }
    }

    /// Applies `f` to every expression the value holds.
    pub(super) fn map(
        &self,
        f: &mut dyn FnMut(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<Value, AlgebraError> {
        Ok(match self {
            Value::Piecewise(p) => Value::Piecewise(Box::new(Piecewise {
                var: p.var.clone(),
                breaks: p.breaks.clone(),
                base: p.base.map(f)?,
                pieces: p
                    .pieces
                    .iter()
                    .map(|v| v.map(f))
                    .collect::<Result<_, _>>()?,
            })),
            Value::Scalar(e) => Value::Scalar(f(e)?),
            Value::Vector(v) => Value::Vector(v.iter().map(&mut *f).collect::<Result<_, _>>()?),
            Value::Matrix(m) => Value::Matrix(
                m.iter()
                    .map(|row| row.iter().map(&mut *f).collect::<Result<_, _>>())
                    .collect::<Result<_, _>>()?,
            ),
        })
    }

    /// [`Value::map_at`] of a function that can run on any thread: the pieces of a piecewise
    /// value are mapped on the machine's threads.
    pub(super) fn map_shared(
        &self,
        span: Span,
        f: &(dyn Fn(&Expr) -> Result<Expr, AlgebraError> + Sync),
    ) -> Checked<Value> {
        match self {
            Value::Piecewise(p) => {
                let base = p.base.map_at(span, &mut |e| f(e))?;
                let pieces = each_piece(&p.pieces, &|v| v.map_at(span, &mut |e| f(e)))?;
                Ok(piecewise(p, base, pieces))
            }
            v => v.map_at(span, &mut |e| f(e)),
        }
    }

    /// [`Value::map`] with an algebra error reported at `span`.
    pub(super) fn map_at(
        &self,
        span: Span,
        f: &mut dyn FnMut(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Checked<Value> {
        algebra(span, self.map(f))
    }
}

/// The diagnostic `message` at `span`.
pub(super) fn fail<T>(span: Span, message: impl Into<String>) -> Checked<T> {
    Err(Diagnostic::new(span, message))
}

/// An algebra error as a diagnostic at `span`.
pub(super) fn algebra<T>(span: Span, r: Result<T, AlgebraError>) -> Checked<T> {
    r.map_err(|e| Diagnostic::new(span, e.to_string()))
}

/// The piecewise value `base + pieces` on the mesh of `like`.
fn piecewise(like: &Piecewise, base: Value, pieces: Vec<Value>) -> Value {
    Value::Piecewise(Box::new(Piecewise {
        var: like.var.clone(),
        breaks: like.breaks.clone(),
        base,
        pieces,
    }))
}

/// `-v`.
pub(super) fn negate(v: &Value, span: Span) -> Checked<Value> {
    v.map_at(span, &mut |e| Ok(-e))
}

/// `a + b` where neither operand has a span of its own.
pub(super) fn plain_add(a: Value, b: Value, span: Span) -> Checked<Value> {
    binary(BinOp::Add, a, b, span, span)
}

/// `lhs op rhs`; `span` covers the whole operation, `rhs_span` the right operand.
pub(super) fn binary(
    op: BinOp,
    lhs: Value,
    rhs: Value,
    span: Span,
    rhs_span: Span,
) -> Checked<Value> {
    use Value::*;
    if matches!(lhs, Piecewise(_)) || matches!(rhs, Piecewise(_)) {
        return binary_piecewise(op, lhs, rhs, span, rhs_span);
    }
    let (lhs, rhs) = match (op, lhs, rhs) {
        (BinOp::Add | BinOp::Sub, Scalar(a), Scalar(b)) => {
            return Ok(Scalar(add_in_place(op == BinOp::Sub, a, b)))
        }
        (_, lhs, rhs) => (lhs, rhs),
    };
    match (op, &lhs, &rhs) {
        (BinOp::Add | BinOp::Sub, Vector(a), Vector(b)) if a.len() == b.len() => Ok(Vector(
            a.iter()
                .zip(b)
                .map(|(x, y)| if op == BinOp::Add { x + y } else { x - y })
                .collect(),
        )),
        (BinOp::Mul, Scalar(s), other) | (BinOp::Mul, other, Scalar(s)) => {
            other.map_at(span, &mut |e| s.checked_mul(e))
        }
        (BinOp::Mul, Matrix(m), Vector(v)) if m.iter().all(|row| row.len() == v.len()) => {
            let rows = m.iter().map(|row| inner(row.iter().zip(v)));
            algebra(span, rows.collect::<Result<_, _>>().map(Vector))
        }
        (BinOp::Mul, Matrix(a), Matrix(b)) if a.iter().all(|row| row.len() == b.len()) => {
            let cols = b.first().map_or(0, |r| r.len());
            let rows = a.iter().map(|row| {
                (0..cols)
                    .map(|j| inner(row.iter().zip(b.iter().map(|brow| &brow[j]))))
                    .collect::<Result<Vec<_>, _>>()
            });
            algebra(span, rows.collect::<Result<_, _>>().map(Matrix))
        }
        (BinOp::Div, other, Scalar(d)) => {
            let inverse = algebra(rhs_span, d.reciprocal())?;
            other.map_at(span, &mut |e| e.checked_mul(&inverse))
        }
        (BinOp::Pow, Scalar(base), Scalar(exp)) => {
            let n = algebra(rhs_span, integer_exponent(exp))?;
            algebra(span, base.pow(n).map(Scalar))
        }
        _ => {
            let symbol = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
                BinOp::Pow => "^",
            };
            fail(
                span,
                format!(
                    "cannot apply `{symbol}` to {} and {}",
                    lhs.kind(),
                    rhs.kind()
                ),
            )
        }
    }
}

/// `a + b`, or `a - b` when `subtract`, formed in place in the larger operand: a sum over a
/// mesh's elements grows with every element, and copying it for each addition made the sum
/// quadratic in the mesh size.
fn add_in_place(subtract: bool, mut a: Expr, mut b: Expr) -> Expr {
    if a.len() >= b.len() {
        if subtract {
            a -= &b;
        } else {
            a += &b;
        }
        a
    } else {
        if subtract {
            b = -b;
        }
        b += &a;
        b
    }
}

/// [`binary`] where an operand is piecewise.
fn binary_piecewise(
    op: BinOp,
    lhs: Value,
    rhs: Value,
    span: Span,
    rhs_span: Span,
) -> Checked<Value> {
    let mul = &|a, b| binary(BinOp::Mul, a, b, span, rhs_span);
    match op {
        BinOp::Mul => {
            let commutes = scalar_valued(&lhs) && scalar_valued(&rhs);
            bilinear(lhs, rhs, span, commutes, mul)
        }
        BinOp::Add | BinOp::Sub => match (lhs, rhs) {
            (Value::Piecewise(p), Value::Piecewise(q)) if p.same_mesh(&q) => {
                let base = binary(op, p.base.clone(), q.base.clone(), span, rhs_span)?;
                let mut pieces = Vec::new();
                for (pe, qe) in p.pieces.iter().zip(&q.pieces) {
                    pieces.push(binary(op, pe.clone(), qe.clone(), span, rhs_span)?);
                }
                Ok(piecewise(&p, base, pieces))
            }
            (Value::Piecewise(p), Value::Piecewise(q)) => different_meshes(&p, &q, span),
            (Value::Piecewise(p), b) => {
                let base = binary(op, p.base.clone(), b, span, rhs_span)?;
                Ok(piecewise(&p, base, p.pieces.clone()))
            }
            (a, Value::Piecewise(q)) => {
                let base = binary(op, a, q.base.clone(), span, rhs_span)?;
                let pieces = q
                    .pieces
                    .iter()
                    .map(|qe| {
                        if op == BinOp::Sub {
                            negate(qe, span)
                        } else {
                            Ok(qe.clone())
                        }
                    })
                    .collect::<Checked<Vec<_>>>()?;
                Ok(piecewise(&q, base, pieces))
            }
            (a, b) => binary(op, a, b, span, rhs_span),
        },
        BinOp::Div => match (lhs, rhs) {
            (Value::Piecewise(p), d @ Value::Scalar(_)) => {
                let base = binary(op, p.base.clone(), d.clone(), span, rhs_span)?;
                let pieces = p
                    .pieces
                    .iter()
                    .map(|pe| binary(op, pe.clone(), d.clone(), span, rhs_span))
                    .collect::<Checked<Vec<_>>>()?;
                Ok(piecewise(&p, base, pieces))
            }
            _ => fail(
                rhs_span,
                "cannot divide by a piecewise value (a field on the mesh)",
            ),
        },
        BinOp::Pow => {
            let n = match &rhs {
                Value::Scalar(e) => e
                    .as_constant()
                    .and_then(|q| q.to_i64())
                    .filter(|n| (0..=16).contains(n)),
                _ => None,
            };
            let Some(n) = n else {
                return fail(
                    rhs_span,
                    "a piecewise value can only be raised to a constant power from 0 to 16",
                );
            };
            let mut result = Value::Scalar(Expr::int(1));
            for _ in 0..n {
                let commutes = scalar_valued(&result) && scalar_valued(&lhs);
                result = bilinear(result, lhs.clone(), span, commutes, mul)?;
            }
            Ok(result)
        }
    }
}

fn different_meshes(p: &Piecewise, q: &Piecewise, span: Span) -> Checked<Value> {
    fail(
        span,
        format!(
            "cannot combine values piecewise in `{}` and in `{}`",
            p.var, q.var
        ),
    )
}

/// A bilinear operation `f` (product, dot product) where an operand may be piecewise:
/// `(a + p_e)(b + q_e) = ab + (a q_e + p_e b + p_e q_e)`.
pub(super) fn bilinear(
    lhs: Value,
    rhs: Value,
    span: Span,
    commutes: bool,
    f: &(dyn Fn(Value, Value) -> Checked<Value> + Sync),
) -> Checked<Value> {
    match (lhs, rhs) {
        (Value::Piecewise(p), Value::Piecewise(q)) => {
            if !p.same_mesh(&q) {
                return different_meshes(&p, &q, span);
            }
            // f(x, x) of a commuting f (a square, dot(v, v)): the two cross terms of each
            // piece are one term twice.
            let square = commutes && p == q;
            let base = f(p.base.clone(), q.base.clone())?;
            let pairs: Vec<(&Value, &Value)> = p.pieces.iter().zip(&q.pieces).collect();
            let piece = |(pe, qe): &(&Value, &Value)| {
                let a = f(p.base.clone(), (*qe).clone())?;
                let ab = if square {
                    plain_add(a.clone(), a, span)?
                } else {
                    let b = f((*pe).clone(), q.base.clone())?;
                    plain_add(a, b, span)?
                };
                let c = f((*pe).clone(), (*qe).clone())?;
                plain_add(ab, c, span)
            };
            let pieces = each_piece(&pairs, &piece)?;
            Ok(piecewise(&p, base, pieces))
        }
        (Value::Piecewise(p), b) => {
            let base = f(p.base.clone(), b.clone())?;
            let pieces = each_piece(&p.pieces, &|pe| f(pe.clone(), b.clone()))?;
            Ok(piecewise(&p, base, pieces))
        }
        (a, Value::Piecewise(q)) => {
            let base = f(a.clone(), q.base.clone())?;
            let pieces = each_piece(&q.pieces, &|qe| f(a.clone(), qe.clone()))?;
            Ok(piecewise(&q, base, pieces))
        }
        (a, b) => f(a, b),
    }
}

/// `f` of every piece of a mesh, in order, on the machine's threads when the mesh has enough
/// elements to pay for them; the first failure in element order is the one reported.
pub(super) fn each_piece<T: Sync>(
    pieces: &[T],
    f: &(dyn Fn(&T) -> Checked<Value> + Sync),
) -> Checked<Vec<Value>> {
    /// Fewer pieces than this are done on this thread.
    const SHARED_FROM: usize = 8;
    let threads = match pieces.len() >= SHARED_FROM {
        true => parallel::threads(),
        false => 1,
    };
    parallel::map(pieces, threads, f).into_iter().collect()
}

/// `sum a_k b_k` within the size limits of one polynomial.
fn inner<'a>(pairs: impl Iterator<Item = (&'a Expr, &'a Expr)>) -> Result<Expr, AlgebraError> {
    Expr::checked_inner(pairs)
}

/// Whether a value is a scalar, piecewise or not: scalar products commute.
fn scalar_valued(v: &Value) -> bool {
    match v {
        Value::Scalar(_) => true,
        Value::Piecewise(p) => scalar_valued(&p.base),
        _ => false,
    }
}

/// `dot(x, y)` of two vectors of the same length, piecewise or not.
pub(super) fn dot(x: Value, y: Value, span: Span) -> Checked<Value> {
    bilinear(x, y, span, true, &|x, y| match (x, y) {
        (Value::Vector(x), Value::Vector(y)) if x.len() == y.len() => {
            algebra(span, inner(x.iter().zip(&y)).map(Value::Scalar))
        }
        (x, y) => fail(
            span,
            format!(
                "`dot` takes two vectors of the same length, found {} and {}",
                x.kind(),
                y.kind()
            ),
        ),
    })
}

/// `cross(x, y)` of two 3-vectors, piecewise or not.
pub(super) fn cross(x: Value, y: Value, span: Span) -> Checked<Value> {
    bilinear(x, y, span, false, &|x, y| match (x, y) {
        (Value::Vector(a), Value::Vector(b)) if a.len() == 3 && b.len() == 3 => {
            let component = |i: usize, j: usize| {
                let ab = a[i].checked_mul(&b[j])?;
                let ba = a[j].checked_mul(&b[i])?;
                Ok(&ab - &ba)
            };
            let items = [component(1, 2), component(2, 0), component(0, 1)];
            algebra(
                span,
                items
                    .into_iter()
                    .collect::<Result<_, _>>()
                    .map(Value::Vector),
            )
        }
        (x, y) => fail(
            span,
            format!(
                "`cross` takes two 3-vectors, found {} and {}",
                describe(&x),
                describe(&y)
            ),
        ),
    })
}

/// A value's kind with a vector's length, for messages: `a 2-vector`.
fn describe(v: &Value) -> String {
    match v {
        Value::Vector(items) => format!("a {}-vector", items.len()),
        other => other.kind().to_string(),
    }
}

/// A vector literal; components that are fields on a mesh make the vector piecewise.
pub(super) fn vector(values: Vec<Value>, span: Span) -> Checked<Value> {
    let scalar = |v: &Value| match v {
        Value::Scalar(e) => Ok(e.clone()),
        other => fail(
            span,
            format!("vector components must be scalars, found {}", other.kind()),
        ),
    };
    let mesh = values.iter().find_map(|v| match v {
        Value::Piecewise(p) => Some((p.var.clone(), p.breaks.clone(), p.pieces.len())),
        _ => None,
    });
    let Some((var, breaks, n)) = mesh else {
        let items: Checked<Vec<Expr>> = values.iter().map(scalar).collect();
        return items.map(Value::Vector);
    };
    let mut base = Vec::new();
    let mut pieces = vec![Vec::new(); n];
    for v in &values {
        match v {
            Value::Piecewise(p) if p.var == var && p.breaks == breaks => {
                base.push(scalar(&p.base)?);
                for (e, piece) in p.pieces.iter().enumerate() {
                    pieces[e].push(scalar(piece)?);
                }
            }
            Value::Piecewise(_) => {
                return fail(span, "vector components are piecewise on different meshes")
            }
            plain => {
                base.push(scalar(plain)?);
                pieces.iter_mut().for_each(|p| p.push(Expr::zero()));
            }
        }
    }
    Ok(Value::Piecewise(Box::new(Piecewise {
        var,
        breaks,
        base: Value::Vector(base),
        pieces: pieces.into_iter().map(Value::Vector).collect(),
    })))
}

/// `v[i]`, a component of a vector counted from 0; `v_span` and `i_span` locate the operands.
pub(super) fn index(vector: Value, index: &Expr, v_span: Span, i_span: Span) -> Checked<Value> {
    let k = index.as_constant().and_then(|q| q.to_i64());
    let pick = |v: &Value| match (v, k) {
        (Value::Vector(items), Some(k)) if k >= 0 && (k as usize) < items.len() => {
            Some(Value::Scalar(items[k as usize].clone()))
        }
        _ => None,
    };
    if let Value::Piecewise(p) = vector {
        let base = pick(&p.base);
        let pieces: Option<Vec<Value>> = p.pieces.iter().map(pick).collect();
        return match (base, pieces) {
            (Some(base), Some(pieces)) => Ok(piecewise(&p, base, pieces)),
            _ => fail(
                i_span,
                format!(
                    "index `{index}` does not select a component of {}",
                    p.base.kind()
                ),
            ),
        };
    }
    match (pick(&vector), vector) {
        (Some(v), _) => Ok(v),
        (None, Value::Vector(items)) => fail(
            i_span,
            format!(
                "index `{index}` out of range: the vector has {} components, counted from 0",
                items.len()
            ),
        ),
        (None, other) => fail(
            v_span,
            format!("only vectors can be indexed, found {}", other.kind()),
        ),
    }
}
