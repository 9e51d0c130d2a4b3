//! Values at a moving point: symbols that stand for expressions evaluated where a coordinate
//! says (the field at a particle `w(u)`, its slope `w'(u)`, its rate `w_t(u)`, the shape
//! functions at `u`), so that equations read them as numbers instead of expanding the products
//! of shape-function polynomials term by term.
//!
//! A value is registered with its expanded form (over the model's symbols) and a structured
//! form (over the model's symbols and earlier values): a value linear in the state,
//! `sum_i c_i(u) q_i`, is the sum over its state monomials of the monomial times the pure value
//! `c_i(u)`. Derivatives follow the chain rule: `d/dz E = dE/dz + sum_k dE/dv_k dv_k/dz`, each
//! `dv_k/dz` a value again. Expanding every value gives back the ordinary expression exactly.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use super::calculus::TimeCoordinate;
use super::poly::{AlgebraError, Atom, Expr, Monomial, Name};
use super::rational::Rational;

/// The prefix of the symbols that stand for values at the point.
const PREFIX: &str = "__at";

/// One value at the point.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PointValue {
    /// Its symbol.
    pub(crate) name: String,
    /// Its expression over the model's symbols.
    pub(crate) expanded: Expr,
    /// The same over the model's symbols and the values registered before it.
    pub(crate) structured: Expr,
}

/// The values at one moving point, in order of registration (each structured form reads only
/// earlier values).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct PointValues {
    /// The coordinate that places the point (`u`).
    coordinate: Option<Name>,
    /// Positions and velocities of the model's coordinates: a value's terms are grouped by
    /// their monomials in these (all but the point's own coordinate).
    state: BTreeSet<Name>,
    values: Vec<PointValue>,
    /// For each value, its expanded form divided by its normalised one.
    scales: Vec<Rational>,
    /// Normalised expanded form (first coefficient one) to its value.
    index: HashMap<Expr, usize>,
    by_name: HashMap<String, usize>,
    /// Set when a second point was met: one point per model is kept unexpanded.
    conflict: bool,
}

impl PointValues {
    /// Takes the state from `coordinates` when none was given yet.
    pub(crate) fn set_state(&mut self, coordinates: &[TimeCoordinate]) {
        if self.state.is_empty() {
            self.state = coordinates
                .iter()
                .flat_map(|c| [c.position.clone(), c.velocity.clone()])
                .collect();
        }
    }

    /// True when `e` reads a value at the point.
    pub(crate) fn reads_any(&self, e: &Expr) -> bool {
        !self.read_by(e).is_empty()
    }

    /// The values registered so far, each structured over earlier ones.
    pub(crate) fn values(&self) -> &[PointValue] {
        &self.values
    }

    /// True when no value was registered or two points were met (then the values must not be
    /// used).
    pub(crate) fn is_unused(&self) -> bool {
        self.values.is_empty() || self.conflict
    }

    /// `e` (over the model's symbols and values) at `var = at`, with what depends on the point
    /// kept as values: `sum_g g * v_g` over the `sin`/`cos` monomials `g` of the terms.
    pub(crate) fn at(&mut self, e: &Expr, var: &str, at: &Name) -> Result<Expr, AlgebraError> {
        match &self.coordinate {
            None => self.coordinate = Some(at.clone()),
            Some(c) if c != at => self.conflict = true,
            Some(_) => {}
        }
        let substituted = self.expand(e)?.subs(var, &Expr::symbol(at))?;
        if self.conflict {
            return Ok(substituted);
        }
        let mut groups: BTreeMap<Monomial, Expr> = BTreeMap::new();
        for (m, c) in substituted.terms() {
            let (key, rest) = split(m, |a| a.is_trig());
            groups.entry(key).or_default().add_term(rest, c.clone());
        }
        let mut out = Expr::zero();
        for (key, coefficient) in groups {
            out += &self.value(&coefficient).mul_term(&key, &Rational::ONE);
        }
        Ok(out)
    }

    /// The value of `e` (over the model's symbols): a symbol standing for it (times a
    /// constant) when it depends on the point, otherwise `e` itself. A value is kept as first
    /// met (`w(u)`, not a multiple of it), and a multiple of a known value reads that one.
    pub(crate) fn value(&mut self, e: &Expr) -> Expr {
        let Some(u) = self.coordinate.clone() else {
            return e.clone();
        };
        if self.conflict || e.len() <= 1 || !e.depends_on(&u) {
            return e.clone();
        }
        let Some(lead) = e.terms().next().map(|(_, c)| c.clone()) else {
            return e.clone();
        };
        let Some(inverse) = lead.recip() else {
            return e.clone();
        };
        let normal = e.scale(&inverse);
        if let Some(&k) = self.index.get(&normal) {
            let (name, scale) = (&self.values[k].name, &self.scales[k]);
            let factor = scale.recip().map_or(Rational::ZERO, |r| &lead * &r);
            return Expr::symbol(name).scale(&factor);
        }
        let state = &self.state;
        let mut groups: BTreeMap<Monomial, Expr> = BTreeMap::new();
        for (m, c) in e.terms() {
            let (key, rest) = split(m, |a| {
                a.is_trig() || (state.contains(a.name()) && *a.name() != u)
            });
            groups.entry(key).or_default().add_term(rest, c.clone());
        }
        let structured = if groups.len() == 1 && groups.keys().all(Monomial::is_one) {
            // A pure function of the point: the leaves the others are built from.
            e.clone()
        } else {
            let mut structured = Expr::zero();
            let mut leaves = 0;
            for (key, coefficient) in groups {
                let leaf = if coefficient.len() > 1 && coefficient.depends_on(&u) {
                    leaves += 1;
                    self.value(&coefficient)
                } else {
                    coefficient
                };
                structured += &leaf.mul_term(&key, &Rational::ONE);
            }
            if leaves == 0 {
                return e.clone();
            }
            structured
        };
        let k = self.values.len();
        let name = format!("{PREFIX}{k}");
        self.values.push(PointValue {
            name: name.clone(),
            expanded: e.clone(),
            structured,
        });
        self.scales.push(lead);
        self.index.insert(normal, k);
        self.by_name.insert(name.clone(), k);
        Expr::symbol(&name)
    }

    /// `d e / d z` by the chain rule through the values `e` reads.
    pub(crate) fn diff(&mut self, e: &Expr, z: &str) -> Expr {
        let mut out = e.diff(z);
        for k in self.read_by(e) {
            let d = self.values[k].expanded.diff(z);
            if d.is_zero() {
                continue;
            }
            let dv = self.value(&d);
            let name = self.values[k].name.clone();
            out += &(&e.diff(&name) * &dv);
        }
        out
    }

    /// The total time derivative over `coordinates` by the chain rule through the values.
    pub(crate) fn time_derivative(&mut self, e: &Expr, coordinates: &[TimeCoordinate]) -> Expr {
        let mut out = self.rate(e, coordinates);
        for c in coordinates {
            let d = self.diff(e, &c.velocity);
            if !d.is_zero() {
                out += &(&d * &Expr::symbol(&c.acceleration));
            }
        }
        out
    }

    /// `sum_k de/dq_k q_k'` (the time derivative without the accelerations) by the chain rule
    /// through the values. A value's rate is its rate at a fixed point (`w_t(u)`, a value)
    /// plus what the point's own motion adds (`w_x(u) u'`), as the two are written by hand.
    pub(crate) fn rate(&mut self, e: &Expr, coordinates: &[TimeCoordinate]) -> Expr {
        let mut out = Expr::zero();
        for c in coordinates {
            let d = e.diff(&c.position);
            if !d.is_zero() {
                out += &(&d * &Expr::symbol(&c.velocity));
            }
        }
        let u = self.coordinate.clone();
        for k in self.read_by(e) {
            let expanded = self.values[k].expanded.clone();
            let mut fixed = Expr::zero();
            let mut moving = Expr::zero();
            for c in coordinates {
                let d = expanded.diff(&c.position);
                if d.is_zero() {
                    continue;
                }
                if u.as_ref() == Some(&c.position) {
                    moving += &(&self.value(&d) * &Expr::symbol(&c.velocity));
                } else {
                    fixed += &(&d * &Expr::symbol(&c.velocity));
                }
            }
            let rate = &self.value(&fixed) + &moving;
            if rate.is_zero() {
                continue;
            }
            let name = self.values[k].name.clone();
            out += &(&e.diff(&name) * &rate);
        }
        out
    }

    /// `e` with every value replaced by its expanded form: the ordinary expression.
    pub(crate) fn expand(&self, e: &Expr) -> Result<Expr, AlgebraError> {
        let mut out = e.clone();
        for k in self.read_by(e) {
            let v = &self.values[k];
            out = out.subs(&v.name, &v.expanded)?;
        }
        Ok(out)
    }

    /// Indices of the values `e` reads, in order.
    fn read_by(&self, e: &Expr) -> Vec<usize> {
        let mut read: Vec<usize> = e
            .symbols()
            .iter()
            .filter_map(|s| self.by_name.get(&**s).copied())
            .collect();
        read.sort_unstable();
        read
    }
}

/// `m` as the product of the factors `pick` accepts and the others.
fn split(m: &Monomial, pick: impl Fn(&Atom) -> bool) -> (Monomial, Monomial) {
    let (mut picked, mut rest) = (Monomial::one(), Monomial::one());
    for (atom, e) in m.factors() {
        let one = Monomial::atom(atom.clone(), *e);
        if pick(atom) {
            picked = picked.mul(&one);
        } else {
            rest = rest.mul(&one);
        }
    }
    (picked, rest)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(text: &str) -> Expr {
        Expr::parse(text).unwrap()
    }

    fn coords() -> Vec<TimeCoordinate> {
        ["q1", "q2", "u", "theta"]
            .map(TimeCoordinate::named)
            .to_vec()
    }

    fn values() -> PointValues {
        let mut pv = PointValues::default();
        pv.set_state(&coords());
        pv
    }

    #[test]
    fn a_field_at_the_point_is_one_value_over_its_shape_functions() {
        let mut pv = values();
        let p = e("x*sin(theta) + (3*x^2 - 2*x^3)*q1*cos(theta) + (x^3 - x^2)*q2*cos(theta)");
        let at = pv.at(&p, "x", &"u".into()).unwrap();
        // u sin(theta) stays; the deflection is one value, built from two shape functions.
        assert_eq!(pv.values().len(), 3, "{:?}", pv.values());
        assert_eq!(
            pv.expand(&at).unwrap(),
            p.subs("x", &e("u")).unwrap(),
            "expanding gives the substitution back"
        );
        let w = pv.values().last().unwrap().clone();
        assert!(w.structured.depends_on("q1") && w.structured.depends_on("__at0"));
        // d/dq1 of the deflection is its shape function: the value registered first.
        let d = pv.diff(&Expr::symbol(&w.name), "q1");
        assert_eq!(pv.expand(&d).unwrap(), w.expanded.diff("q1"));
        // d/du and d/dt by the chain rule equal the derivatives of the expansion.
        for z in ["u", "q2", "theta"] {
            let d = pv.diff(&at, z);
            assert_eq!(
                pv.expand(&d).unwrap(),
                pv.expand(&at).unwrap().diff(z),
                "d/d{z}"
            );
        }
        let dt = pv.time_derivative(&at, &coords());
        assert_eq!(
            pv.expand(&dt).unwrap(),
            pv.expand(&at).unwrap().time_derivative(&coords())
        );
    }

    #[test]
    fn a_multiple_of_a_known_value_reuses_it() {
        let mut pv = values();
        pv.at(&e("x^2 + x"), "x", &"u".into()).unwrap();
        let twice = pv.value(&e("-2*u^2 - 2*u"));
        assert_eq!(pv.values().len(), 1);
        assert_eq!(pv.expand(&twice).unwrap(), e("-2*u^2 - 2*u"));
        // What does not depend on the point, or is one term, stays as it is.
        assert_eq!(pv.value(&e("q1 + q2")), e("q1 + q2"));
        assert_eq!(pv.value(&e("3*u^2")), e("3*u^2"));
    }

    #[test]
    fn a_second_point_keeps_everything_expanded() {
        let mut pv = values();
        pv.at(&e("x^2 + x"), "x", &"u".into()).unwrap();
        let other = pv.at(&e("x^2 + x"), "x", &"theta".into()).unwrap();
        assert_eq!(other, e("theta^2 + theta"));
        assert!(pv.is_unused());
    }
}
