//! Common-subexpression elimination: every output of a model into one hash-consed DAG.
//!
//! Polynomials are first rewritten in shared variables: negative powers of a parameter become
//! powers of its inverse, and the most frequent pairing `u^j l^-k` becomes powers of the ratio
//! `u/l`. Each polynomial is then factored recursively (multivariate Horner, `p = x^d p1 + p0`,
//! the variable chosen by class and frequency), univariate remainders are split into their
//! rational linear factors, sums keep their scaled terms until a product needs one node, and
//! integer powers are built as multiplication chains shared by every output. Several factoring
//! orders are tried and the cheapest DAG is kept. Maps are only looked up, never iterated, so the
//! result is deterministic.

use std::collections::{BTreeMap, HashMap};

use crate::algebra::poly::{Atom, Expr};
use crate::algebra::rational::Rational;
use crate::lower::dag::{CseError, Dag, InputClass, Node};

/// Builds one DAG for all `exprs` at once over the named inputs; output `k` is `exprs[k]`.
/// Several factoring orders are tried and the one with the fewest operations is kept.
pub(crate) fn optimise(inputs: &[(String, InputClass)], exprs: &[Expr]) -> Result<Dag, CseError> {
    Ok(optimise_choice(inputs, exprs)?.0)
}

/// One way of factoring, as [`optimise`] tries them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Choice {
    strategy: Strategy,
    roots: bool,
    norm: Norm,
}

/// Every candidate in the order tried; on ties the first wins.
fn choices() -> impl Iterator<Item = Choice> {
    Strategy::CANDIDATES.into_iter().flat_map(|strategy| {
        [true, false].into_iter().flat_map(move |roots| {
            [Norm::Lead, Norm::Content, Norm::Mode].map(|norm| Choice {
                strategy,
                roots,
                norm,
            })
        })
    })
}

/// [`optimise`] and the choice that won, so that programs of the same shape (the elements of
/// one mesh) can be built with it directly instead of searching again.
pub(crate) fn optimise_choice(
    inputs: &[(String, InputClass)],
    exprs: &[Expr],
) -> Result<(Dag, Choice), CseError> {
    let mut best: Option<(Dag, Choice)> = None;
    for choice in choices() {
        let dag = build_with(inputs, exprs, choice)?;
        if best
            .as_ref()
            .is_none_or(|(b, _)| dag.op_count().total() < b.op_count().total())
        {
            best = Some((dag, choice));
        }
    }
    // There are candidates, so `best` is set; an empty DAG is the harmless fallback.
    Ok(best.unwrap_or_else(|| {
        let fallback = Choice {
            strategy: Strategy::CANDIDATES[0],
            roots: true,
            norm: Norm::Lead,
        };
        (Dag::compact(Vec::new(), Vec::new(), inputs.len()), fallback)
    }))
}

/// The DAG of one factoring choice.
pub(crate) fn build_with(
    inputs: &[(String, InputClass)],
    exprs: &[Expr],
    choice: Choice,
) -> Result<Dag, CseError> {
    Builder::run(inputs, exprs, choice.strategy, choice.roots, choice.norm)
}

/// How the factoring variable is chosen: by class rank first (`tiered`) or by how many terms
/// hold it first, with the rank of each class of variable breaking ties.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Strategy {
    tiered: bool,
    /// Rank (lower first) of: velocities and inputs, coordinates, parameters, sin/cos,
    /// inverses, ratios.
    order: [u32; 6],
}

impl Strategy {
    /// The orders tried; the cheapest result wins. Ratios and sin/cos late keeps the
    /// remaining coefficient polynomials univariate, which the root factoring shares.
    const CANDIDATES: [Strategy; 4] = [
        Strategy {
            tiered: true,
            order: [1, 2, 3, 4, 5, 6],
        },
        Strategy {
            tiered: true,
            order: [1, 3, 2, 4, 5, 6],
        },
        Strategy {
            tiered: true,
            order: [2, 3, 1, 4, 5, 6],
        },
        Strategy {
            tiered: false,
            order: [1, 2, 3, 4, 5, 6],
        },
    ];
}

/// Which constant a polynomial is divided by before it is built (and shared): the choice decides
/// how many coefficients become one and cost no multiplication.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Norm {
    /// The first coefficient in canonical order.
    Lead,
    /// The rational content (gcd of the coefficients), with the first one's sign.
    Content,
    /// The most frequent coefficient magnitude, with the first one's sign.
    Mode,
}

impl Norm {
    /// The divisor of `p`, or `None` to use the first coefficient.
    fn factor(&self, p: &Poly) -> Option<Rational> {
        let first = &p.first()?.1;
        let signed = |c: Rational| if first.is_negative() { -&c } else { c };
        match self {
            Norm::Lead => None,
            Norm::Content => {
                let (mut num, mut den) = (0i64, 1i64);
                for (_, c) in p {
                    let Rational::Small(n, d) = c else {
                        return None;
                    };
                    num = gcd(num, *n);
                    den = den.checked_mul(*d / gcd(den, *d))?;
                }
                Rational::new(num, den).map(signed)
            }
            Norm::Mode => {
                let mut counts: BTreeMap<Rational, usize> = BTreeMap::new();
                for (_, c) in p {
                    *counts.entry(c.abs()).or_insert(0) += 1;
                }
                let best = counts
                    .iter()
                    .max_by_key(|(_, n)| **n)
                    .map(|(c, _)| c.clone())?;
                Some(signed(best))
            }
        }
    }
}

/// A shared variable of the rewritten polynomials.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Var {
    Input(usize),
    Sin(usize),
    Cos(usize),
    /// `1 / input`.
    Inv(usize),
    /// `numerator / denominator`.
    Ratio(usize, usize),
}

type Mono = Vec<(usize, u32)>;
type Poly = Vec<(Mono, Rational)>;

/// A built subexpression: zero, a constant, or a sum of nodes times exact scales.
#[derive(Clone, Debug, PartialEq)]
enum Value {
    Zero,
    Const(Rational),
    /// `sum of scale * node`, scales never zero, not yet added up.
    Sum(Vec<(usize, Rational)>),
}

struct Builder {
    nodes: Vec<Node>,
    index: HashMap<(u8, u64, u64), usize>,
    vars: Vec<Var>,
    var_ids: BTreeMap<Var, usize>,
    var_nodes: Vec<Option<usize>>,
    priority: Vec<u32>,
    pows: HashMap<(usize, u32), usize>,
    memo: HashMap<Poly, Value>,
    strategy: Strategy,
    factor_roots: bool,
    norm: Norm,
    inverse_used: Vec<bool>,
}

impl Builder {
    fn run(
        inputs: &[(String, InputClass)],
        exprs: &[Expr],
        strategy: Strategy,
        factor_roots: bool,
        norm: Norm,
    ) -> Result<Dag, CseError> {
        let index_of: HashMap<&str, usize> = inputs
            .iter()
            .enumerate()
            .map(|(i, (n, _))| (n.as_str(), i))
            .collect();
        let lookup = |name: &str| {
            index_of
                .get(name)
                .copied()
                .ok_or_else(|| CseError::UnknownSymbol { name: name.into() })
        };
        let ratios = choose_ratios(exprs, &lookup)?;
        let mut b = Builder {
            nodes: Vec::new(),
            index: HashMap::new(),
            vars: Vec::new(),
            var_ids: BTreeMap::new(),
            var_nodes: Vec::new(),
            priority: Vec::new(),
            pows: HashMap::new(),
            memo: HashMap::new(),
            strategy,
            factor_roots,
            norm,
            inverse_used: vec![false; inputs.len()],
        };
        let mut polys = Vec::with_capacity(exprs.len());
        for e in exprs {
            polys.push(b.rewrite(e, &ratios, &lookup)?);
        }
        b.priority = b.vars.iter().map(|v| rank(*v, inputs, strategy)).collect();
        let mut outputs = Vec::with_capacity(polys.len());
        for p in &polys {
            let v = b.build(p);
            outputs.push(b.materialize(v));
        }
        Ok(Dag::compact(b.nodes, outputs, inputs.len()))
    }

    /// Rewrites an expression as a polynomial in shared variables with non-negative exponents.
    fn rewrite(
        &mut self,
        e: &Expr,
        ratios: &BTreeMap<usize, usize>,
        lookup: &dyn Fn(&str) -> Result<usize, CseError>,
    ) -> Result<Poly, CseError> {
        let mut poly = Vec::with_capacity(e.len());
        for (mono, coef) in e.terms() {
            let mut powers: BTreeMap<Var, i64> = BTreeMap::new();
            for (atom, exp) in mono.factors() {
                let exp = i64::from(*exp);
                let var = match atom {
                    Atom::Symbol(n) => Var::Input(lookup(n)?),
                    Atom::Sin(n) | Atom::Cos(n) if exp < 0 => {
                        return Err(CseError::NegativeTrigPower {
                            atom: atom.to_string(),
                        })
                    }
                    Atom::Sin(n) => Var::Sin(lookup(n)?),
                    Atom::Cos(n) => Var::Cos(lookup(n)?),
                };
                *powers.entry(var).or_insert(0) += exp;
            }
            for (&den, &num) in ratios {
                let d = powers.get(&Var::Input(den)).copied().unwrap_or(0);
                let n = powers.get(&Var::Input(num)).copied().unwrap_or(0);
                let k = n.min(-d);
                if k > 0 {
                    powers.insert(Var::Input(den), d + k);
                    powers.insert(Var::Input(num), n - k);
                    powers.insert(Var::Ratio(num, den), k);
                }
            }
            let mut m: Mono = Vec::new();
            for (var, exp) in powers {
                let (var, exp) = match var {
                    Var::Input(i) if exp < 0 => {
                        self.inverse_used[i] = true;
                        (Var::Inv(i), -exp)
                    }
                    v => (v, exp),
                };
                if exp != 0 {
                    m.push((self.var(var), exp as u32));
                }
            }
            m.sort_unstable();
            poly.push((m, coef.clone()));
        }
        poly.sort();
        Ok(poly)
    }

    fn var(&mut self, v: Var) -> usize {
        if let Some(&i) = self.var_ids.get(&v) {
            return i;
        }
        let i = self.vars.len();
        self.vars.push(v);
        self.var_nodes.push(None);
        self.var_ids.insert(v, i);
        i
    }

    fn node(&mut self, n: Node) -> usize {
        let n = match n {
            Node::Add(a, b) if b < a => Node::Add(b, a),
            Node::Mul(a, b) if b < a => Node::Mul(b, a),
            n => n,
        };
        let key = n.key();
        if let Some(&i) = self.index.get(&key) {
            return i;
        }
        let i = self.nodes.len();
        self.nodes.push(n);
        self.index.insert(key, i);
        i
    }

    fn var_node(&mut self, v: usize) -> usize {
        if let Some(n) = self.var_nodes[v] {
            return n;
        }
        let n = match self.vars[v] {
            Var::Input(i) => self.node(Node::Input(i)),
            Var::Sin(i) => {
                let x = self.node(Node::Input(i));
                self.node(Node::Sin(x))
            }
            Var::Cos(i) => {
                let x = self.node(Node::Input(i));
                self.node(Node::Cos(x))
            }
            Var::Inv(i) => {
                let one = self.node(Node::Const(1.0));
                let x = self.node(Node::Input(i));
                self.node(Node::Div(one, x))
            }
            Var::Ratio(num, den) => {
                let x = self.node(Node::Input(num));
                if self.inverse_used[den] {
                    let inv = self.var(Var::Inv(den));
                    let inv = self.var_node(inv);
                    self.node(Node::Mul(x, inv))
                } else {
                    let y = self.node(Node::Input(den));
                    self.node(Node::Div(x, y))
                }
            }
        };
        self.var_nodes[v] = Some(n);
        n
    }

    /// `x^d` as a multiplication chain, reusing the next lower power when it exists.
    fn pow(&mut self, v: usize, d: u32) -> usize {
        if d == 1 {
            return self.var_node(v);
        }
        if let Some(&n) = self.pows.get(&(v, d)) {
            return n;
        }
        let n = if let Some(&lower) = self.pows.get(&(v, d - 1)) {
            let x = self.var_node(v);
            self.node(Node::Mul(lower, x))
        } else if d % 2 == 0 {
            let half = self.pow(v, d / 2);
            self.node(Node::Mul(half, half))
        } else {
            let lower = self.pow(v, d - 1);
            let x = self.var_node(v);
            self.node(Node::Mul(lower, x))
        };
        self.pows.insert((v, d), n);
        n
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
                            Value::Sum(t) if t.len() > 1 => Value::Sum(vec![self.collapse(t)]),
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
                let power = self.pow(v, e);
                value = self.mul(power, value);
            }
            return value;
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
        let power = self.pow(x, d);
        let product = self.mul(power, inner);
        let rest = self.build(&without);
        self.add(product, rest)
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
            value = self.mul_values(value, f);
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
        Some(self.mul_values(value, rest))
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

    fn constant(&mut self, c: &Rational) -> usize {
        self.node(Node::Const(c.to_f64()))
    }

    /// `node * value`.
    fn mul(&mut self, node: usize, v: Value) -> Value {
        match v {
            Value::Zero => Value::Zero,
            Value::Const(c) => Value::Sum(vec![(node, c)]),
            Value::Sum(terms) => {
                let (n, c) = self.collapse(terms);
                Value::Sum(vec![(self.node(Node::Mul(node, n)), c)])
            }
        }
    }

    fn mul_values(&mut self, a: Value, b: Value) -> Value {
        match (a, b) {
            (Value::Zero, _) | (_, Value::Zero) => Value::Zero,
            (Value::Const(x), Value::Const(y)) => Value::Const(&x * &y),
            (Value::Const(x), Value::Sum(t)) | (Value::Sum(t), Value::Const(x)) => {
                Value::Sum(t.into_iter().map(|(n, c)| (n, &c * &x)).collect())
            }
            (Value::Sum(s), Value::Sum(t)) => {
                let (m, x) = self.collapse(s);
                let (n, y) = self.collapse(t);
                Value::Sum(vec![(self.node(Node::Mul(m, n)), &x * &y)])
            }
        }
    }

    /// `a + b`, kept as a list of scaled nodes until a product or an output needs one node.
    fn add(&mut self, a: Value, b: Value) -> Value {
        let mut terms = Vec::new();
        for v in [a, b] {
            match v {
                Value::Zero => {}
                Value::Const(k) => terms.push((self.node(Node::Const(1.0)), k)),
                Value::Sum(t) => terms.extend(t),
            }
        }
        let mut merged: Vec<(usize, Rational)> = Vec::with_capacity(terms.len());
        for (n, c) in terms {
            match merged.iter_mut().find(|(m, _)| *m == n) {
                Some((_, k)) => *k = &*k + &c,
                None => merged.push((n, c)),
            }
        }
        merged.retain(|(_, c)| !c.is_zero());
        let one = self.node(Node::Const(1.0));
        match merged.as_slice() {
            [] => Value::Zero,
            [(n, c)] if *n == one => Value::Const(c.clone()),
            _ => Value::Sum(merged),
        }
    }

    /// One node and a scale for a sum of scaled nodes: the most frequent magnitude is factored
    /// out, so only the other terms cost a multiplication.
    fn collapse(&mut self, terms: Vec<(usize, Rational)>) -> (usize, Rational) {
        if let [(n, c)] = terms.as_slice() {
            return (*n, c.clone());
        }
        let mut counts: Vec<(Rational, usize)> = Vec::new();
        for (_, c) in &terms {
            let a = c.abs();
            match counts.iter_mut().find(|(k, _)| *k == a) {
                Some((_, n)) => *n += 1,
                None => counts.push((a, 1)),
            }
        }
        let mut scale = counts
            .iter()
            .fold(None::<&(Rational, usize)>, |best, e| match best {
                Some(b) if b.1 >= e.1 => Some(b),
                _ => Some(e),
            })
            .map_or(Rational::ONE, |(k, _)| k.clone());
        let positives = terms.iter().filter(|(_, c)| !c.is_negative()).count();
        if positives * 2 < terms.len() {
            scale = -&scale;
        }
        let Some(inv) = scale.recip() else {
            return (self.node(Node::Const(0.0)), Rational::ONE);
        };
        // Start from a term with a positive ratio so no negation is needed.
        let start = terms
            .iter()
            .position(|(_, c)| !(c * &inv).is_negative())
            .unwrap_or(0);
        let mut order: Vec<usize> = vec![start];
        order.extend((0..terms.len()).filter(|&i| i != start));
        let mut acc: Option<usize> = None;
        for i in order {
            let (n, c) = &terms[i];
            let ratio = c * &inv;
            let magnitude = ratio.abs();
            let term = if magnitude.is_one() {
                *n
            } else if self.nodes[*n] == Node::Const(1.0) {
                self.constant(&magnitude)
            } else {
                let k = self.constant(&magnitude);
                self.node(Node::Mul(k, *n))
            };
            acc = Some(match acc {
                None if ratio.is_negative() => self.node(Node::Neg(term)),
                None => term,
                Some(a) if ratio.is_negative() => self.node(Node::Sub(a, term)),
                Some(a) => self.node(Node::Add(a, term)),
            });
        }
        (acc.unwrap_or(0), scale)
    }

    fn materialize(&mut self, v: Value) -> usize {
        match v {
            Value::Zero => self.node(Node::Const(0.0)),
            Value::Const(c) => self.constant(&c),
            Value::Sum(terms) => {
                let (n, c) = self.collapse(terms);
                if c.is_one() {
                    n
                } else if (-&c).is_one() {
                    self.node(Node::Neg(n))
                } else {
                    let k = self.constant(&c);
                    self.node(Node::Mul(k, n))
                }
            }
        }
    }
}

/// `value * c`.
fn scale(v: Value, c: &Rational) -> Value {
    match v {
        Value::Zero => Value::Zero,
        Value::Const(k) => Value::Const(&k * c),
        Value::Sum(t) => Value::Sum(t.into_iter().map(|(n, k)| (n, &k * c)).collect()),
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
    let divisors = |n: u64| (1..=n).filter(move |d| n % d == 0);
    for q in divisors(an) {
        for p in divisors(a0) {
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

fn denominator(c: &Rational) -> Option<i64> {
    match c {
        Rational::Small(_, d) => Some(*d),
        Rational::Big(_) => None,
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a.abs()
    } else {
        gcd(b, a % b)
    }
}

/// For each symbol with negative powers, the symbol it most often divides (`u` for `l` in
/// `u^4 l^-4`), weighted by the power they share; only pairs that occur at least twice.
fn choose_ratios(
    exprs: &[Expr],
    lookup: &dyn Fn(&str) -> Result<usize, CseError>,
) -> Result<BTreeMap<usize, usize>, CseError> {
    let mut weight: BTreeMap<(usize, usize), i64> = BTreeMap::new();
    for e in exprs {
        for (mono, _) in e.terms() {
            let mut symbols = Vec::new();
            for (atom, exp) in mono.factors() {
                if let Atom::Symbol(n) = atom {
                    symbols.push((lookup(n)?, i64::from(*exp)));
                }
            }
            for &(den, d) in symbols.iter().filter(|(_, d)| *d < 0) {
                for &(num, n) in symbols.iter().filter(|(_, n)| *n > 0) {
                    *weight.entry((den, num)).or_insert(0) += n.min(-d);
                }
            }
        }
    }
    let mut best: BTreeMap<usize, (i64, usize)> = BTreeMap::new();
    for (&(den, num), &w) in &weight {
        if w >= 2 && best.get(&den).is_none_or(|&(bw, _)| w > bw) {
            best.insert(den, (w, num));
        }
    }
    Ok(best.into_iter().map(|(den, (_, num))| (den, num)).collect())
}

/// Rank of a variable (lower first) under a strategy's class order.
fn rank(v: Var, inputs: &[(String, InputClass)], strategy: Strategy) -> u32 {
    let class = |i: usize| inputs.get(i).map_or(InputClass::Parameter, |(_, c)| *c);
    let o = strategy.order;
    match v {
        Var::Input(i) => match class(i) {
            InputClass::Velocity | InputClass::Input => o[0],
            InputClass::Coordinate => o[1],
            InputClass::Parameter => o[2],
        },
        Var::Sin(_) | Var::Cos(_) => o[3],
        Var::Inv(_) => o[4],
        Var::Ratio(..) => o[5],
    }
}
