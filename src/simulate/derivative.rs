//! Exact derivatives of scenario expressions with respect to one name (time, for prescribed
//! motion), on the syntax tree itself: the numeric functions of scenario files (`exp`,
//! `sin(3*t)`, `sqrt`) lie outside the generator's polynomial algebra, so the chain rule is
//! applied node by node, with exact rational constants and zero and one folded away.

use flexlink_codegen::{language::Ast, language::AstKind, language::BinOp, Rational, Span};

use super::expr::CompileError;

/// `d ast / d name`; every other name is a constant. Fails on a function without a derivative
/// rule (none of the table's functions) and on vectors.
pub fn derivative(ast: &Ast, name: &str) -> Result<Ast, CompileError> {
    let span = ast.span;
    let d = |a: &Ast| derivative(a, name);
    Ok(match &ast.kind {
        AstKind::Number(_) => num(0, span),
        AstKind::Name(n) => num(i64::from(n == name), span),
        AstKind::Neg(a) => neg(d(a)?),
        AstKind::Binary(op, a, b) => {
            let (da, db) = (d(a)?, d(b)?);
            let (a, b) = ((**a).clone(), (**b).clone());
            match op {
                BinOp::Add => add(da, db),
                BinOp::Sub => sub(da, db),
                BinOp::Mul => add(mul(da, b), mul(a, db)),
                // (a/b)' = a'/b - a b' / b^2
                BinOp::Div => sub(
                    div(da, b.clone()),
                    div(mul(a, db), pow(b, Rational::integer(2))),
                ),
                BinOp::Pow => match &b.kind {
                    // (a^n)' = n a^(n-1) a'
                    AstKind::Number(n) => mul(
                        mul(number(n.clone(), span), pow(a, n - &Rational::integer(1))),
                        da,
                    ),
                    // (a^b)' = a^b (b' ln a + b a' / a)
                    _ => mul(
                        ast.clone(),
                        add(mul(db, call("ln", vec![a.clone()])), div(mul(b, da), a)),
                    ),
                },
            }
        }
        AstKind::Call(f, args) => return call_derivative(ast, f, args, name),
        AstKind::Vector(_) | AstKind::Index(..) => {
            return Err(CompileError {
                pos: span.start,
                message: "a vector cannot be differentiated".into(),
            })
        }
    })
}

/// The chain rule through one of the numeric functions.
fn call_derivative(ast: &Ast, f: &str, args: &[Ast], name: &str) -> Result<Ast, CompileError> {
    let span = ast.span;
    let arg = |i: usize| args.get(i).cloned().unwrap_or_else(|| num(0, span));
    let da = derivative(&arg(0), name)?;
    Ok(match (f, args.len()) {
        ("sin", 1) => mul(call("cos", vec![arg(0)]), da),
        ("cos", 1) => neg(mul(call("sin", vec![arg(0)]), da)),
        // tan' = 1 + tan^2
        ("tan", 1) => mul(
            add(num(1, span), pow(ast.clone(), Rational::integer(2))),
            da,
        ),
        ("sqrt", 1) => div(da, mul(num(2, span), ast.clone())),
        ("exp", 1) => mul(ast.clone(), da),
        ("ln", 1) => div(da, arg(0)),
        // Piecewise constant slopes: the derivative away from the kinks.
        ("abs", 1) => mul(call("sign", vec![arg(0)]), da),
        ("sign", 1) => num(0, span),
        // min(a, b) = (a + b - |a - b|) / 2 and max(a, b) = (a + b + |a - b|) / 2.
        ("min", 2) | ("max", 2) => {
            let db = derivative(&arg(1), name)?;
            let s = mul(
                call("sign", vec![sub(arg(0), arg(1))]),
                sub(da.clone(), db.clone()),
            );
            let sum = if f == "min" {
                sub(add(da, db), s)
            } else {
                add(add(da, db), s)
            };
            div(sum, num(2, span))
        }
        _ => {
            return Err(CompileError {
                pos: span.start,
                message: format!(
                    "no derivative of function `{f}` with {} argument(s)",
                    args.len()
                ),
            })
        }
    })
}

fn number(q: Rational, span: Span) -> Ast {
    Ast {
        kind: AstKind::Number(q),
        span,
    }
}

fn num(n: i64, span: Span) -> Ast {
    number(Rational::integer(n), span)
}

fn constant(a: &Ast) -> Option<&Rational> {
    match &a.kind {
        AstKind::Number(q) => Some(q),
        _ => None,
    }
}

fn node(kind: AstKind, span: Span) -> Ast {
    Ast { kind, span }
}

fn call(f: &str, args: Vec<Ast>) -> Ast {
    let span = args.first().map_or_else(Span::default, |a| a.span);
    node(AstKind::Call(f.to_string(), args), span)
}

fn neg(a: Ast) -> Ast {
    match constant(&a) {
        Some(q) => number(-q, a.span),
        None => match a.kind {
            AstKind::Neg(inner) => *inner,
            _ => {
                let span = a.span;
                node(AstKind::Neg(Box::new(a)), span)
            }
        },
    }
}

fn binary(op: BinOp, a: Ast, b: Ast) -> Ast {
    let span = a.span.join(b.span);
    node(AstKind::Binary(op, Box::new(a), Box::new(b)), span)
}

fn add(a: Ast, b: Ast) -> Ast {
    match (constant(&a), constant(&b)) {
        (Some(x), Some(y)) => number(x + y, a.span),
        (Some(x), _) if x.is_zero() => b,
        (_, Some(y)) if y.is_zero() => a,
        _ => binary(BinOp::Add, a, b),
    }
}

fn sub(a: Ast, b: Ast) -> Ast {
    match (constant(&a), constant(&b)) {
        (Some(x), Some(y)) => number(x - y, a.span),
        (Some(x), _) if x.is_zero() => neg(b),
        (_, Some(y)) if y.is_zero() => a,
        _ => binary(BinOp::Sub, a, b),
    }
}

fn mul(a: Ast, b: Ast) -> Ast {
    match (constant(&a), constant(&b)) {
        (Some(x), Some(y)) => number(x * y, a.span),
        (Some(x), _) | (_, Some(x)) if x.is_zero() => num(0, a.span),
        (Some(x), _) if x.is_one() => b,
        (_, Some(y)) if y.is_one() => a,
        _ => binary(BinOp::Mul, a, b),
    }
}

fn div(a: Ast, b: Ast) -> Ast {
    match (constant(&a), constant(&b)) {
        (Some(x), _) if x.is_zero() => num(0, a.span),
        (_, Some(y)) if y.is_one() => a,
        (Some(x), Some(y)) => match x.checked_div(y) {
            Some(q) => number(q, a.span),
            None => binary(BinOp::Div, a, b),
        },
        _ => binary(BinOp::Div, a, b),
    }
}

fn pow(a: Ast, n: Rational) -> Ast {
    if n.is_zero() {
        return num(1, a.span);
    }
    if n.is_one() {
        return a;
    }
    let span = a.span;
    binary(BinOp::Pow, a, number(n, span))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(a: &Ast, t: f64) -> f64 {
        a.eval_f64(&|n| match n {
            "t" => Some(t),
            "w" => Some(1.7),
            _ => None,
        })
        .unwrap()
    }

    /// Every rule against a central difference at a few points.
    #[test]
    fn derivatives_agree_with_finite_differences() {
        let cases = [
            "3*t^2 - 2*t + 5",
            "0.5*sin(w*t) * cos(2*t)",
            "exp(-t/2) * tan(t/3)",
            "sqrt(1 + t^2) / (2 + t)",
            "ln(2 + t) - abs(t - 0.3) + min(t, 0.6) * max(2*t, 1)",
            "(1 + t)^t + t^(-2) + sign(t)",
            "-(t^3) / w + (t/w)^2",
        ];
        for text in cases {
            let f = Ast::parse_str(text).unwrap();
            let df = derivative(&f, "t").unwrap();
            let ddf = derivative(&df, "t").unwrap();
            for t in [0.41, 0.77, 1.3] {
                let h = 1e-5;
                let fd = (eval(&f, t + h) - eval(&f, t - h)) / (2.0 * h);
                let fdd = (eval(&df, t + h) - eval(&df, t - h)) / (2.0 * h);
                let (d1, d2) = (eval(&df, t), eval(&ddf, t));
                assert!(
                    (d1 - fd).abs() < 1e-7 * (1.0 + fd.abs()),
                    "{text}: {d1} vs {fd}"
                );
                assert!(
                    (d2 - fdd).abs() < 1e-6 * (1.0 + fdd.abs()),
                    "{text}'': {d2} vs {fdd}"
                );
            }
        }
    }

    #[test]
    fn constants_fold_exactly() {
        let f = Ast::parse_str("0.5*t^2 + w").unwrap();
        let ddf = derivative(&derivative(&f, "t").unwrap(), "t").unwrap();
        assert_eq!(ddf.kind, AstKind::Number(Rational::integer(1)));
        let f = Ast::parse_str("w*sin(t)").unwrap();
        let dw = derivative(&f, "w").unwrap();
        assert!(matches!(&dw.kind, AstKind::Call(name, _) if name == "sin"));
    }
}
