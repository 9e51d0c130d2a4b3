//! Recursive factoring of the rewritten polynomials into the node table: common monomials
//! first, then rational linear factors of univariate remainders, then multivariate Horner in
//! the variable the strategy picks.

use std::collections::{BTreeMap, HashMap};

use crate::algebra::fast_hash::FastMap;

use crate::algebra::poly::Expr;
use crate::algebra::rational::Rational;
use crate::lower::dag::{CseError, InputClass};

use super::graph::{scale, Graph, Value, Var};
use super::rewrite::{choose_ratios, rank, rewrite};
use super::{gcd, Choice, Forms, Mono, Norm, Poly, Strategy};

/// What one factoring run built.
pub(super) struct Factored {
    /// The node table.
    pub(super) graph: Graph,
    /// The node of each output.
    pub(super) outputs: Vec<usize>,
    /// How many polynomials had a form the gradient split takes, split or not.
    pub(super) forms: usize,
}

/// One factoring run: the node table and the choices that steer it.
pub(super) struct Builder {
    graph: Graph,
    priority: Vec<u32>,
    /// Each variable's class where it is a coordinate or a velocity, the classes whose
    /// forms are split along their gradients ([`Builder::build_form`]).
    class: Vec<Option<InputClass>>,
    memo: FastMap<Poly, Value>,
    strategy: Strategy,
    factor_roots: bool,
    norm: Norm,
    forms: Forms,
    /// Polynomials met with a form [`Builder::build_form`] takes.
    forms_met: usize,
}

impl Builder {
    /// The node table of `exprs` under one strategy and the node of each output;
    /// `definitions` name expressions (over the inputs and earlier definitions) that `exprs`
    /// read as symbols, each built once.
    pub(super) fn run(
        inputs: &[(String, InputClass)],
        definitions: &[(String, Expr)],
        exprs: &[Expr],
        choice: Choice,
    ) -> Result<Factored, CseError> {
        let Choice {
            strategy,
            roots: factor_roots,
            norm,
            forms,
        } = choice;
        let index_of: HashMap<&str, usize> = inputs
            .iter()
            .map(|(n, _)| n)
            .chain(definitions.iter().map(|(n, _)| n))
            .enumerate()
            .map(|(i, n)| (n.as_str(), i))
            .collect();
        let lookup = |name: &str| {
            index_of
                .get(name)
                .copied()
                .ok_or_else(|| CseError::UnknownSymbol { name: name.into() })
        };
        let all: Vec<Expr> = definitions
            .iter()
            .map(|(_, e)| e.clone())
            .chain(exprs.iter().cloned())
            .collect();
        let ratios = choose_ratios(&all, &lookup)?;
        let mut b = Builder {
            graph: Graph::new(inputs.len(), definitions.len()),
            priority: Vec::new(),
            class: Vec::new(),
            memo: FastMap::default(),
            strategy,
            factor_roots,
            norm,
            forms,
            forms_met: 0,
        };
        let mut polys = Vec::with_capacity(all.len());
        for e in &all {
            polys.push(rewrite(&mut b.graph, e, &ratios, &lookup)?);
        }
        b.priority = b
            .graph
            .vars()
            .iter()
            .map(|v| rank(*v, inputs, strategy))
            .collect();
        b.class = b
            .graph
            .vars()
            .iter()
            .map(|v| match v {
                Var::Input(i) => inputs
                    .get(*i)
                    .map(|(_, c)| *c)
                    .filter(|c| matches!(c, InputClass::Coordinate | InputClass::Velocity)),
                _ => None,
            })
            .collect();
        let (defined, polys) = polys.split_at(definitions.len());
        for (k, p) in defined.iter().enumerate() {
            let v = b.build(p);
            b.graph.defined[k] = Some(b.graph.materialize(v));
        }
        let mut outputs = Vec::with_capacity(polys.len());
        for p in polys {
            let v = b.build(p);
            outputs.push(b.graph.materialize(v));
        }
        Ok(Factored {
            graph: b.graph,
            outputs,
            forms: b.forms_met,
        })
    }

    /// Builds `p` as a scaled node: a constant is split off ([`Norm`]), so polynomials that
    /// differ by a constant factor share one node and the factor is applied as late as possible.
    fn build(&mut self, p: &Poly) -> Value {
        match p.first() {
            None => Value::Zero,
            Some((m, c)) if p.len() == 1 && m.is_empty() => Value::Const(c.clone()),
            Some((_, lead)) => {
                let c = self.norm.factor(p).unwrap_or_else(|| lead.clone());
                let Some(inv) = c.recip() else {
                    return Value::Zero;
                };
                let normal: Poly = p.iter().map(|(m, k)| (m.clone(), k * &inv)).collect();
                let v = match self.memo.get(&normal) {
                    Some(v) => v.clone(),
                    None => {
                        let v = match self.build_normal(&normal) {
                            // Shared subexpressions become one node each, so every use reads it.
                            Value::Sum(t) if t.len() > 1 => {
                                Value::Sum(vec![self.graph.collapse(t)])
                            }
                            v => v,
                        };
                        self.memo.insert(normal, v.clone());
                        v
                    }
                };
                scale(v, &c)
            }
        }
    }

    /// Builds a polynomial normalised by [`Norm::factor`].
    fn build_normal(&mut self, p: &Poly) -> Value {
        // A monomial common to every term comes out first: p = g * p1.
        let mut common: Mono = p[0].0.clone();
        for (m, _) in &p[1..] {
            common.retain_mut(|(v, e)| match m.iter().find(|(w, _)| w == v) {
                Some((_, f)) => {
                    *e = (*e).min(*f);
                    true
                }
                None => false,
            });
        }
        if !common.is_empty() {
            let reduced: Poly = p
                .iter()
                .map(|(m, c)| {
                    let m: Mono = m
                        .iter()
                        .filter_map(|(v, e)| {
                            let g = common.iter().find(|(w, _)| w == v).map_or(0, |(_, f)| *f);
                            (*e > g).then_some((*v, *e - g))
                        })
                        .collect();
                    (m, c.clone())
                })
                .collect();
            let mut reduced = reduced;
            reduced.sort();
            let mut value = self.build(&reduced);
            for &(v, e) in common.iter().rev() {
                let power = self.graph.pow(v, e);
                value = self.graph.mul(power, value);
            }
            return value;
        }
        if let Some(v) = self.build_form(p) {
            return v;
        }
        if self.factor_roots {
            if let Some(v) = self.build_univariate(p) {
                return v;
            }
        }
        let x = self.choose(p);
        let d = p
            .iter()
            .filter_map(|(m, _)| m.iter().find(|(v, _)| *v == x).map(|(_, e)| *e))
            .min()
            .unwrap_or(1);
        let mut with: Poly = Vec::new();
        let mut without: Poly = Vec::new();
        for (m, c) in p {
            if let Some(pos) = m.iter().position(|(v, _)| *v == x) {
                let mut m = m.clone();
                if m[pos].1 == d {
                    m.remove(pos);
                } else {
                    m[pos].1 -= d;
                }
                with.push((m, c.clone()));
            } else {
                without.push((m.clone(), c.clone()));
            }
        }
        with.sort();
        let inner = self.build(&with);
        let power = self.graph.pow(x, d);
        let product = self.graph.mul(power, inner);
        let rest = self.build(&without);
        self.graph.add(product, rest)
    }

    /// A form of the shapes Lagrange's equations give, split along its gradient (Euler's
    /// theorem on homogeneous functions, `P = sum_i x_i dP/dx_i / d`), whose components are
    /// the linear forms the generalized forces hold, so each is built once for the mass
    /// matrix and the right-hand side:
    /// - a quadratic form in the coordinates plus terms free of them, `P2 + P0`: the beam's
    ///   `q^T E q` in the mass matrix beside its `E q` in the forces, where Horner's
    ///   `x1 (a x1 + b x2) + c x2^2` shares nothing;
    /// - a bilinear form in velocities and coordinates, `q'^T E q`, split along the
    ///   velocities.
    ///
    /// `None` when `p` is neither or its form holds fewer than two variables.
    fn build_form(&mut self, p: &Poly) -> Option<Value> {
        let mut coordinates: Vec<usize> = Vec::new();
        let mut velocities: Vec<usize> = Vec::new();
        let mut degrees: Vec<(u32, u32)> = Vec::with_capacity(p.len());
        for (m, _) in p {
            let (mut of_coordinates, mut of_velocities) = (0, 0);
            for (v, e) in m {
                match self.class[*v] {
                    Some(InputClass::Coordinate) => {
                        of_coordinates += e;
                        coordinates.push(*v);
                    }
                    Some(_) => {
                        of_velocities += e;
                        velocities.push(*v);
                    }
                    None => {}
                }
            }
            degrees.push((of_coordinates, of_velocities));
        }
        let (vars, degree, in_form, split) = if degrees.iter().all(|(c, _)| *c == 0 || *c == 2) {
            let in_form: Vec<bool> = degrees.iter().map(|(c, _)| *c == 2).collect();
            (coordinates, 2, in_form, self.forms != Forms::Horner)
        } else if degrees.iter().all(|d| *d == (1, 1)) {
            let split = self.forms == Forms::QuadraticAndBilinear;
            (velocities, 1, vec![true; p.len()], split)
        } else {
            return None;
        };
        let mut vars = vars;
        vars.sort_unstable();
        vars.dedup();
        if vars.len() < 2 {
            return None;
        }
        self.forms_met += 1;
        if !split {
            return None;
        }
        self.split_along(p, vars, degree, &in_form)
    }

    /// `p`'s terms marked `in_form`, homogeneous of `degree` in `vars` (sorted, distinct), as
    /// `sum_x x (dP/dx) / degree`, plus the other terms.
    fn split_along(
        &mut self,
        p: &Poly,
        vars: Vec<usize>,
        degree: u32,
        in_form: &[bool],
    ) -> Option<Value> {
        let scale = Rational::new(1, i64::from(degree))?;
        let mut value = Value::Zero;
        for &x in &vars {
            let mut gradient: Poly = Vec::new();
            for ((m, c), _) in p.iter().zip(in_form).filter(|(_, f)| **f) {
                let Some(pos) = m.iter().position(|(v, _)| *v == x) else {
                    continue;
                };
                let mut m = m.clone();
                let e = m[pos].1;
                if e == 1 {
                    m.remove(pos);
                } else {
                    m[pos].1 -= 1;
                }
                gradient.push((m, &(c * &Rational::integer(i64::from(e))) * &scale));
            }
            gradient.sort();
            let inner = self.build(&gradient);
            let x_node = self.graph.pow(x, 1);
            let product = self.graph.mul(x_node, inner);
            value = self.graph.add(value, product);
        }
        let rest: Poly = p
            .iter()
            .zip(in_form)
            .filter(|(_, f)| !**f)
            .map(|(t, _)| t.clone())
            .collect();
        let rest = self.build(&rest);
        Some(self.graph.add(value, rest))
    }

    /// A polynomial in one variable with a constant term, as a product of its rational linear
    /// factors (shared between outputs) and what remains; `None` when it has no rational root.
    fn build_univariate(&mut self, p: &Poly) -> Option<Value> {
        let x = p.iter().find_map(|(m, _)| m.first().map(|(v, _)| *v))?;
        if p.len() < 2
            || !p[0].0.is_empty()
            || p.iter()
                .any(|(m, _)| m.len() > 1 || m.first().is_some_and(|(v, _)| *v != x))
        {
            return None;
        }
        let degree = p
            .iter()
            .map(|(m, _)| m.first().map_or(0, |(_, e)| *e))
            .max()? as usize;
        if degree < 2 {
            return None;
        }
        let mut coef = vec![Rational::ZERO; degree + 1];
        for (m, c) in p {
            coef[m.first().map_or(0, |(_, e)| *e as usize)] = c.clone();
        }
        let mut factors: Vec<Rational> = Vec::new();
        while coef.len() > 1 {
            let Some(root) = rational_root(&coef) else {
                break;
            };
            // Synthetic division by (x - root).
            let mut quotient = vec![Rational::ZERO; coef.len() - 1];
            let mut carry = Rational::ZERO;
            for k in (1..coef.len()).rev() {
                carry = &coef[k] + &(&carry * &root);
                quotient[k - 1] = carry.clone();
            }
            coef = quotient;
            factors.push(root);
        }
        if factors.is_empty() {
            return None;
        }
        // p = lead * prod (x - r) * rest = prod (1 - x/r) * rest', the constant term being 1.
        let mut value = Value::Const(Rational::ONE);
        factors.sort();
        for r in &factors {
            let inv = r.recip()?;
            let linear: Poly = vec![(Vec::new(), Rational::ONE), (vec![(x, 1)], -&inv)];
            let f = self.build(&linear);
            value = self.graph.mul_values(value, f);
        }
        let rest: Poly = coef
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .map(|(k, c)| {
                (
                    if k == 0 {
                        Vec::new()
                    } else {
                        vec![(x, k as u32)]
                    },
                    c.clone(),
                )
            })
            .collect();
        let mut rest_scale = Rational::ONE;
        for r in &factors {
            rest_scale = &rest_scale * &(-r);
        }
        let rest: Poly = rest
            .iter()
            .map(|(m, c)| (m.clone(), c * &rest_scale))
            .collect();
        let rest = self.build(&rest);
        Some(self.graph.mul_values(value, rest))
    }

    /// The factoring variable of a polynomial with at least one non-constant term.
    fn choose(&self, p: &Poly) -> usize {
        let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
        for (m, _) in p {
            for (v, _) in m {
                *counts.entry(*v).or_insert(0) += 1;
            }
        }
        let score = |(v, c): (&usize, &usize)| {
            let r = std::cmp::Reverse(self.priority[*v]);
            if self.strategy.tiered {
                (r, *c, std::cmp::Reverse(*v))
            } else {
                (std::cmp::Reverse(0), *c, std::cmp::Reverse(*v))
            }
        };
        counts
            .iter()
            .max_by_key(|e| {
                let (a, b, c) = score(*e);
                (a, b, std::cmp::Reverse(self.priority[*e.0]), c)
            })
            .map(|(v, _)| *v)
            .unwrap_or(0)
    }
}

/// A rational root of the polynomial with these coefficients (lowest power first), by the
/// rational root theorem on its integer multiple; `None` when there is none or the integers grow
/// too large to search.
fn rational_root(coef: &[Rational]) -> Option<Rational> {
    let lcm = coef.iter().try_fold(1i64, |acc, c| {
        let d = denominator(c)?;
        let g = gcd(acc, d);
        acc.checked_mul(d / g)
    })?;
    let ints: Vec<i64> = coef
        .iter()
        .map(|c| (c * &Rational::integer(lcm)).to_i64())
        .collect::<Option<_>>()?;
    let (a0, an) = (ints.first()?.unsigned_abs(), ints.last()?.unsigned_abs());
    if a0 == 0 || an == 0 || a0 > 100_000 || an > 100_000 {
        return None;
    }
    let (leading, constant) = (divisors(an), divisors(a0));
    for &q in &leading {
        for &p in &constant {
            for sign in [1i64, -1] {
                let r = Rational::new(sign * p as i64, q as i64)?;
                let mut acc = Rational::ZERO;
                for c in coef.iter().rev() {
                    acc = &(&acc * &r) + c;
                }
                if acc.is_zero() {
                    return Some(r);
                }
            }
        }
    }
    None
}

/// The divisors of `n > 0` in increasing order, by trial division up to `sqrt(n)`.
fn divisors(n: u64) -> Vec<u64> {
    let (mut small, mut large) = (Vec::new(), Vec::new());
    let mut d = 1;
    while d * d <= n {
        if n % d == 0 {
            small.push(d);
            if d != n / d {
                large.push(n / d);
            }
        }
        d += 1;
    }
    small.extend(large.into_iter().rev());
    small
}

fn denominator(c: &Rational) -> Option<i64> {
    match c {
        Rational::Small(_, d) => Some(*d),
        Rational::Big(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::divisors;

    #[test]
    fn divisors_are_those_of_trial_division_in_increasing_order() {
        assert_eq!(divisors(1), vec![1]);
        assert_eq!(divisors(36), vec![1, 2, 3, 4, 6, 9, 12, 18, 36]);
        assert_eq!(divisors(97), vec![1, 97]);
        for n in 1..3000u64 {
            let all: Vec<u64> = (1..=n).filter(|d| n % d == 0).collect();
            assert_eq!(divisors(n), all, "{n}");
        }
    }
}
