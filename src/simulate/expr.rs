//! Input laws, events and recorded columns: expressions of the model language compiled once
//! into closures over a flat slot array, so that evaluating them inside a step resolves no
//! names and allocates nothing.

use flexlink_codegen::{
    language::Ast, language::AstKind, language::BinOp, language::CmpOp, language::Condition, Pos,
};

/// A compiled expression over the slot array.
pub type Compiled = Box<dyn Fn(&[f64]) -> f64 + Send + Sync>;

/// Why an expression could not be compiled, with its position inside the expression text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CompileError {
    /// Where in the expression.
    pub pos: Pos,
    /// What is wrong.
    pub message: String,
}

/// Compiles an expression; `slot` maps an allowed name to its index in the slot array.
pub fn compile(ast: &Ast, slot: &dyn Fn(&str) -> Option<usize>) -> Result<Compiled, CompileError> {
    let here = ast.span.start;
    Ok(match &ast.kind {
        AstKind::Number(q) => {
            let v = q.to_f64();
            Box::new(move |_| v)
        }
        AstKind::Name(name) => {
            let i = slot(name).ok_or_else(|| CompileError {
                pos: here,
                message: format!("unknown name `{name}`"),
            })?;
            Box::new(move |s| s[i])
        }
        AstKind::Neg(a) => {
            let a = compile(a, slot)?;
            Box::new(move |s| -a(s))
        }
        AstKind::Binary(op, a, b) => {
            if let (BinOp::Pow, AstKind::Number(q)) = (op, &b.kind) {
                let e = q.to_f64();
                let a = compile(a, slot)?;
                if e.fract() == 0.0 && e.abs() <= i32::MAX as f64 {
                    let n = e as i32;
                    return Ok(Box::new(move |s| a(s).powi(n)));
                }
                return Ok(Box::new(move |s| a(s).powf(e)));
            }
            let (a, b) = (compile(a, slot)?, compile(b, slot)?);
            match op {
                BinOp::Add => Box::new(move |s| a(s) + b(s)),
                BinOp::Sub => Box::new(move |s| a(s) - b(s)),
                BinOp::Mul => Box::new(move |s| a(s) * b(s)),
                BinOp::Div => Box::new(move |s| a(s) / b(s)),
                BinOp::Pow => Box::new(move |s| {
                    let (x, e) = (a(s), b(s));
                    if e.fract() == 0.0 && e.abs() <= i32::MAX as f64 {
                        x.powi(e as i32)
                    } else {
                        x.powf(e)
                    }
                }),
            }
        }
        AstKind::Call(name, args) => {
            let mut compiled = Vec::with_capacity(args.len());
            for a in args {
                compiled.push(compile(a, slot)?);
            }
            // One table of numeric functions for the whole project (the generator's).
            let function = flexlink_codegen::language::numeric_function(name, compiled.len())
                .ok_or_else(|| CompileError {
                    pos: here,
                    message: format!(
                        "unknown function `{name}` with {} argument(s); known: {}",
                        args.len(),
                        flexlink_codegen::language::numeric_function_names()
                    ),
                })?;
            match (function, compiled.as_slice()) {
                (flexlink_codegen::language::NumericFunction::Unary(f), [_]) => {
                    let a = compiled.remove(0);
                    Box::new(move |s| f(a(s)))
                }
                (flexlink_codegen::language::NumericFunction::Binary(f), [_, _]) => {
                    let b = compiled.remove(1);
                    let a = compiled.remove(0);
                    Box::new(move |s| f(a(s), b(s)))
                }
                _ => {
                    return Err(CompileError {
                        pos: here,
                        message: format!("`{name}` takes {} argument(s)", function.arity()),
                    })
                }
            }
        }
        AstKind::Vector(_) => {
            return Err(CompileError {
                pos: here,
                message: "a vector cannot be used as a number here".into(),
            })
        }
        #[allow(unreachable_patterns)]
        _ => {
            return Err(CompileError {
                pos: here,
                message: "this kind of expression cannot be evaluated numerically".into(),
            })
        }
    })
}

/// A compiled `stop_when` condition: holds when `sign * (lhs - rhs)` is positive (or
/// non-negative for `<=`, `>=`).
pub struct CompiledCondition {
    lhs: Compiled,
    rhs: Compiled,
    op: CmpOp,
}

impl CompiledCondition {
    /// Compiles both sides of a parsed condition.
    pub fn new(c: &Condition, slot: &dyn Fn(&str) -> Option<usize>) -> Result<Self, CompileError> {
        Ok(CompiledCondition {
            lhs: compile(&c.lhs, slot)?,
            rhs: compile(&c.rhs, slot)?,
            op: c.op,
        })
    }

    /// The condition as a root function: `lhs - rhs` for `>` and `>=`, `rhs - lhs` for `<`
    /// and `<=`, so that it holds where the value is positive (or zero, for `>=`, `<=`) and a
    /// crossing is a sign change.
    pub fn value(&self, s: &[f64]) -> f64 {
        let (a, b) = ((self.lhs)(s), (self.rhs)(s));
        match self.op {
            CmpOp::Gt | CmpOp::Ge => a - b,
            CmpOp::Lt | CmpOp::Le => b - a,
        }
    }

    /// Whether the condition holds at the slot values.
    pub fn holds(&self, s: &[f64]) -> bool {
        let (a, b) = ((self.lhs)(s), (self.rhs)(s));
        match self.op {
            CmpOp::Lt => a < b,
            CmpOp::Le => a <= b,
            CmpOp::Gt => a > b,
            CmpOp::Ge => a >= b,
        }
    }
}
