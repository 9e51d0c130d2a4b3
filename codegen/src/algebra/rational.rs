//! Exact rational numbers that never overflow: machine-word fractions that promote to big ones.
//!
//! Almost every coefficient in a beam model is a small fraction such as `13/35`, so the fast path
//! is a reduced `i64 / i64`; products and sums are formed in `i128` and fall back to arbitrary
//! precision only when the reduced result does not fit.

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive};

/// An exact rational number in lowest terms with a positive denominator.
#[derive(Clone, PartialEq, Eq, Hash)]
pub enum Rational {
    /// Numerator and denominator that fit in an `i64`, in lowest terms, denominator > 0.
    Small(i64, i64),
    /// Anything larger; never holds a value that would fit `Small`.
    Big(Box<BigRational>),
}

impl Rational {
    /// Zero.
    pub const ZERO: Rational = Rational::Small(0, 1);
    /// One.
    pub const ONE: Rational = Rational::Small(1, 1);

    /// The integer `n`.
    pub fn integer(n: i64) -> Rational {
        Rational::Small(n, 1)
    }

    /// `numer / denom`, or `None` when `denom` is zero.
    pub fn new(numer: i64, denom: i64) -> Option<Rational> {
        if denom == 0 {
            return None;
        }
        Some(Self::from_i128(numer as i128, denom as i128))
    }

    /// The exact value of a finite decimal literal such as `0.6`, `12`, `2.5e-3`.
    pub fn from_decimal(text: &str) -> Option<Rational> {
        let text = text.replace('_', "");
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(i) => (&text[..i], text[i + 1..].parse::<i64>().ok()?),
            None => (&text[..], 0),
        };
        let (int_part, frac_part) = match mantissa.find('.') {
            Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
            None => (mantissa, ""),
        };
        if int_part.is_empty() && frac_part.is_empty() {
            return None;
        }
        let digits = format!("{int_part}{frac_part}");
        if !digits.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let numer: BigInt = digits.parse().ok()?;
        let scale = exponent.checked_sub(frac_part.len() as i64)?;
        if scale.unsigned_abs() > 4000 {
            return None;
        }
        let ten = BigInt::from(10);
        let value = if scale >= 0 {
            BigRational::from_integer(numer * num_traits::pow(ten, scale as usize))
        } else {
            BigRational::new(numer, num_traits::pow(ten, (-scale) as usize))
        };
        Some(Self::from_big(value))
    }

    fn from_i128(numer: i128, denom: i128) -> Rational {
        let (mut n, mut d) = (numer, denom);
        if d < 0 {
            // i128::MIN cannot arise: both operands come from products of two i64 values.
            n = -n;
            d = -d;
        }
        let g = n.gcd(&d);
        if g > 1 {
            n /= g;
            d /= g;
        }
        match (i64::try_from(n), i64::try_from(d)) {
            (Ok(n), Ok(d)) => Rational::Small(n, d),
            _ => Rational::Big(Box::new(BigRational::new(n.into(), d.into()))),
        }
    }

    /// The exact value of a finite `f64` (every finite double is a dyadic rational); `None` for
    /// NaN and infinities.
    pub fn from_f64(x: f64) -> Option<Rational> {
        BigRational::from_float(x).map(Self::from_big)
    }

    fn from_big(value: BigRational) -> Rational {
        match (value.numer().to_i64(), value.denom().to_i64()) {
            (Some(n), Some(d)) => Rational::Small(n, d),
            _ => Rational::Big(Box::new(value)),
        }
    }

    fn to_big(&self) -> BigRational {
        match self {
            Rational::Small(n, d) => BigRational::new_raw(BigInt::from(*n), BigInt::from(*d)),
            Rational::Big(b) => (**b).clone(),
        }
    }

    /// True for exactly zero.
    pub fn is_zero(&self) -> bool {
        matches!(self, Rational::Small(0, _))
    }

    /// True for exactly one.
    pub fn is_one(&self) -> bool {
        matches!(self, Rational::Small(1, 1))
    }

    /// True for a negative value.
    pub fn is_negative(&self) -> bool {
        match self {
            Rational::Small(n, _) => *n < 0,
            Rational::Big(b) => b.is_negative(),
        }
    }

    /// True when the denominator is one.
    pub fn is_integer(&self) -> bool {
        match self {
            Rational::Small(_, d) => *d == 1,
            Rational::Big(b) => b.is_integer(),
        }
    }

    /// The value as an `i64` when it is an integer that fits.
    pub fn to_i64(&self) -> Option<i64> {
        match self {
            Rational::Small(n, 1) => Some(*n),
            _ => None,
        }
    }

    /// The nearest `f64` (correctly rounded for values whose parts fit 53 bits).
    pub fn to_f64(&self) -> f64 {
        match self {
            Rational::Small(n, d) if n.unsigned_abs() < (1 << 53) && *d < (1 << 53) => {
                *n as f64 / *d as f64
            }
            _ => self.to_big().to_f64().unwrap_or(f64::NAN),
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Rational {
        if self.is_negative() {
            -self
        } else {
            self.clone()
        }
    }

    /// `1 / self`, or `None` for zero.
    pub fn recip(&self) -> Option<Rational> {
        match self {
            Rational::Small(0, _) => None,
            Rational::Small(n, d) => Some(Self::from_i128(*d as i128, *n as i128)),
            Rational::Big(b) => Some(Self::from_big(b.recip())),
        }
    }

    /// `self / rhs`, or `None` when `rhs` is zero.
    pub fn checked_div(&self, rhs: &Rational) -> Option<Rational> {
        rhs.recip().map(|r| self * &r)
    }

    /// `self ^ exp`; `None` for a negative power of zero.
    pub fn pow(&self, exp: i32) -> Option<Rational> {
        let base = if exp < 0 { self.recip()? } else { self.clone() };
        let mut result = Rational::ONE;
        let mut square = base;
        let mut e = exp.unsigned_abs();
        while e > 0 {
            if e & 1 == 1 {
                result = &result * &square;
            }
            e >>= 1;
            if e > 0 {
                square = &square * &square;
            }
        }
        Some(result)
    }
}

impl Default for Rational {
    fn default() -> Self {
        Rational::ZERO
    }
}

impl From<i64> for Rational {
    fn from(n: i64) -> Self {
        Rational::integer(n)
    }
}

impl std::ops::Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        match self {
            Rational::Small(n, d) => match n.checked_neg() {
                Some(n) => Rational::Small(n, *d),
                None => Rational::from_i128(-(*n as i128), *d as i128),
            },
            Rational::Big(b) => Rational::from_big(-(**b).clone()),
        }
    }
}

impl std::ops::Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        -&self
    }
}

impl std::ops::Add for &Rational {
    type Output = Rational;
    fn add(self, rhs: &Rational) -> Rational {
        match (self, rhs) {
            (Rational::Small(a, 1), Rational::Small(c, 1)) if a.checked_add(*c).is_some() => {
                Rational::Small(a + c, 1)
            }
            (Rational::Small(a, b), Rational::Small(c, d)) => {
                let (a, b, c, d) = (*a as i128, *b as i128, *c as i128, *d as i128);
                if b == d {
                    Rational::from_i128(a + c, b)
                } else {
                    Rational::from_i128(a * d + c * b, b * d)
                }
            }
            _ => Rational::from_big(self.to_big() + rhs.to_big()),
        }
    }
}

impl std::ops::Sub for &Rational {
    type Output = Rational;
    fn sub(self, rhs: &Rational) -> Rational {
        self + &(-rhs)
    }
}

impl std::ops::Mul for &Rational {
    type Output = Rational;
    fn mul(self, rhs: &Rational) -> Rational {
        match (self, rhs) {
            (Rational::Small(a, b), Rational::Small(c, d)) => small_product(*a, *b, *c, *d),
            _ => Rational::from_big(self.to_big() * rhs.to_big()),
        }
    }
}

/// `(a / b) (c / d)` of two reduced fractions, cross-reduced in `i64` first: the common case of
/// small coefficients needs neither `i128` arithmetic nor a reduction of the product.
fn small_product(a: i64, b: i64, c: i64, d: i64) -> Rational {
    if a == 0 || c == 0 {
        return Rational::ZERO;
    }
    // Denominators are positive, so each gcd is at most a denominator and fits.
    let (g1, g2) = (a.gcd(&d), c.gcd(&b));
    let (n1, d2, n2, d1) = (a / g1, d / g1, c / g2, b / g2);
    match (n1.checked_mul(n2), d1.checked_mul(d2)) {
        (Some(n), Some(d)) => Rational::Small(n, d),
        _ => Rational::from_i128(a as i128 * c as i128, b as i128 * d as i128),
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (Rational::Small(a, b), Rational::Small(c, d)) => {
                (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128))
            }
            _ => self.to_big().cmp(&other.to_big()),
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rational::Small(n, 1) => write!(f, "{n}"),
            Rational::Small(n, d) => write!(f, "{n}/{d}"),
            Rational::Big(b) if b.denom().is_one() => write!(f, "{}", b.numer()),
            Rational::Big(b) => write!(f, "{}/{}", b.numer(), b.denom()),
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn arithmetic_reduces() {
        assert_eq!(&q(1, 2) + &q(1, 3), q(5, 6));
        assert_eq!(&q(2, 4) * &q(2, 1), Rational::ONE);
        assert_eq!(&q(1, 6) - &q(1, 6), Rational::ZERO);
        assert_eq!(q(3, -6), q(-1, 2));
    }

    #[test]
    fn overflow_promotes_and_demotes() {
        let big = Rational::integer(i64::MAX);
        let square = &big * &big;
        assert!(matches!(square, Rational::Big(_)));
        assert_eq!(square.checked_div(&big).unwrap(), big);
        let sum = &big + &big;
        assert_eq!(&sum - &big, big);
        assert_eq!(
            Rational::integer(i64::MIN).abs(),
            &Rational::integer(i64::MAX) + &Rational::ONE
        );
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(Rational::from_decimal("0.6").unwrap(), q(3, 5));
        assert_eq!(Rational::from_decimal("2.5e-3").unwrap(), q(1, 400));
        assert_eq!(Rational::from_decimal("12").unwrap(), Rational::integer(12));
        assert!(Rational::from_decimal("1e99999").is_none());
    }

    #[test]
    fn powers() {
        assert_eq!(q(2, 3).pow(3).unwrap(), q(8, 27));
        assert_eq!(q(2, 3).pow(-2).unwrap(), q(9, 4));
        assert!(Rational::ZERO.pow(-1).is_none());
    }
}
