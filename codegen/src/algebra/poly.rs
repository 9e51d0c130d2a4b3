//! The canonical expression: a sparse Laurent polynomial with exact rational coefficients over
//! atoms (symbols, `sin(s)`, `cos(s)`).
//!
//! Canonical means equal expressions are structurally equal: terms are kept in a `BTreeMap`
//! keyed by sorted monomials, zero coefficients never stored, and `cos(s)^2` always rewritten as
//! `1 - sin(s)^2`, so `sin(t)^2 + cos(t)^2` is exactly `1`. Negative exponents exist only for
//! plain symbols (parameters such as `1/l`); that is all a Lagrangian of beams needs.

use std::collections::{BTreeMap, HashSet};
use std::fmt;
use std::sync::{Arc, Mutex, OnceLock};

pub use super::error::AlgebraError;
use super::limits::{power_terms_bound, MAX_TERMS};
use super::rational::Rational;

/// A shared, cheaply cloned name.
pub type Name = Arc<str>;

/// A set of names borrowed from an expression.
pub(crate) type NameSet<'a> =
    HashSet<&'a str, std::hash::BuildHasherDefault<super::fast_hash::FastHasher>>;

/// The one shared copy of `name`: atoms made from the same text share their name, so that
/// comparing monomials, which derivation and products do millions of times, finds equal names
/// by their address instead of comparing the text.
pub(crate) fn intern(name: &str) -> Name {
    static NAMES: OnceLock<Mutex<HashSet<Name>>> = OnceLock::new();
    let mut names = NAMES
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(shared) = names.get(name) {
        return shared.clone();
    }
    let shared: Name = name.into();
    names.insert(shared.clone());
    shared
}

/// A factor of a monomial.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Atom {
    /// A symbol: a parameter, coordinate, velocity, input or spatial variable.
    Symbol(Name),
    /// `sin(symbol)`.
    Sin(Name),
    /// `cos(symbol)`; never raised above the first power in canonical form.
    Cos(Name),
}

impl Atom {
    /// The symbol this atom depends on.
    pub fn name(&self) -> &Name {
        match self {
            Atom::Symbol(n) | Atom::Sin(n) | Atom::Cos(n) => n,
        }
    }

    fn rank(&self) -> u8 {
        match self {
            Atom::Symbol(_) => 0,
            Atom::Sin(_) => 1,
            Atom::Cos(_) => 2,
        }
    }

    /// True for `sin` and `cos` atoms.
    pub fn is_trig(&self) -> bool {
        !matches!(self, Atom::Symbol(_))
    }
}

impl Ord for Atom {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        let (a, b) = (self.name(), other.name());
        let names = if Arc::ptr_eq(a, b) {
            std::cmp::Ordering::Equal
        } else {
            // Most names that differ differ in their first byte (`q3`, `theta`, `x`).
            match (a.as_bytes().first(), b.as_bytes().first()) {
                (Some(x), Some(y)) if x != y => x.cmp(y),
                _ => a.cmp(b),
            }
        };
        names.then(self.rank().cmp(&other.rank()))
    }
}

impl PartialOrd for Atom {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Atom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Atom::Symbol(n) => write!(f, "{n}"),
            Atom::Sin(n) => write!(f, "sin({n})"),
            Atom::Cos(n) => write!(f, "cos({n})"),
        }
    }
}

/// A product of atoms raised to non-zero integer powers, sorted by atom.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug, Default)]
pub struct Monomial(Vec<(Atom, i32)>);

impl Monomial {
    /// The empty product, 1.
    pub fn one() -> Monomial {
        Monomial(Vec::new())
    }

    /// A single atom to a power (the power must not be zero).
    pub fn atom(atom: Atom, exponent: i32) -> Monomial {
        if exponent == 0 {
            Monomial::one()
        } else {
            Monomial(vec![(atom, exponent)])
        }
    }

    /// The factors in canonical order.
    pub fn factors(&self) -> &[(Atom, i32)] {
        &self.0
    }

    /// True for the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The exponent of `atom` (zero when absent).
    pub fn exponent(&self, atom: &Atom) -> i32 {
        self.0
            .binary_search_by(|(a, _)| a.cmp(atom))
            .map(|i| self.0[i].1)
            .unwrap_or(0)
    }

    /// The exponent of the plain symbol `name`.
    pub fn degree_in(&self, name: &str) -> i32 {
        self.0
            .iter()
            .find(|(a, _)| matches!(a, Atom::Symbol(n) if &**n == name))
            .map(|(_, e)| *e)
            .unwrap_or(0)
    }

    /// True when any factor depends on `name` (plainly or through sin/cos).
    pub fn mentions(&self, name: &str) -> bool {
        self.0.iter().any(|(a, _)| &**a.name() == name)
    }

    /// The product of two monomials (exponents added); may hold `cos` powers above one, which
    /// `Expr::add_term` reduces.
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let e = a[i].1 + b[j].1;
                    if e != 0 {
                        out.push((a[i].0.clone(), e));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Monomial(out)
    }

    /// This monomial with the factor of `atom` set to `exponent` (removed when zero).
    pub fn with_exponent(&self, atom: &Atom, exponent: i32) -> Monomial {
        let mut v = self.0.clone();
        match v.binary_search_by(|(a, _)| a.cmp(atom)) {
            Ok(i) if exponent == 0 => {
                v.remove(i);
            }
            Ok(i) => v[i].1 = exponent,
            Err(_) if exponent == 0 => {}
            Err(i) => v.insert(i, (atom.clone(), exponent)),
        }
        Monomial(v)
    }

    /// The total degree in the plain symbols accepted by `filter`.
    pub fn degree_where(&self, filter: impl Fn(&str) -> bool) -> i32 {
        self.0
            .iter()
            .filter(|(a, _)| matches!(a, Atom::Symbol(n) if filter(n)))
            .map(|(_, e)| *e)
            .sum()
    }
}

/// An exact expression in canonical form.
#[derive(Clone, PartialEq, Eq, Hash, Default, PartialOrd, Ord)]
pub struct Expr {
    pub(super) terms: BTreeMap<Monomial, Rational>,
}

impl Expr {
    /// 0.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// A rational constant.
    pub fn constant(value: Rational) -> Expr {
        let mut e = Expr::zero();
        e.add_term(Monomial::one(), value);
        e
    }

    /// An integer constant.
    pub fn int(value: i64) -> Expr {
        Expr::constant(Rational::integer(value))
    }

    /// A symbol.
    pub fn symbol(name: &str) -> Expr {
        Expr::monomial(Monomial::atom(Atom::Symbol(intern(name)), 1), Rational::ONE)
    }

    /// `sin(name)`.
    pub fn sin(name: &str) -> Expr {
        Expr::monomial(Monomial::atom(Atom::Sin(intern(name)), 1), Rational::ONE)
    }

    /// `cos(name)`.
    pub fn cos(name: &str) -> Expr {
        Expr::monomial(Monomial::atom(Atom::Cos(intern(name)), 1), Rational::ONE)
    }

    /// `coefficient * monomial`, normalised.
    pub fn monomial(monomial: Monomial, coefficient: Rational) -> Expr {
        let mut e = Expr::zero();
        e.add_term(monomial, coefficient);
        e
    }

    /// The terms in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True for exactly zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// True for an empty expression (zero).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value when the expression is a constant.
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.len() {
            0 => Some(Rational::ZERO),
            1 => self.terms.get(&Monomial::one()).cloned(),
            _ => None,
        }
    }

    /// The single term, when there is exactly one.
    pub fn as_monomial(&self) -> Option<(&Monomial, &Rational)> {
        if self.terms.len() == 1 {
            self.terms.iter().next()
        } else {
            None
        }
    }

    /// The name when the expression is exactly one symbol.
    pub fn as_symbol(&self) -> Option<&Name> {
        match self.as_monomial() {
            Some((m, c)) if c.is_one() => match m.factors() {
                [(Atom::Symbol(n), 1)] => Some(n),
                _ => None,
            },
            _ => None,
        }
    }

    /// Adds `coefficient * monomial`, rewriting `cos^k` with `k >= 2` through `1 - sin^2`.
    pub fn add_term(&mut self, monomial: Monomial, coefficient: Rational) {
        if coefficient.is_zero() {
            return;
        }
        if let Some((atom, e)) = monomial
            .factors()
            .iter()
            .find(|(a, e)| matches!(a, Atom::Cos(_)) && *e >= 2)
        {
            let lowered = monomial.with_exponent(atom, e - 2);
            let sin = Atom::Sin(atom.name().clone());
            let with_sin = lowered.mul(&Monomial::atom(sin, 2));
            self.add_term(lowered, coefficient.clone());
            self.add_term(with_sin, -coefficient);
            return;
        }
        use std::collections::btree_map::Entry;
        match self.terms.entry(monomial) {
            Entry::Vacant(v) => {
                v.insert(coefficient);
            }
            Entry::Occupied(mut o) => {
                let sum = o.get() + &coefficient;
                if sum.is_zero() {
                    o.remove();
                } else {
                    *o.get_mut() = sum;
                }
            }
        }
    }

    /// Every coefficient multiplied by `factor`.
    pub fn scale(&self, factor: &Rational) -> Expr {
        if factor.is_zero() {
            return Expr::zero();
        }
        Expr {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c * factor))
                .collect(),
        }
    }

    /// Multiplication by one term.
    pub fn mul_term(&self, monomial: &Monomial, coefficient: &Rational) -> Expr {
        let terms = self.terms.iter();
        Expr::from_terms(
            terms
                .map(|(m, c)| (m.mul(monomial), c * coefficient))
                .collect(),
        )
    }

    /// `self ^ exponent`; negative exponents only for a monomial free of sin/cos.
    pub fn pow(&self, exponent: i32) -> Result<Expr, AlgebraError> {
        if exponent < 0 {
            let inverse = self.reciprocal()?;
            return inverse.pow(-exponent);
        }
        let bound = power_terms_bound(self.len(), exponent as u32);
        if bound > MAX_TERMS as u128 {
            return Err(AlgebraError::TooLarge {
                what: format!(
                    "`^{exponent}` of a {}-term polynomial, up to {bound} distinct products of its terms",
                    self.len()
                ),
                limit: MAX_TERMS,
                unit: "terms",
            });
        }
        let mut result = Expr::int(1);
        let mut square = self.clone();
        let mut e = exponent as u32;
        while e > 0 {
            if e & 1 == 1 {
                result = result.checked_mul(&square)?;
            }
            e >>= 1;
            if e > 0 {
                square = square.checked_mul(&square)?;
            }
        }
        Ok(result)
    }

    /// `1 / self` for a non-zero monomial free of sin and cos.
    pub fn reciprocal(&self) -> Result<Expr, AlgebraError> {
        if self.is_zero() {
            return Err(AlgebraError::DivisionByZero);
        }
        let not_monomial = || AlgebraError::NonMonomialDivisor {
            divisor: self.to_string(),
        };
        let (m, c) = self.as_monomial().ok_or_else(not_monomial)?;
        if m.factors().iter().any(|(a, _)| a.is_trig()) {
            return Err(not_monomial());
        }
        let inverse = Monomial(m.factors().iter().map(|(a, e)| (a.clone(), -e)).collect());
        let c = c.recip().ok_or(AlgebraError::DivisionByZero)?;
        Ok(Expr::monomial(inverse, c))
    }

    /// `self / divisor` for a monomial divisor.
    pub fn div(&self, divisor: &Expr) -> Result<Expr, AlgebraError> {
        Ok(self * &divisor.reciprocal()?)
    }

    /// The names of every symbol the expression depends on, sorted.
    pub fn symbols(&self) -> std::collections::BTreeSet<Name> {
        self.terms
            .keys()
            .flat_map(|m| m.factors().iter().map(|(a, _)| a.name().clone()))
            .collect()
    }

    /// The names the expression depends on, unordered: for membership tests, which the
    /// derivation makes for every coordinate of every row.
    pub(crate) fn names(&self) -> NameSet<'_> {
        let mut names = NameSet::default();
        for m in self.terms.keys() {
            names.extend(m.factors().iter().map(|(a, _)| &**a.name()));
        }
        names
    }

    /// True when any term depends on `name`.
    pub fn depends_on(&self, name: &str) -> bool {
        self.terms.keys().any(|m| m.mentions(name))
    }

    /// The terms whose monomials satisfy `keep`.
    pub fn filter_terms(&self, keep: impl Fn(&Monomial) -> bool) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .filter(|(m, _)| keep(m))
                .map(|(m, c)| (m.clone(), c.clone()))
                .collect(),
        }
    }

    /// The coefficient of `name^power`: the terms with exactly that power, with it divided out.
    pub fn coefficient(&self, name: &str, power: i32) -> Expr {
        let atom = Atom::Symbol(intern(name));
        let mut out = Expr::zero();
        for (m, c) in &self.terms {
            if m.degree_in(name) == power {
                out.add_term(m.with_exponent(&atom, 0), c.clone());
            }
        }
        out
    }

    /// Drops every term of total degree above `order` in the symbols `small`.
    pub fn truncate(&self, small: &[&str], order: i32) -> Expr {
        self.filter_terms(|m| m.degree_where(|n| small.contains(&n)) <= order)
    }

    /// Numeric value, looking symbols up in `env`.
    pub fn eval(&self, env: &dyn Fn(&str) -> Option<f64>) -> Result<f64, AlgebraError> {
        let mut sum = 0.0;
        for (m, c) in &self.terms {
            let mut product = c.to_f64();
            for (atom, e) in m.factors() {
                let name = atom.name();
                let x = env(name).ok_or_else(|| AlgebraError::Unbound {
                    name: name.to_string(),
                })?;
                let base = match atom {
                    Atom::Symbol(_) => x,
                    Atom::Sin(_) => x.sin(),
                    Atom::Cos(_) => x.cos(),
                };
                if base == 0.0 && *e < 0 {
                    return Err(zero_denominator(name, m, c));
                }
                product *= base.powi(*e);
            }
            sum += product;
        }
        Ok(sum)
    }
}

impl Expr {
    /// Exact value at rational symbol values: only `sin` and `cos` are rounded (to the nearest
    /// `f64`, then taken exactly), so sums that cancel lose nothing.
    pub fn eval_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Result<Rational, AlgebraError> {
        let mut sum = Rational::ZERO;
        for (m, c) in &self.terms {
            let mut product = c.clone();
            for (atom, e) in m.factors() {
                let name = atom.name();
                let x = env(name).ok_or_else(|| AlgebraError::Unbound {
                    name: name.to_string(),
                })?;
                let base =
                    match atom {
                        Atom::Symbol(_) => x,
                        Atom::Sin(_) => Rational::from_f64(x.to_f64().sin())
                            .ok_or(AlgebraError::DivisionByZero)?,
                        Atom::Cos(_) => Rational::from_f64(x.to_f64().cos())
                            .ok_or(AlgebraError::DivisionByZero)?,
                    };
                let power = base.pow(*e).ok_or_else(|| zero_denominator(name, m, c))?;
                product = &product * &power;
            }
            sum = &sum + &product;
        }
        Ok(sum)
    }
}

/// The error of a zero symbol under a negative power, naming the symbol and the term.
fn zero_denominator(name: &str, m: &Monomial, c: &Rational) -> AlgebraError {
    AlgebraError::ZeroDenominator {
        name: name.to_string(),
        term: Expr::monomial(m.clone(), c.clone()).to_string(),
    }
}

impl From<Rational> for Expr {
    fn from(value: Rational) -> Self {
        Expr::constant(value)
    }
}

impl fmt::Display for Monomial {
    /// `x^2*sin(t)`; the empty monomial prints as `1`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return write!(f, "1");
        }
        for (i, (atom, e)) in self.0.iter().enumerate() {
            if i > 0 {
                write!(f, "*")?;
            }
            match e {
                1 => write!(f, "{atom}")?,
                _ => write!(f, "{atom}^{e}")?,
            }
        }
        Ok(())
    }
}

impl fmt::Display for Expr {
    /// A math-like form that `Expr::parse` reads back to the same expression.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        // Highest monomials first, constants last: `x^2 + 2*x + 1`.
        for (i, (m, c)) in self.terms.iter().rev().enumerate() {
            let magnitude = c.abs();
            match (i, c.is_negative()) {
                (0, true) => write!(f, "-")?,
                (0, false) => {}
                (_, true) => write!(f, " - ")?,
                (_, false) => write!(f, " + ")?,
            }
            match (m.is_one(), magnitude.is_one()) {
                (true, _) => write!(f, "{magnitude}")?,
                (false, true) => write!(f, "{m}")?,
                (false, false) => write!(f, "{magnitude}*{m}")?,
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Expr({self})")
    }
}
