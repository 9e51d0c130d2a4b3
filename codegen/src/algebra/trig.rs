//! `sin` and `cos` of integer combinations of symbols, such as `theta1 + theta2 + a4`,
//! `2*theta` or `-3*x + y`, expanded exactly into the canonical atoms `sin(s)` and `cos(s)` of
//! single symbols.
//!
//! The expansion keeps the canonical form, so identities hold structurally:
//! `sin(a + b) - (sin(a)*cos(b) + cos(a)*sin(b))` is the zero expression and `cos(2*t)` is the
//! same expression as `1 - 2*sin(t)^2`. Multiples of one symbol come from the Chebyshev
//! recursion `f((k + 1)x) = 2 cos(x) f(kx) - f((k - 1)x)`, sums from the angle-sum formulas.
//!
//! A constant term (a rational multiple of pi is not representable), a non-integer coefficient
//! and a non-linear term are refused, as are coefficients above [`MAX_ANGLE_COEFFICIENT`] and
//! arguments whose expansion could exceed [`MAX_ANGLE_EXPANSION_TERMS`] terms.

use super::error::AlgebraError;
pub use super::error::AngleError;
pub use super::limits::{MAX_ANGLE_COEFFICIENT, MAX_ANGLE_EXPANSION_TERMS};
use super::poly::{Atom, Expr, Monomial, Name};
use super::rational::Rational;

/// An angle `sum_i n_i*s_i`: distinct symbols with non-zero integer coefficients, in canonical
/// symbol order, within the limits of this module.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Angle {
    terms: Vec<(Name, i32)>,
}

impl Angle {
    /// Reads an angle from an expression, or says which part of it is not allowed.
    pub fn from_expr(argument: &Expr) -> Result<Angle, AngleError> {
        let mut terms = Vec::with_capacity(argument.len());
        let mut bound: u64 = 1;
        for (m, c) in argument.terms() {
            let name = match m.factors() {
                [] => {
                    return Err(AngleError::ConstantTerm {
                        constant: c.to_string(),
                    })
                }
                [(Atom::Symbol(name), 1)] => name,
                _ => {
                    return Err(AngleError::NonLinearTerm {
                        term: Expr::monomial(m.clone(), c.clone()).to_string(),
                    })
                }
            };
            if !c.is_integer() {
                return Err(AngleError::NonIntegerCoefficient {
                    symbol: name.to_string(),
                    coefficient: c.to_string(),
                });
            }
            let n = c
                .to_i64()
                .and_then(|n| i32::try_from(n).ok())
                .filter(|n| n.unsigned_abs() <= MAX_ANGLE_COEFFICIENT)
                .ok_or_else(|| AngleError::CoefficientTooLarge {
                    symbol: name.to_string(),
                    coefficient: c.to_string(),
                })?;
            bound = bound.saturating_mul(u64::from(n.unsigned_abs()) + 1);
            terms.push((name.clone(), n));
        }
        if bound > MAX_ANGLE_EXPANSION_TERMS {
            return Err(AngleError::ExpansionTooLarge { bound });
        }
        Ok(Angle { terms })
    }

    /// The symbols and their coefficients, in canonical symbol order.
    pub fn terms(&self) -> &[(Name, i32)] {
        &self.terms
    }

    /// The angle as an expression.
    pub fn to_expr(&self) -> Expr {
        self.terms
            .iter()
            .map(|(name, n)| Expr::symbol(name).scale(&Rational::integer(i64::from(*n))))
            .sum()
    }

    /// `(sin, cos)` of the angle, expanded by the angle-sum formulas over its terms.
    pub fn sin_cos(&self) -> (Expr, Expr) {
        let (mut sin, mut cos) = (Expr::zero(), Expr::int(1));
        for (name, n) in &self.terms {
            let (s, c) = sin_cos_multiple(name, *n);
            // sin(A + B) = sin A cos B + cos A sin B, cos(A + B) = cos A cos B - sin A sin B
            let next_sin = &(&sin * &c) + &(&cos * &s);
            cos = &(&cos * &c) - &(&sin * &s);
            sin = next_sin;
        }
        (sin, cos)
    }
}

/// `(sin(n*s), cos(n*s))` in canonical form, for any `n` (callers keep `|n|` small: the
/// expansion has `|n| + 1` terms in all and coefficients growing like `2^|n|`).
///
/// Built by the Chebyshev recursion `f((k + 1)s) = 2 cos(s) f(ks) - f((k - 1)s)`, which holds
/// for `f = sin` and `f = cos` alike; negative `n` uses oddness of `sin` and evenness of `cos`.
pub fn sin_cos_multiple(symbol: &str, n: i32) -> (Expr, Expr) {
    let cos_s = Monomial::atom(Atom::Cos(super::poly::intern(symbol)), 1);
    let two = Rational::integer(2);
    let (mut sin_prev, mut cos_prev) = (Expr::zero(), Expr::int(1));
    let (mut sin, mut cos) = (Expr::sin(symbol), Expr::cos(symbol));
    if n == 0 {
        return (sin_prev, cos_prev);
    }
    for _ in 1..n.unsigned_abs() {
        let sin_next = &sin.mul_term(&cos_s, &two) - &sin_prev;
        let cos_next = &cos.mul_term(&cos_s, &two) - &cos_prev;
        sin_prev = std::mem::replace(&mut sin, sin_next);
        cos_prev = std::mem::replace(&mut cos, cos_next);
    }
    if n < 0 {
        sin = -sin;
    }
    (sin, cos)
}

impl Expr {
    /// `sin(argument)` expanded exactly, for an integer combination of symbols such as
    /// `theta1 + theta2` or `2*theta - x` (zero gives 0).
    ///
    /// The error names the argument and the part of it that is not allowed: a constant term, a
    /// non-integer coefficient, a non-linear term, or one beyond the limits
    /// [`MAX_ANGLE_COEFFICIENT`] and [`MAX_ANGLE_EXPANSION_TERMS`].
    pub fn sin_of(argument: &Expr) -> Result<Expr, AlgebraError> {
        Ok(Expr::sin_cos_of_named("sin", argument)?.0)
    }

    /// `cos(argument)` expanded exactly; the argument as in [`Expr::sin_of`] (zero gives 1).
    pub fn cos_of(argument: &Expr) -> Result<Expr, AlgebraError> {
        Ok(Expr::sin_cos_of_named("cos", argument)?.1)
    }

    /// `(sin(argument), cos(argument))` in one expansion, as a rotation needs; the argument as
    /// in [`Expr::sin_of`].
    pub fn sin_cos_of(argument: &Expr) -> Result<(Expr, Expr), AlgebraError> {
        Expr::sin_cos_of_named("rot", argument)
    }

    fn sin_cos_of_named(function: &str, argument: &Expr) -> Result<(Expr, Expr), AlgebraError> {
        let angle = Angle::from_expr(argument).map_err(|reason| AlgebraError::TrigCombination {
            function: function.to_string(),
            argument: argument.to_string(),
            reason,
        })?;
        Ok(angle.sin_cos())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(text: &str) -> Expr {
        Expr::parse(text).unwrap()
    }

    #[test]
    fn sums_and_multiples_expand_to_canonical_atoms() {
        let sin_ab = Expr::sin_of(&e("a + b")).unwrap();
        assert!((&sin_ab - &e("sin(a)*cos(b) + cos(a)*sin(b)")).is_zero());
        assert_eq!(
            Expr::cos_of(&e("a - b")).unwrap(),
            e("cos(a)*cos(b) + sin(a)*sin(b)")
        );
        assert_eq!(Expr::cos_of(&e("2*t")).unwrap(), e("1 - 2*sin(t)^2"));
        assert_eq!(Expr::sin_of(&e("2*t")).unwrap(), e("2*sin(t)*cos(t)"));
        assert_eq!(Expr::sin_of(&e("3*t")).unwrap(), e("3*sin(t) - 4*sin(t)^3"));
        assert_eq!(Expr::sin_of(&e("-t")).unwrap(), e("-sin(t)"));
        assert_eq!(Expr::cos_of(&e("-t")).unwrap(), e("cos(t)"));
        assert_eq!(Expr::sin_of(&e("t")).unwrap(), Expr::sin("t"));
        assert_eq!(Expr::sin_of(&Expr::zero()).unwrap(), Expr::zero());
        assert_eq!(Expr::cos_of(&Expr::zero()).unwrap(), Expr::int(1));
    }

    #[test]
    fn refused_arguments_name_the_offending_part() {
        let err = |f: fn(&Expr) -> Result<Expr, AlgebraError>, text: &str| {
            f(&e(text)).unwrap_err().to_string()
        };
        let message = err(Expr::sin_of, "theta + 1/2");
        assert!(
            message.starts_with("`sin(theta + 1/2)`: constant term `1/2`"),
            "{message}"
        );
        let message = err(Expr::cos_of, "theta/2");
        assert!(
            message.starts_with("`cos(1/2*theta)`: coefficient `1/2` of `theta`"),
            "{message}"
        );
        let message = err(Expr::sin_of, "l*x + y");
        assert!(message.contains("term `l*x`"), "{message}");
        assert!(err(Expr::sin_of, "x^2").contains("term `x^2`"));
        assert!(err(Expr::sin_of, "sin(x)").contains("term `sin(x)`"));
        let message = err(Expr::sin_of, "65*x");
        assert!(
            message.contains("coefficient `65` of `x` exceeds 64"),
            "{message}"
        );
        assert!(Expr::sin_of(&e("64*x")).is_ok());
        assert!(Expr::sin_of(&e("-64*x")).is_ok());
        let many = "a+b+c+d+e+f+g+h+i+j+k+l+m+n+o";
        let message = err(Expr::sin_of, many);
        assert!(message.contains("32768 terms"), "{message}");
        assert!(Expr::sin_of(&e("a+b+c+d+e+f+g+h+i+j+k+l+m+n")).is_ok());
        let huge = Expr::symbol("x").scale(&Rational::integer(i64::MAX).pow(2).unwrap());
        assert!(matches!(
            Expr::sin_of(&huge),
            Err(AlgebraError::TrigCombination {
                reason: AngleError::CoefficientTooLarge { .. },
                ..
            })
        ));
    }

    #[test]
    fn angle_round_trips() {
        let angle = Angle::from_expr(&e("-3*x + y")).unwrap();
        assert_eq!(angle.terms(), &[("x".into(), -3), ("y".into(), 1)]);
        assert_eq!(angle.to_expr(), e("y - 3*x"));
    }
}
