//! The numeric functions of the expression language, one table for every numeric evaluator:
//! [`crate::language::Ast::eval_f64`] here, and the compiled input laws and events of the runtime.

/// A numeric function, by the number of arguments it takes.
#[derive(Clone, Copy, Debug)]
pub enum NumericFunction {
    /// A function of one argument, e.g. `sin`.
    Unary(fn(f64) -> f64),
    /// A function of two arguments, e.g. `min`.
    Binary(fn(f64, f64) -> f64),
}

impl NumericFunction {
    /// How many arguments it takes.
    pub fn arity(&self) -> usize {
        match self {
            NumericFunction::Unary(_) => 1,
            NumericFunction::Binary(_) => 2,
        }
    }

    /// The value at `args`; `None` when their number is not the arity.
    pub fn apply(&self, args: &[f64]) -> Option<f64> {
        match (self, args) {
            (NumericFunction::Unary(f), [x]) => Some(f(*x)),
            (NumericFunction::Binary(f), [a, b]) => Some(f(*a, *b)),
            _ => None,
        }
    }
}

/// `sign(x)`: -1, 0 or 1 (0 at both zeros, unlike `f64::signum`).
fn sign(x: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x.signum()
    }
}

/// Every numeric function with its name, in the order messages list them.
pub const NUMERIC_FUNCTIONS: [(&str, NumericFunction); 10] = [
    ("sin", NumericFunction::Unary(f64::sin)),
    ("cos", NumericFunction::Unary(f64::cos)),
    ("tan", NumericFunction::Unary(f64::tan)),
    ("sqrt", NumericFunction::Unary(f64::sqrt)),
    ("exp", NumericFunction::Unary(f64::exp)),
    ("ln", NumericFunction::Unary(f64::ln)),
    ("abs", NumericFunction::Unary(f64::abs)),
    ("min", NumericFunction::Binary(f64::min)),
    ("max", NumericFunction::Binary(f64::max)),
    ("sign", NumericFunction::Unary(sign)),
];

/// The function `name` of `arity` arguments, if the language has it.
pub fn numeric_function(name: &str, arity: usize) -> Option<NumericFunction> {
    NUMERIC_FUNCTIONS
        .iter()
        .find(|(n, f)| *n == name && f.arity() == arity)
        .map(|(_, f)| *f)
}

/// The names of [`NUMERIC_FUNCTIONS`] as a message lists them: `sin, cos, ..., sign`.
pub fn numeric_function_names() -> String {
    let names: Vec<&str> = NUMERIC_FUNCTIONS.iter().map(|(n, _)| *n).collect();
    names.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::ast::EvalError;
    use crate::lang::ast::Pos;

    #[test]
    fn the_table_is_what_the_error_message_lists() {
        let err = EvalError::UnknownFunction {
            name: "f".into(),
            arity: 1,
            pos: Pos::default(),
        };
        let known = numeric_function_names();
        assert!(
            err.to_string().ends_with(&format!("known: {known}")),
            "{err}"
        );
    }

    #[test]
    fn lookup_checks_the_arity() {
        assert_eq!(
            numeric_function("min", 2).and_then(|f| f.apply(&[1.0, 2.0])),
            Some(1.0)
        );
        assert!(numeric_function("min", 1).is_none());
        assert_eq!(
            numeric_function("sign", 1).and_then(|f| f.apply(&[-0.0])),
            Some(0.0)
        );
    }
}
