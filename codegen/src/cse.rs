//! Common-subexpression elimination: every output of a model into one hash-consed DAG.
//!
//! The DAG is a flat list of nodes whose children are earlier indices (a topological order by
//! construction), so it is emitted as straight-line code in the same order and interpreted by a
//! single loop. Polynomials are first rewritten in shared variables: negative powers of a
//! parameter become powers of its inverse, and the most frequent pairing `u^j l^-k` becomes powers
//! of the ratio `u/l`. Each polynomial is then factored recursively by the variable that occurs in
//! most of its terms (multivariate Horner, `p = x^d p1 + p0`), and integer powers are built as
//! multiplication chains shared by every output. Maps are only looked up, never iterated, so the
//! result is deterministic.

use std::collections::{BTreeMap, HashMap};
use std::fmt;

use crate::mechanics::EquationsOfMotion;
use crate::poly::{Atom, Expr};
use crate::rational::Rational;

/// One operation of the DAG; children are indices of earlier nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Node {
    /// The input at this index of the input vector.
    Input(usize),
    /// A constant, the nearest `f64` to an exact rational.
    Const(f64),
    /// `a + b`.
    Add(usize, usize),
    /// `a - b`.
    Sub(usize, usize),
    /// `a * b`.
    Mul(usize, usize),
    /// `a / b`.
    Div(usize, usize),
    /// `-a`.
    Neg(usize),
    /// `sin(a)`.
    Sin(usize),
    /// `cos(a)`.
    Cos(usize),
}

impl Node {
    /// The nodes this one reads.
    pub fn children(&self) -> impl Iterator<Item = usize> {
        let (a, b) = match *self {
            Node::Input(_) | Node::Const(_) => (None, None),
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) => (Some(a), None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                (Some(a), Some(b))
            }
        };
        a.into_iter().chain(b)
    }

    /// True for nodes that cost an operation (not inputs or constants).
    pub fn is_operation(&self) -> bool {
        !matches!(self, Node::Input(_) | Node::Const(_))
    }

    fn key(&self) -> (u8, u64, u64) {
        match *self {
            Node::Input(i) => (0, i as u64, 0),
            Node::Const(c) => (1, c.to_bits(), 0),
            Node::Add(a, b) => (2, a as u64, b as u64),
            Node::Sub(a, b) => (3, a as u64, b as u64),
            Node::Mul(a, b) => (4, a as u64, b as u64),
            Node::Div(a, b) => (5, a as u64, b as u64),
            Node::Neg(a) => (6, a as u64, 0),
            Node::Sin(a) => (7, a as u64, 0),
            Node::Cos(a) => (8, a as u64, 0),
        }
    }
}

/// The arithmetic a DAG performs per evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions, subtractions and negations.
    pub adds: usize,
    /// Multiplications.
    pub muls: usize,
    /// Divisions.
    pub divs: usize,
    /// Calls of `sin` and `cos`.
    pub calls: usize,
}

impl OpCount {
    /// All operations together.
    pub fn total(&self) -> usize {
        self.adds + self.muls + self.divs + self.calls
    }
}

impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} operations: {} adds, {} multiplies, {} divides, {} calls",
            self.total(),
            self.adds,
            self.muls,
            self.divs,
            self.calls
        )
    }
}

/// Why expressions could not be turned into a DAG.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CseError {
    /// An expression mentions a symbol that is not among the inputs; usually a spatial variable
    /// left over from an integral, or an input list that misses a parameter.
    #[error("symbol `{name}` is not an input of the kernel")]
    UnknownSymbol {
        /// The symbol.
        name: String,
    },
    /// `1/sin(x)` and the like have no polynomial form the emitter supports.
    #[error("negative power of `{atom}` is not supported")]
    NegativeTrigPower {
        /// The atom, e.g. `sin(theta)`.
        atom: String,
    },
    /// The input or output buffer given to [`Dag::eval`] has the wrong length.
    #[error("`{buffer}` has length {got}, the kernel needs {expected}")]
    BufferLength {
        /// Which buffer: `inputs`, `scratch` or `out`.
        buffer: &'static str,
        /// The length the DAG needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
}

/// A straight-line program: nodes in topological order and the nodes that are outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Dag {
    nodes: Vec<Node>,
    outputs: Vec<usize>,
    inputs: usize,
}

impl Dag {
    /// Builds one DAG for all `exprs` at once over the named inputs; output `k` is `exprs[k]`.
    /// Several factoring orders are tried and the one with the fewest operations is kept.
    pub fn build(inputs: &[(String, InputClass)], exprs: &[Expr]) -> Result<Dag, CseError> {
        let mut best: Option<Dag> = None;
        for strategy in Strategy::CANDIDATES {
            for (roots, norm) in [true, false]
                .into_iter()
                .flat_map(|r| [Norm::Lead, Norm::Content, Norm::Mode].map(|n| (r, n)))
            {
                let dag = Builder::run(inputs, exprs, strategy, roots, norm)?;
                if best
                    .as_ref()
                    .is_none_or(|b| dag.op_count().total() < b.op_count().total())
                {
                    best = Some(dag);
                }
            }
        }
        // CANDIDATES is not empty, so `best` is set; an empty DAG is the harmless fallback.
        let best = best.unwrap_or(Dag {
            nodes: Vec::new(),
            outputs: Vec::new(),
            inputs: inputs.len(),
        });
        Ok(best)
    }

    /// The nodes in evaluation order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node of each output.
    pub fn outputs(&self) -> &[usize] {
        &self.outputs
    }

    /// How many inputs the DAG reads.
    pub fn input_len(&self) -> usize {
        self.inputs
    }

    /// The scratch length [`Dag::eval`] needs: one slot per node.
    pub fn scratch_len(&self) -> usize {
        self.nodes.len()
    }

    /// Nodes that cost an operation, each one temporary of the emitted code.
    pub fn temporaries(&self) -> usize {
        self.nodes.iter().filter(|n| n.is_operation()).count()
    }

    /// The operations one evaluation performs.
    pub fn op_count(&self) -> OpCount {
        let mut c = OpCount::default();
        for n in &self.nodes {
            match n {
                Node::Add(..) | Node::Sub(..) | Node::Neg(_) => c.adds += 1,
                Node::Mul(..) => c.muls += 1,
                Node::Div(..) => c.divs += 1,
                Node::Sin(_) | Node::Cos(_) => c.calls += 1,
                Node::Input(_) | Node::Const(_) => {}
            }
        }
        c
    }

    /// Interprets the DAG without allocating: `scratch` holds one value per node
    /// ([`Dag::scratch_len`]), `out` one per output.
    pub fn eval(
        &self,
        inputs: &[f64],
        scratch: &mut [f64],
        out: &mut [f64],
    ) -> Result<(), CseError> {
        let check = |buffer, expected, got| {
            if expected == got || (buffer == "scratch" && got > expected) {
                Ok(())
            } else {
                Err(CseError::BufferLength {
                    buffer,
                    expected,
                    got,
                })
            }
        };
        check("inputs", self.inputs, inputs.len())?;
        check("scratch", self.nodes.len(), scratch.len())?;
        check("out", self.outputs.len(), out.len())?;
        // Children are earlier nodes and inputs are in range by construction, so the
        // indexing below cannot go out of bounds once the lengths are checked.
        for (i, node) in self.nodes.iter().enumerate() {
            let v = match *node {
                Node::Input(k) => inputs[k],
                Node::Const(c) => c,
                Node::Add(a, b) => scratch[a] + scratch[b],
                Node::Sub(a, b) => scratch[a] - scratch[b],
                Node::Mul(a, b) => scratch[a] * scratch[b],
                Node::Div(a, b) => scratch[a] / scratch[b],
                Node::Neg(a) => -scratch[a],
                Node::Sin(a) => scratch[a].sin(),
                Node::Cos(a) => scratch[a].cos(),
            };
            scratch[i] = v;
        }
        for (o, &n) in out.iter_mut().zip(&self.outputs) {
            *o = scratch[n];
        }
        Ok(())
    }

    /// Keeps only the nodes some output needs, renumbered in the same order.
    fn compact(nodes: Vec<Node>, outputs: Vec<usize>, inputs: usize) -> Dag {
        let mut live = vec![false; nodes.len()];
        for &o in &outputs {
            live[o] = true;
        }
        for i in (0..nodes.len()).rev() {
            if live[i] {
                for c in nodes[i].children() {
                    live[c] = true;
                }
            }
        }
        let mut map = vec![usize::MAX; nodes.len()];
        let mut kept = Vec::new();
        for (i, node) in nodes.iter().enumerate() {
            if live[i] {
                map[i] = kept.len();
                let m = |a: usize| map[a];
                kept.push(match *node {
                    Node::Add(a, b) => Node::Add(m(a), m(b)),
                    Node::Sub(a, b) => Node::Sub(m(a), m(b)),
                    Node::Mul(a, b) => Node::Mul(m(a), m(b)),
                    Node::Div(a, b) => Node::Div(m(a), m(b)),
                    Node::Neg(a) => Node::Neg(m(a)),
                    Node::Sin(a) => Node::Sin(m(a)),
                    Node::Cos(a) => Node::Cos(m(a)),
                    leaf => leaf,
                });
            }
        }
        Dag {
            nodes: kept,
            outputs: outputs.iter().map(|&o| map[o]).collect(),
            inputs,
        }
    }
}

/// What an input of a kernel is; it decides the factoring order on ties.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputClass {
    /// A model parameter.
    Parameter,
    /// A generalized coordinate.
    Coordinate,
    /// A generalized velocity `<coord>_dot`.
    Velocity,
    /// An external input (force or torque).
    Input,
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

/// Where one output of a [`Kernel`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// `M[i][j]`, upper triangle only (`i <= j`); the lower one is its mirror.
    Mass(usize, usize),
    /// `K[i][j]`, upper triangle only.
    Stiffness(usize, usize),
    /// `r[i]`.
    Rhs(usize),
    /// Kinetic energy.
    Kinetic,
    /// Potential energy.
    Potential,
    /// The named output at this index.
    Output(usize),
    /// The generalized force `Q[i]` of the inputs and `force` items.
    Force(usize),
}

/// A DAG together with what its inputs and outputs mean.
#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// Input names and classes, in input-vector order.
    pub inputs: Vec<(String, InputClass)>,
    /// The meaning of each DAG output.
    pub slots: Vec<Slot>,
    /// The program.
    pub dag: Dag,
}

impl Kernel {
    /// The input vector of the fused kernel: parameters, coordinates, velocities, inputs.
    pub fn state_inputs(eom: &EquationsOfMotion) -> Vec<(String, InputClass)> {
        let mut v: Vec<(String, InputClass)> = Vec::new();
        v.extend(
            eom.parameter_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Parameter)),
        );
        v.extend(
            eom.coordinate_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Coordinate)),
        );
        v.extend(
            eom.time_coordinates()
                .into_iter()
                .map(|c| (c.velocity.to_string(), InputClass::Velocity)),
        );
        v.extend(
            eom.input_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Input)),
        );
        v
    }

    /// M (upper triangle), K (upper triangle), r, T, V and the named outputs, sharing one DAG.
    pub fn fused(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Stiffness(i, j));
                exprs.push(eom.stiffness[i][j].clone());
            }
        }
        for i in 0..n {
            slots.push(Slot::Rhs(i));
            exprs.push(eom.rhs[i].clone());
        }
        slots.push(Slot::Kinetic);
        exprs.push(eom.kinetic.clone());
        slots.push(Slot::Potential);
        exprs.push(eom.potential.clone());
        for (k, (_, e)) in eom.outputs.iter().enumerate() {
            slots.push(Slot::Output(k));
            exprs.push(e.clone());
        }
        Kernel::new(Kernel::state_inputs(eom), slots, &exprs)
    }

    /// M (upper triangle) and r, what an integrator needs per step besides the constant K.
    pub fn mass_rhs(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        for i in 0..n {
            slots.push(Slot::Rhs(i));
            exprs.push(eom.rhs[i].clone());
        }
        Kernel::new(Kernel::state_inputs(eom), slots, &exprs)
    }

    /// M alone (upper triangle), over the parameters and coordinates only.
    pub fn mass(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let inputs: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .collect();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        Kernel::new(inputs, slots, &exprs)
    }

    /// The generalized forces Q, over the full state and the inputs.
    pub fn forces(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let slots = (0..eom.forces.len()).map(Slot::Force).collect();
        Kernel::new(Kernel::state_inputs(eom), slots, &eom.forces)
    }

    fn new(
        inputs: Vec<(String, InputClass)>,
        slots: Vec<Slot>,
        exprs: &[Expr],
    ) -> Result<Kernel, CseError> {
        let dag = Dag::build(&inputs, exprs)?;
        Ok(Kernel { inputs, slots, dag })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXACT: &str = include_str!("../../model/beam_particle.flex");

    /// A small deterministic generator (xorshift), so failures reproduce.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn exprs_of(eom: &EquationsOfMotion) -> Vec<Expr> {
        let mut v: Vec<Expr> = eom.mass.iter().flatten().cloned().collect();
        v.extend(eom.rhs.iter().cloned());
        v.push(eom.kinetic.clone());
        v.push(eom.potential.clone());
        v
    }

    #[test]
    fn dag_agrees_with_the_polynomials() {
        let eom = EquationsOfMotion::from_source(EXACT).expect("model derives");
        let inputs = Kernel::state_inputs(&eom);
        let exprs = exprs_of(&eom);
        let dag = Dag::build(&inputs, &exprs).expect("dag builds");
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut scratch = vec![0.0; dag.scratch_len()];
        let mut out = vec![0.0; exprs.len()];
        for _ in 0..50 {
            let x: Vec<f64> = inputs.iter().map(|_| 0.5 + rng.next()).collect();
            dag.eval(&x, &mut scratch, &mut out).expect("lengths match");
            let env = |name: &str| inputs.iter().position(|(n, _)| n == name).map(|i| x[i]);
            for (e, got) in exprs.iter().zip(&out) {
                // Sum of absolute term values: the scale rounding errors are relative to.
                let scale: f64 = e
                    .terms()
                    .map(|(m, c)| {
                        (Expr::monomial(m.clone(), c.clone())
                            .eval(&env)
                            .unwrap_or(f64::NAN))
                        .abs()
                    })
                    .sum();
                let want = e.eval(&env).expect("all symbols bound");
                assert!(
                    (got - want).abs() <= 1e-13 * scale.max(1e-300),
                    "{e}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn upper_mass_and_rhs_need_at_most_350_operations() {
        let eom = EquationsOfMotion::from_source(EXACT).expect("model derives");
        let kernel = Kernel::mass_rhs(&eom).expect("kernel builds");
        let count = kernel.dag.op_count();
        assert!(count.total() <= 350, "{count}");
    }

    #[test]
    fn wrong_buffer_lengths_are_errors() {
        let inputs = vec![("x".to_string(), InputClass::Coordinate)];
        let dag = Dag::build(&inputs, &[Expr::symbol("x")]).expect("dag builds");
        let err = dag.eval(&[], &mut [0.0; 4], &mut [0.0]).unwrap_err();
        assert!(matches!(
            err,
            CseError::BufferLength {
                buffer: "inputs",
                ..
            }
        ));
        let err = Dag::build(&inputs, &[Expr::symbol("y")]).unwrap_err();
        assert_eq!(err.to_string(), "symbol `y` is not an input of the kernel");
    }
}
