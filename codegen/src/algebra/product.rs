//! The product of two canonical polynomials with many terms.
//!
//! Many term products fall on the same monomial (a dot product of a beam's velocities forms
//! ten times more products than it has distinct terms), so each product is looked up by a hash
//! of its factors, merged from the two monomials without building it; only a monomial seen
//! for the first time is built, and only the distinct ones are sorted into the canonical map.

use std::collections::BTreeMap;
use std::hash::Hasher;

use super::fast_hash::{FastHasher, FastMap};
use super::poly::{Atom, Monomial};
use super::rational::Rational;

/// The terms of a polynomial.
type Terms = BTreeMap<Monomial, Rational>;

/// The terms of `a * b` in canonical form (`cos` powers above one rewritten).
pub(super) fn product_terms(a: &Terms, b: &Terms) -> Terms {
    let mut sums = Sums::with_capacity(a.len() + b.len());
    sums.add_products(a, b);
    sums.into_terms()
}

/// The terms of `sum_k a_k b_k` in canonical form.
pub(super) fn sum_of_products(pairs: &[(&Terms, &Terms)]) -> Terms {
    let size = pairs.iter().map(|(a, b)| a.len() + b.len()).sum();
    let mut sums = Sums::with_capacity(size);
    for (a, b) in pairs {
        sums.add_products(a, b);
    }
    sums.into_terms()
}

impl Sums {
    /// Adds every term product of `a * b`.
    fn add_products(&mut self, a: &Terms, b: &Terms) {
        if a == b {
            // A square (`dot(v, v)`): each cross product once, doubled.
            let two = Rational::integer(2);
            let terms: Vec<_> = a.iter().collect();
            for (i, (ma, ca)) in terms.iter().enumerate() {
                self.add_product(ma, ma, *ca * *ca);
                for (mb, cb) in &terms[i + 1..] {
                    self.add_product(ma, mb, &(*ca * *cb) * &two);
                }
            }
        } else {
            for (ma, ca) in a {
                for (mb, cb) in b {
                    self.add_product(ma, mb, ca * cb);
                }
            }
        }
    }

    /// The canonical map of the sums, zeros dropped.
    fn into_terms(self) -> Terms {
        self.entries
            .into_iter()
            .filter(|(_, c)| !c.is_zero())
            .collect()
    }
}

/// The factors of the product of two monomials in canonical order, zero exponents dropped:
/// what `Monomial::mul` builds, without building it.
struct Merged<'a> {
    a: &'a [(Atom, i32)],
    b: &'a [(Atom, i32)],
}

impl<'a> Iterator for Merged<'a> {
    type Item = (&'a Atom, i32);

    fn next(&mut self) -> Option<(&'a Atom, i32)> {
        loop {
            let (x, y) = match (self.a.first(), self.b.first()) {
                (Some(x), Some(y)) => (x, y),
                (Some(x), None) => {
                    self.a = &self.a[1..];
                    return Some((&x.0, x.1));
                }
                (None, Some(y)) => {
                    self.b = &self.b[1..];
                    return Some((&y.0, y.1));
                }
                (None, None) => return None,
            };
            match x.0.cmp(&y.0) {
                std::cmp::Ordering::Less => {
                    self.a = &self.a[1..];
                    return Some((&x.0, x.1));
                }
                std::cmp::Ordering::Greater => {
                    self.b = &self.b[1..];
                    return Some((&y.0, y.1));
                }
                std::cmp::Ordering::Equal => {
                    self.a = &self.a[1..];
                    self.b = &self.b[1..];
                    if x.1 + y.1 != 0 {
                        return Some((&x.0, x.1 + y.1));
                    }
                }
            }
        }
    }
}

/// The hash of a monomial given by its factors; equal monomials hash equal.
fn hash_factors<'a>(factors: impl Iterator<Item = (&'a Atom, i32)>) -> u64 {
    let mut h = FastHasher::default();
    for (atom, e) in factors {
        h.write_u8(match atom {
            Atom::Symbol(_) => 0,
            Atom::Sin(_) => 1,
            Atom::Cos(_) => 2,
        });
        h.write(atom.name().as_bytes());
        h.write_u32(e as u32);
    }
    h.finish()
}

/// Sums of term products by monomial, in the order first seen.
struct Sums {
    entries: Vec<(Monomial, Rational)>,
    /// The first entry of each hash, then `next` chains the entries of equal hashes.
    first: FastMap<u64, u32>,
    next: Vec<u32>,
}

const END: u32 = u32::MAX;

impl Sums {
    fn with_capacity(n: usize) -> Sums {
        Sums {
            entries: Vec::with_capacity(n),
            first: FastMap::with_capacity_and_hasher(n, Default::default()),
            next: Vec::with_capacity(n),
        }
    }

    /// Adds `coefficient * a * b`.
    fn add_product(&mut self, a: &Monomial, b: &Monomial, coefficient: Rational) {
        let merged = || Merged {
            a: a.factors(),
            b: b.factors(),
        };
        let hash = hash_factors(merged());
        if let Some(k) = self.find(hash, merged) {
            let sum = &self.entries[k].1 + &coefficient;
            self.entries[k].1 = sum;
            return;
        }
        let reducible = merged().any(|(atom, e)| matches!(atom, Atom::Cos(_)) && e >= 2);
        if reducible {
            self.add(a.mul(b), coefficient);
        } else {
            self.insert(hash, a.mul(b), coefficient);
        }
    }

    /// Adds `coefficient * monomial`, rewriting `cos^k` with `k >= 2` as `Expr::add_term` does.
    fn add(&mut self, monomial: Monomial, coefficient: Rational) {
        if let Some((atom, e)) = monomial
            .factors()
            .iter()
            .find(|(a, e)| matches!(a, Atom::Cos(_)) && *e >= 2)
        {
            let lowered = monomial.with_exponent(atom, e - 2);
            let sin = Atom::Sin(atom.name().clone());
            let with_sin = lowered.mul(&Monomial::atom(sin, 2));
            self.add(lowered, coefficient.clone());
            self.add(with_sin, -coefficient);
            return;
        }
        let factors = || monomial.factors().iter().map(|(a, e)| (a, *e));
        let hash = hash_factors(factors());
        match self.find(hash, factors) {
            Some(k) => {
                let sum = &self.entries[k].1 + &coefficient;
                self.entries[k].1 = sum;
            }
            None => self.insert(hash, monomial, coefficient),
        }
    }

    /// The entry whose monomial has exactly `factors`.
    fn find<'a, I>(&self, hash: u64, factors: impl Fn() -> I) -> Option<usize>
    where
        I: Iterator<Item = (&'a Atom, i32)>,
    {
        let mut k = *self.first.get(&hash)?;
        while k != END {
            let held = self.entries[k as usize].0.factors();
            let mut other = factors();
            let same = held
                .iter()
                .all(|(a, e)| other.next().is_some_and(|(b, f)| a == b && *e == f));
            if same && other.next().is_none() {
                return Some(k as usize);
            }
            k = self.next[k as usize];
        }
        None
    }

    fn insert(&mut self, hash: u64, monomial: Monomial, coefficient: Rational) {
        let k = self.entries.len() as u32;
        let previous = self.first.insert(hash, k).unwrap_or(END);
        self.next.push(previous);
        self.entries.push((monomial, coefficient));
    }
}
