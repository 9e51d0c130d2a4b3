//! The arithmetic operators of [`Expr`] and the bulk construction of canonical maps: sums
//! merge two sorted maps in one pass, and terms given in any order are sorted once instead of
//! inserted one by one into a growing map.

use super::poly::{Atom, Expr, Monomial};
use super::rational::Rational;

impl Expr {
    /// The canonical sum of `terms` given in any order. Sorting them once and building the
    /// map in bulk is several times faster than inserting term by term into a growing map,
    /// which derivatives and sums of a mesh's energies otherwise do millions of times.
    pub(crate) fn from_terms(terms: Vec<(Monomial, Rational)>) -> Expr {
        let mut reduced = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            push_reduced(&mut reduced, m, c);
        }
        reduced.sort_unstable_by(|a, b| a.0.cmp(&b.0));
        let mut merged: Vec<(Monomial, Rational)> = Vec::with_capacity(reduced.len());
        for (m, c) in reduced {
            match merged.last_mut() {
                Some((last, sum)) if *last == m => *sum = &*sum + &c,
                _ => merged.push((m, c)),
            }
        }
        Expr {
            terms: merged.into_iter().filter(|(_, c)| !c.is_zero()).collect(),
        }
    }

    /// `self + sign * rhs` by one merge of the two sorted maps when `rhs` is not much smaller
    /// than `self` (inserting term by term when it is).
    fn add_scaled(&mut self, rhs: &Expr, negate: bool) {
        let signed = |c: &Rational| if negate { -c } else { c.clone() };
        if rhs.len().saturating_mul(8) < self.len() {
            for (m, c) in &rhs.terms {
                self.add_term(m.clone(), signed(c));
            }
            return;
        }
        let mut out = Vec::with_capacity(self.len() + rhs.len());
        let mut a = std::mem::take(&mut self.terms).into_iter().peekable();
        let mut b = rhs.terms.iter().peekable();
        loop {
            let order = match (a.peek(), b.peek()) {
                (Some((ma, _)), Some((mb, _))) => ma.cmp(mb),
                (Some(_), None) => std::cmp::Ordering::Less,
                (None, Some(_)) => std::cmp::Ordering::Greater,
                (None, None) => break,
            };
            match order {
                std::cmp::Ordering::Less => out.extend(a.next()),
                std::cmp::Ordering::Greater => {
                    out.extend(b.next().map(|(m, c)| (m.clone(), signed(c))));
                }
                std::cmp::Ordering::Equal => {
                    let (Some((m, ca)), Some((_, cb))) = (a.next(), b.next()) else {
                        break;
                    };
                    let sum = &ca + &signed(cb);
                    if !sum.is_zero() {
                        out.push((m, sum));
                    }
                }
            }
        }
        self.terms = out.into_iter().collect();
    }
}

/// Pushes `coefficient * monomial` with `cos^k`, `k >= 2`, rewritten through `1 - sin^2` as
/// [`Expr::add_term`] does.
fn push_reduced(out: &mut Vec<(Monomial, Rational)>, monomial: Monomial, coefficient: Rational) {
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
        push_reduced(out, lowered, coefficient.clone());
        push_reduced(out, with_sin, -coefficient);
        return;
    }
    out.push((monomial, coefficient));
}

impl std::ops::Add for &Expr {
    type Output = Expr;
    fn add(self, rhs: &Expr) -> Expr {
        let (big, small) = if self.len() >= rhs.len() {
            (self, rhs)
        } else {
            (rhs, self)
        };
        let mut out = big.clone();
        out.add_scaled(small, false);
        out
    }
}

impl std::ops::Sub for &Expr {
    type Output = Expr;
    fn sub(self, rhs: &Expr) -> Expr {
        let mut out = self.clone();
        out.add_scaled(rhs, true);
        out
    }
}

impl std::ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }
}

impl std::ops::Mul for &Expr {
    type Output = Expr;
    fn mul(self, rhs: &Expr) -> Expr {
        if self.len().min(rhs.len()) < 2 {
            let mut terms = Vec::with_capacity(self.len() * rhs.len());
            for (ma, ca) in &self.terms {
                for (mb, cb) in &rhs.terms {
                    terms.push((ma.mul(mb), ca * cb));
                }
            }
            return Expr::from_terms(terms);
        }
        Expr {
            terms: super::product::product_terms(&self.terms, &rhs.terms),
        }
    }
}

impl Expr {
    /// `sum_k a_k b_k` with every term product summed in one map.
    pub(crate) fn sum_of_products(pairs: &[(&Expr, &Expr)]) -> Expr {
        let maps: Vec<_> = pairs.iter().map(|(a, b)| (&a.terms, &b.terms)).collect();
        Expr {
            terms: super::product::sum_of_products(&maps),
        }
    }
}

macro_rules! owned_ops {
    ($($trait:ident $method:ident),*) => {$(
        impl std::ops::$trait for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                std::ops::$trait::$method(&self, &rhs)
            }
        }
        impl std::ops::$trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                std::ops::$trait::$method(&self, rhs)
            }
        }
    )*};
}
owned_ops!(Add add, Sub sub, Mul mul);

impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(mut self) -> Expr {
        for c in self.terms.values_mut() {
            *c = -&*c;
        }
        self
    }
}

impl std::ops::AddAssign<&Expr> for Expr {
    fn add_assign(&mut self, rhs: &Expr) {
        if self.is_zero() {
            self.terms = rhs.terms.clone();
            return;
        }
        self.add_scaled(rhs, false);
    }
}

impl std::ops::SubAssign<&Expr> for Expr {
    fn sub_assign(&mut self, rhs: &Expr) {
        self.add_scaled(rhs, true);
    }
}

impl std::iter::Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        let mut total = Expr::zero();
        for e in iter {
            total += &e;
        }
        total
    }
}
