//! Exact calculus on canonical expressions: partial and total time derivatives, definite
//! integrals over a spatial variable, substitution.

use std::collections::{BTreeMap, HashMap};

use super::fast_hash::FastMap;

use super::limits::{add_work, MAX_TERMS};
use super::poly::{intern, AlgebraError, Atom, Expr, Monomial, Name};
use super::rational::Rational;

/// A time-dependent coordinate with the symbols that stand for its first two derivatives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TimeCoordinate {
    /// The coordinate, e.g. `theta`.
    pub position: Name,
    /// Its velocity symbol, e.g. `theta_dot`.
    pub velocity: Name,
    /// Its acceleration symbol, e.g. `theta_ddot`.
    pub acceleration: Name,
}

impl TimeCoordinate {
    /// The coordinate `name` with velocity `name_dot` and acceleration `name_ddot`.
    pub fn named(name: &str) -> TimeCoordinate {
        TimeCoordinate {
            position: intern(name),
            velocity: intern(&format!("{name}_dot")),
            acceleration: intern(&format!("{name}_ddot")),
        }
    }
}

/// Each coordinate's position and velocity symbol with the factors their time derivatives
/// are multiplied by (`q'` and `q''`), for [`Expr::time_derivative_by`].
pub(crate) struct Rates<'a> {
    by: FastMap<&'a str, Vec<Monomial>>,
}

impl<'a> Rates<'a> {
    /// The table of `coordinates`.
    pub(crate) fn new(coordinates: &'a [TimeCoordinate]) -> Rates<'a> {
        let mut by: FastMap<&str, Vec<Monomial>> = FastMap::default();
        for c in coordinates {
            let rate = |n: &Name| Monomial::atom(Atom::Symbol(n.clone()), 1);
            by.entry(&*c.position).or_default().push(rate(&c.velocity));
            by.entry(&*c.velocity)
                .or_default()
                .push(rate(&c.acceleration));
        }
        Rates { by }
    }
}

impl Expr {
    /// The partial derivative with respect to the symbol `name`.
    pub fn diff(&self, name: &str) -> Expr {
        let mut out = Vec::new();
        for (m, c) in self.terms() {
            for (atom, e) in m.factors() {
                if &**atom.name() == name {
                    out.push(factor_derivative(m, atom, *e, c));
                }
            }
        }
        Expr::from_terms(out)
    }

    /// The partial derivatives by each of `names`, equal to `names.iter().map(|n| self.diff(n))`
    /// but in one pass over the terms: a mesh's energy has terms in hundreds of coordinates, and
    /// a pass per coordinate made the derivation quadratic in the mesh size.
    pub(crate) fn gradient(&self, names: &[&str]) -> Vec<Expr> {
        let index = first_index(names);
        let mut terms = vec![Vec::new(); names.len()];
        for (m, c) in self.terms() {
            for (atom, e) in m.factors() {
                if let Some(&k) = index.get(&**atom.name()) {
                    terms[k].push(factor_derivative(m, atom, *e, c));
                }
            }
        }
        let mut out: Vec<Expr> = terms.into_iter().map(Expr::from_terms).collect();
        for (k, name) in names.iter().enumerate() {
            if index[name] != k {
                out[k] = out[index[name]].clone();
            }
        }
        out
    }

    /// The total time derivative by the chain rule, `sum_i dE/dq_i q_i' + dE/dq_i' q_i''`, for
    /// the given coordinates; every other symbol is constant in time. One pass over the terms,
    /// whatever the number of coordinates.
    pub fn time_derivative(&self, coordinates: &[TimeCoordinate]) -> Expr {
        self.time_derivative_by(&Rates::new(coordinates))
    }

    /// [`Expr::time_derivative`] with the table of rates made once: a mesh's field has a
    /// piece per element, and a table per piece made `dt` quadratic in the mesh size.
    pub(crate) fn time_derivative_by(&self, rates: &Rates<'_>) -> Expr {
        let mut out = Vec::new();
        for (m, c) in self.terms() {
            for (atom, e) in m.factors() {
                let Some(by) = rates.by.get(&**atom.name()) else {
                    continue;
                };
                let (rest, coefficient) = factor_derivative(m, atom, *e, c);
                for by in by {
                    out.push((rest.mul(by), coefficient.clone()));
                }
            }
        }
        Expr::from_terms(out)
    }

    /// The exact definite integral over `variable` from `lower` to `upper`.
    ///
    /// Every term must be a polynomial in `variable` (non-negative powers, not inside sin/cos);
    /// otherwise the error names the term.
    pub fn integrate(
        &self,
        variable: &str,
        lower: &Expr,
        upper: &Expr,
    ) -> Result<Expr, AlgebraError> {
        let atom = Atom::Symbol(intern(variable));
        // Group by power of the variable so each antiderivative bound is computed once.
        let mut by_power: BTreeMap<i32, Expr> = BTreeMap::new();
        for (m, c) in self.terms() {
            let non_polynomial = m
                .factors()
                .iter()
                .any(|(a, e)| (a.is_trig() && &**a.name() == variable) || (*a == atom && *e < 0));
            if non_polynomial {
                return Err(AlgebraError::NonPolynomialIntegrand {
                    variable: variable.to_string(),
                    term: Expr::monomial(m.clone(), c.clone()).to_string(),
                });
            }
            let n = m.exponent(&atom);
            by_power
                .entry(n)
                .or_default()
                .add_term(m.with_exponent(&atom, 0), c.clone());
        }
        let mut out = Expr::zero();
        let (mut upper_pow, mut lower_pow) = (Expr::int(1), Expr::int(1));
        let mut power = 0;
        for (n, coefficient) in by_power {
            while power < n + 1 {
                upper_pow = upper_pow.checked_mul(upper)?;
                lower_pow = lower_pow.checked_mul(lower)?;
                power += 1;
            }
            let scale = Rational::new(1, n as i64 + 1).ok_or(AlgebraError::DivisionByZero)?;
            let bounds = (&upper_pow - &lower_pow).scale(&scale);
            out += &coefficient.checked_mul(&bounds)?;
        }
        out.checked_size()
    }

    /// Replaces the symbol `name` by `replacement` everywhere.
    ///
    /// Inside sin/cos only a single symbol (a rename) or zero can be substituted; a negative
    /// power of `name` needs a monomial replacement.
    pub fn subs(&self, name: &str, replacement: &Expr) -> Result<Expr, AlgebraError> {
        if !self.depends_on(name) {
            return Ok(self.clone());
        }
        if let Some((m, c)) = replacement.as_monomial() {
            if m.factors().iter().all(|(a, _)| !a.is_trig()) {
                return self.subs_term(name, m, c, replacement.as_symbol());
            }
        }
        let renamed = replacement.as_symbol().cloned();
        let is_zero = replacement.is_zero();
        let mut powers: BTreeMap<i32, Expr> = BTreeMap::new();
        // The terms by the power of `name` they hold, with that power divided out and `name`
        // renamed inside sin and cos: one product per power of the replacement instead of one
        // per term (the same count of term products is recorded as work).
        let mut by_power: BTreeMap<i32, Vec<(Monomial, Rational)>> = BTreeMap::new();
        let mut work = 0u64;
        for (m, c) in self.terms() {
            let mut rest = Monomial::one();
            let (mut power, mut vanishes) = (0, false);
            for (atom, e) in m.factors() {
                if &**atom.name() != name {
                    rest = rest.mul(&Monomial::atom(atom.clone(), *e));
                    continue;
                }
                match (atom, &renamed) {
                    (Atom::Symbol(_), _) => {
                        if !powers.contains_key(e) {
                            powers.insert(*e, replacement.pow(*e)?);
                        }
                        work += powers[e].len() as u64;
                        power = *e;
                    }
                    (Atom::Sin(_), Some(n)) => {
                        rest = rest.mul(&Monomial::atom(Atom::Sin(n.clone()), *e))
                    }
                    (Atom::Cos(_), Some(n)) => {
                        rest = rest.mul(&Monomial::atom(Atom::Cos(n.clone()), *e))
                    }
                    (Atom::Sin(_), None) if is_zero => vanishes = true,
                    (Atom::Cos(_), None) if is_zero => {}
                    (_, None) => {
                        return Err(AlgebraError::SubstitutionIntoTrig {
                            symbol: name.to_string(),
                            replacement: replacement.to_string(),
                        })
                    }
                }
            }
            if !vanishes {
                by_power.entry(power).or_default().push((rest, c.clone()));
            }
        }
        add_work(work);
        let mut out = Expr::zero();
        for (e, terms) in by_power {
            let coefficient = Expr::from_terms(terms);
            match powers.get(&e) {
                Some(power) => out += &(&coefficient * power),
                None => out += &coefficient,
            }
            if out.len() > MAX_TERMS {
                return out.checked_size();
            }
        }
        Ok(out)
    }

    /// [`Expr::subs`] of `name` by the one term `c * m` free of sin and cos (a sample point
    /// of a curve, `k/n l`): each term's power of `name` becomes a power of the term, with no
    /// product of polynomials. The same terms and the same work as the general case.
    fn subs_term(
        &self,
        name: &str,
        m: &Monomial,
        c: &Rational,
        renamed: Option<&Name>,
    ) -> Result<Expr, AlgebraError> {
        let mut powers: BTreeMap<i32, (Monomial, Rational)> = BTreeMap::new();
        let mut work = 0u64;
        let mut terms = Vec::with_capacity(self.len());
        for (term, coefficient) in self.terms() {
            let mut rest = Monomial::one();
            let mut power = 0;
            for (atom, e) in term.factors() {
                if &**atom.name() != name {
                    rest = rest.mul(&Monomial::atom(atom.clone(), *e));
                    continue;
                }
                match (atom, renamed) {
                    (Atom::Symbol(_), _) => {
                        if !powers.contains_key(e) {
                            powers.insert(*e, term_power(m, c, *e)?);
                        }
                        work += 1;
                        power = *e;
                    }
                    (Atom::Sin(_), Some(n)) => {
                        rest = rest.mul(&Monomial::atom(Atom::Sin(n.clone()), *e))
                    }
                    (Atom::Cos(_), Some(n)) => {
                        rest = rest.mul(&Monomial::atom(Atom::Cos(n.clone()), *e))
                    }
                    (_, None) => {
                        return Err(AlgebraError::SubstitutionIntoTrig {
                            symbol: name.to_string(),
                            replacement: Expr::monomial(m.clone(), c.clone()).to_string(),
                        })
                    }
                }
            }
            match powers.get(&power) {
                Some((pm, pc)) => terms.push((rest.mul(pm), coefficient * pc)),
                None => terms.push((rest, coefficient.clone())),
            }
        }
        // What `Expr::pow` counts for each power of a one-term polynomial.
        work += powers.keys().map(|&e| power_products(e)).sum::<u64>();
        add_work(work);
        Expr::from_terms(terms).checked_size()
    }
}

/// `(c m)^e` of one term free of sin and cos, as a monomial and its coefficient.
fn term_power(m: &Monomial, c: &Rational, e: i32) -> Result<(Monomial, Rational), AlgebraError> {
    let mut monomial = Monomial::one();
    for (atom, k) in m.factors() {
        monomial = monomial.mul(&Monomial::atom(atom.clone(), k * e));
    }
    let coefficient = c.pow(e).ok_or(AlgebraError::DivisionByZero)?;
    Ok((monomial, coefficient))
}

/// The products `Expr::pow` forms for `^e` by squaring (each one term by one term).
fn power_products(e: i32) -> u64 {
    let (mut e, mut products) = (e.unsigned_abs(), 0);
    while e > 0 {
        products += u64::from(e & 1);
        e >>= 1;
        products += u64::from(e > 0);
    }
    products
}

/// The derivative of the term `c * m` through its factor `atom^e`, as a monomial and its
/// coefficient (a `cos` power above one in the monomial is left to `Expr::add_term`).
fn factor_derivative(m: &Monomial, atom: &Atom, e: i32, c: &Rational) -> (Monomial, Rational) {
    let rest = m.with_exponent(atom, e - 1);
    let times_e = c * &Rational::integer(e as i64);
    match atom {
        Atom::Symbol(_) => (rest, times_e),
        // d/ds sin^e = e sin^(e-1) cos
        Atom::Sin(n) => (rest.mul(&Monomial::atom(Atom::Cos(n.clone()), 1)), times_e),
        // canonical cos powers are 1: d/ds cos = -sin
        Atom::Cos(n) => (
            rest.mul(&Monomial::atom(Atom::Sin(n.clone()), 1)),
            -&times_e,
        ),
    }
}

/// Each name's first position in `names`.
fn first_index<'a>(names: &[&'a str]) -> HashMap<&'a str, usize> {
    let mut index = HashMap::with_capacity(names.len());
    for (k, name) in names.iter().enumerate() {
        index.entry(*name).or_insert(k);
    }
    index
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(text: &str) -> Expr {
        Expr::parse(text).unwrap()
    }

    #[test]
    fn derivatives_of_trig_and_powers() {
        assert_eq!(e("x^3*sin(t)").diff("x"), e("3*x^2*sin(t)"));
        assert_eq!(e("sin(t)^2").diff("t"), e("2*sin(t)*cos(t)"));
        assert_eq!(e("cos(t)").diff("t"), e("-sin(t)"));
        assert_eq!(e("x^-2").diff("x"), e("-2*x^-3"));
        let theta = TimeCoordinate::named("theta");
        assert_eq!(
            e("sin(theta)").time_derivative(std::slice::from_ref(&theta)),
            e("cos(theta)*theta_dot")
        );
        assert_eq!(
            e("theta_dot^2").time_derivative(&[theta]),
            e("2*theta_dot*theta_ddot")
        );
    }

    #[test]
    fn integrals_with_symbolic_bounds() {
        assert_eq!(
            e("x^2").integrate("x", &e("0"), &e("l")).unwrap(),
            e("1/3*l^3")
        );
        assert_eq!(
            e("a*x + 1").integrate("x", &e("0"), &e("u")).unwrap(),
            e("1/2*a*u^2 + u")
        );
        assert_eq!(e("7").integrate("x", &e("1"), &e("3")).unwrap(), e("14"));
        let err = e("sin(x)").integrate("x", &e("0"), &e("l")).unwrap_err();
        assert!(err.to_string().contains("`sin(x)`"), "{err}");
        assert!(e("x^-1").integrate("x", &e("0"), &e("l")).is_err());
    }

    #[test]
    fn substitution() {
        assert_eq!(
            e("x^2*y").subs("x", &e("a + 1")).unwrap(),
            e("a^2*y + 2*a*y + y")
        );
        assert_eq!(e("sin(x)*x").subs("x", &e("u")).unwrap(), e("sin(u)*u"));
        assert_eq!(e("cos(x) + sin(x)").subs("x", &e("0")).unwrap(), e("1"));
        assert!(e("sin(x)").subs("x", &e("2*u")).is_err());
        assert!(e("x^-1").subs("x", &e("a + b")).is_err());
    }

    /// One term in place of a symbol (a curve's sample point) gives the terms that the sum of
    /// each power's coefficient times the power of the term gives, negative powers included;
    /// a symbol renames the angles too.
    #[test]
    fn substitution_of_one_term_agrees_with_the_sum_over_powers() {
        let f = e("3*x^3*cos(t) - x^2*y/5 + 2*x^-2*l + sin(t)*x + l");
        let at = e("3/4*l");
        let mut by_powers = Expr::zero();
        for p in -2..=3 {
            by_powers += &(&f.coefficient("x", p) * &at.pow(p).unwrap());
        }
        assert_eq!(f.subs("x", &at).unwrap(), by_powers);
        assert!(e("x*sin(x)").subs("x", &at).is_err());
        assert_eq!(
            e("cos(x)*cos(u)*x + x^-1").subs("x", &e("u")).unwrap(),
            e("cos(u)^2*u + u^-1")
        );
    }
}
