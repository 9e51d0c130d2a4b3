//! The one error type of exact algebra: every operation that can fail names the offending term.

use std::fmt;

use super::limits::{MAX_ANGLE_COEFFICIENT, MAX_ANGLE_EXPANSION_TERMS};

/// What went wrong in an algebraic operation; the message names the offending term.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AlgebraError {
    /// Division by a sum: the canonical form holds polynomials, not rational functions.
    #[error(
        "cannot divide by `{divisor}`: only monomials in symbols (such as `2*l^2`) can be divisors"
    )]
    NonMonomialDivisor {
        /// The divisor, printed.
        divisor: String,
    },
    /// Division by zero, or a negative power of zero.
    #[error("division by zero")]
    DivisionByZero,
    /// A power whose exponent is not a (small) integer constant.
    #[error("exponent `{exponent}` must be an integer constant")]
    NonIntegerExponent {
        /// The exponent, printed.
        exponent: String,
    },
    /// `sin`/`cos` (or `rot`) of a combination that is not a bounded integer combination of
    /// symbols: usually a constant offset, a fractional or symbolic coefficient, or a unit
    /// mistake giving a huge multiple.
    #[error("`{function}({argument})`: {reason}")]
    TrigCombination {
        /// `sin`, `cos` or `rot`.
        function: String,
        /// The argument, printed.
        argument: String,
        /// The part of the argument that is not allowed.
        reason: AngleError,
    },
    /// An integrand that is not polynomial in the integration variable.
    #[error("term `{term}` is not polynomial in `{variable}`, so it cannot be integrated exactly")]
    NonPolynomialIntegrand {
        /// The variable of integration.
        variable: String,
        /// The offending term, printed.
        term: String,
    },
    /// Substituting an expression for a symbol that appears inside sin or cos.
    #[error("cannot substitute `{replacement}` for `{symbol}` inside sin/cos (only a single symbol or 0)")]
    SubstitutionIntoTrig {
        /// The symbol replaced.
        symbol: String,
        /// The replacement, printed.
        replacement: String,
    },
    /// A coordinate that selects a mesh element lies outside the mesh: usually a particle that
    /// has left the beam.
    #[error("coordinate `{coordinate}` = {value} lies outside the mesh [{lower}, {upper}] (has the particle left the beam?)")]
    OutsideMesh {
        /// The selecting coordinate.
        coordinate: String,
        /// Its value.
        value: f64,
        /// The first mesh node.
        lower: f64,
        /// The last mesh node.
        upper: f64,
    },
    /// A product or a power whose result would exceed [`super::limits::MAX_TERMS`] or [`super::limits::MAX_PRODUCTS`]:
    /// usually a wrong exponent or a field multiplied into itself by mistake.
    #[error("expression too large: {what}, above the limit of {limit} {unit}")]
    TooLarge {
        /// What exceeded the limit, e.g. `a product of a 4225-term and a 1296-term polynomial`.
        what: String,
        /// The limit.
        limit: usize,
        /// `terms` or `term products`.
        unit: &'static str,
    },
    /// A negative power of a symbol whose value is zero: `l = 0` in `x/l`.
    #[error("`{name}` = 0 makes a denominator zero (in the term `{term}`)")]
    ZeroDenominator {
        /// The symbol in the denominator.
        name: String,
        /// The term, printed.
        term: String,
    },
    /// An exponent beyond the bound that keeps powers cheap.
    #[error("exponent `{exponent}` is too large: exponents are integers from -{limit} to {limit}")]
    ExponentTooLarge {
        /// The exponent, printed.
        exponent: String,
        /// The largest magnitude allowed.
        limit: u32,
    },
    /// A symbol with no value at evaluation time.
    #[error("no value for symbol `{name}`")]
    Unbound {
        /// The symbol.
        name: String,
    },
}

/// Why an argument of `sin` or `cos` cannot be expanded exactly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AngleError {
    /// A non-zero constant term, as in `theta + 1/2`: `sin(1/2)` is not exact in the algebra.
    ConstantTerm {
        /// The constant, printed.
        constant: String,
    },
    /// A fractional coefficient, as in `theta/2`: half angles are not polynomial in
    /// `sin(theta)`, `cos(theta)`.
    NonIntegerCoefficient {
        /// The symbol.
        symbol: String,
        /// Its coefficient, printed.
        coefficient: String,
    },
    /// A term other than an integer times one symbol, such as `x^2`, `l*x` or `sin(t)`:
    /// usually a parameter multiplying a coordinate.
    NonLinearTerm {
        /// The term, printed.
        term: String,
    },
    /// A coefficient beyond [`MAX_ANGLE_COEFFICIENT`], usually a unit mistake.
    CoefficientTooLarge {
        /// The symbol.
        symbol: String,
        /// Its coefficient.
        coefficient: String,
    },
    /// An argument whose expansion could exceed [`MAX_ANGLE_EXPANSION_TERMS`] terms: many
    /// symbols, or several large multiples.
    ExpansionTooLarge {
        /// The bound `prod_i (|n_i| + 1)` on the number of terms (saturating).
        bound: u64,
    },
}

impl fmt::Display for AngleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const RULE: &str =
            "sin and cos take an integer combination of symbols, such as `theta1 + theta2` or `2*theta`";
        match self {
            AngleError::ConstantTerm { constant } => {
                write!(f, "constant term `{constant}` is not allowed; {RULE}")
            }
            AngleError::NonIntegerCoefficient {
                symbol,
                coefficient,
            } => write!(
                f,
                "coefficient `{coefficient}` of `{symbol}` is not an integer; {RULE}"
            ),
            AngleError::NonLinearTerm { term } => write!(
                f,
                "term `{term}` is not an integer multiple of one symbol; {RULE}"
            ),
            AngleError::CoefficientTooLarge {
                symbol,
                coefficient,
            } => write!(
                f,
                "coefficient `{coefficient}` of `{symbol}` exceeds {MAX_ANGLE_COEFFICIENT} in absolute value"
            ),
            AngleError::ExpansionTooLarge { bound } => write!(
                f,
                "the expansion could have {bound} terms, more than the limit of {MAX_ANGLE_EXPANSION_TERMS}"
            ),
        }
    }
}

impl std::error::Error for AngleError {}
