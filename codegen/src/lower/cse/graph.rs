//! The hash-consed node table the factoring builds into, the shared variables it names, and
//! sums of scaled nodes that stay unadded until a product or an output needs them as one node.

use std::collections::BTreeMap;

use crate::algebra::fast_hash::FastMap;

use crate::algebra::rational::Rational;
use crate::lower::dag::{Node, NodeTable};

/// A shared variable of the rewritten polynomials.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(super) enum Var {
    Input(usize),
    Sin(usize),
    Cos(usize),
    /// `1 / input`.
    Inv(usize),
    /// `numerator / denominator`.
    Ratio(usize, usize),
}

/// A built subexpression: zero, a constant, or a sum of nodes times exact scales.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Value {
    Zero,
    Const(Rational),
    /// `sum of scale * node`, scales never zero, not yet added up.
    Sum(Vec<(usize, Rational)>),
}

/// Nodes so far, each stored once, and the shared variables and powers built from them.
#[derive(Default)]
pub(super) struct Graph {
    pub(super) nodes: NodeTable,
    vars: Vec<Var>,
    var_ids: BTreeMap<Var, usize>,
    var_nodes: Vec<Option<usize>>,
    pows: FastMap<(usize, u32), usize>,
    /// Inputs whose inverse some term uses, so that ratios reuse it.
    pub(super) inverse_used: Vec<bool>,
    /// The number of inputs; a variable index past them is a definition's.
    inputs: usize,
    /// The node of each definition, once built.
    pub(super) defined: Vec<Option<usize>>,
    /// The exact rational of each constant node made from one (the first, should two round to
    /// the same `f64`).
    exact: FastMap<usize, Rational>,
}

impl Graph {
    /// An empty table over `inputs` inputs and `definitions` definitions, which read as the
    /// inputs numbered after them.
    pub(super) fn new(inputs: usize, definitions: usize) -> Graph {
        Graph {
            inverse_used: vec![false; inputs + definitions],
            inputs,
            defined: vec![None; definitions],
            ..Graph::default()
        }
    }

    /// The node of input `i`, or of definition `i - inputs` (built before anything reads it).
    fn input(&mut self, i: usize) -> usize {
        match i.checked_sub(self.inputs) {
            None => self.node(Node::Input(i)),
            Some(k) => match self.defined[k] {
                Some(n) => n,
                None => self.node(Node::Const(f64::NAN)),
            },
        }
    }

    /// The shared variables in order of first use.
    pub(super) fn vars(&self) -> &[Var] {
        &self.vars
    }

    pub(super) fn var(&mut self, v: Var) -> usize {
        if let Some(&i) = self.var_ids.get(&v) {
            return i;
        }
        let i = self.vars.len();
        self.vars.push(v);
        self.var_nodes.push(None);
        self.var_ids.insert(v, i);
        i
    }

    pub(super) fn node(&mut self, n: Node) -> usize {
        self.nodes.push(n).0
    }

    pub(super) fn var_node(&mut self, v: usize) -> usize {
        if let Some(n) = self.var_nodes[v] {
            return n;
        }
        let n = match self.vars[v] {
            Var::Input(i) => self.input(i),
            Var::Sin(i) => {
                let x = self.input(i);
                self.node(Node::Sin(x))
            }
            Var::Cos(i) => {
                let x = self.input(i);
                self.node(Node::Cos(x))
            }
            Var::Inv(i) => {
                let one = self.node(Node::Const(1.0));
                let x = self.input(i);
                self.node(Node::Div(one, x))
            }
            Var::Ratio(num, den) => {
                let x = self.input(num);
                if self.inverse_used[den] {
                    let inv = self.var(Var::Inv(den));
                    let inv = self.var_node(inv);
                    self.node(Node::Mul(x, inv))
                } else {
                    let y = self.input(den);
                    self.node(Node::Div(x, y))
                }
            }
        };
        self.var_nodes[v] = Some(n);
        n
    }

    /// `x^d` as a multiplication chain, reusing the next lower power when it exists.
    pub(super) fn pow(&mut self, v: usize, d: u32) -> usize {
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

    pub(super) fn constant(&mut self, c: &Rational) -> usize {
        let n = self.node(Node::Const(c.to_f64()));
        self.exact.entry(n).or_insert_with(|| c.clone());
        n
    }

    /// The exact value of a constant node: the rational it was made from, the negation of one
    /// for a negated constant, or the `f64` itself when it is a small dyadic (1, 0, 1/2).
    pub(super) fn exact_constant(&self, n: usize) -> Option<Rational> {
        let Node::Const(v) = self.nodes[n] else {
            return None;
        };
        if let Some(c) = self.exact.get(&n) {
            return Some(c.clone());
        }
        let negated = self
            .nodes
            .find(Node::Const(-v))
            .and_then(|m| self.exact.get(&m));
        if let Some(c) = negated {
            return Some(-c);
        }
        match Rational::from_f64(v)? {
            small @ Rational::Small(..) => Some(small),
            Rational::Big(_) => None,
        }
    }

    /// `node * value`.
    pub(super) fn mul(&mut self, node: usize, v: Value) -> Value {
        match v {
            Value::Zero => Value::Zero,
            Value::Const(c) => Value::Sum(vec![(node, c)]),
            Value::Sum(terms) => {
                let (n, c) = self.collapse(terms);
                Value::Sum(vec![(self.node(Node::Mul(node, n)), c)])
            }
        }
    }

    pub(super) fn mul_values(&mut self, a: Value, b: Value) -> Value {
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
    pub(super) fn add(&mut self, a: Value, b: Value) -> Value {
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
    pub(super) fn collapse(&mut self, terms: Vec<(usize, Rational)>) -> (usize, Rational) {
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

    pub(super) fn materialize(&mut self, v: Value) -> usize {
        match v {
            Value::Zero => self.node(Node::Const(0.0)),
            Value::Const(c) => self.constant(&c),
            Value::Sum(terms) => {
                let (n, c) = self.collapse(terms);
                if c.is_one() {
                    n
                } else if (-&c).is_one() {
                    // A negated difference is the difference the other way round, a negated
                    // multiple the opposite multiple: exact, and one operation fewer.
                    match self.nodes[n] {
                        Node::Sub(a, b) => self.node(Node::Sub(b, a)),
                        Node::Neg(a) => a,
                        Node::Mul(a, b) => match (self.nodes[a], self.nodes[b]) {
                            (Node::Const(v), _) => {
                                let k = self.node(Node::Const(-v));
                                self.node(Node::Mul(k, b))
                            }
                            (_, Node::Const(v)) => {
                                let k = self.node(Node::Const(-v));
                                self.node(Node::Mul(a, k))
                            }
                            _ => self.node(Node::Neg(n)),
                        },
                        _ => self.node(Node::Neg(n)),
                    }
                } else {
                    let k = self.constant(&c);
                    self.node(Node::Mul(k, n))
                }
            }
        }
    }
}

/// `value * c`.
pub(super) fn scale(v: Value, c: &Rational) -> Value {
    match v {
        Value::Zero => Value::Zero,
        Value::Const(k) => Value::Const(&k * c),
        Value::Sum(t) => Value::Sum(t.into_iter().map(|(n, k)| (n, &k * c)).collect()),
    }
}
