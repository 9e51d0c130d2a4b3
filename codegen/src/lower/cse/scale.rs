//! Constant factors pushed through the nodes that only one other node reads.
//!
//! The factoring divides every polynomial by a constant before sharing it, so a sum often
//! reaches an output as `c1 * (c2 * (c3 * a - b) - d)`: three multiplications where
//! `(c1 c2 c3) a - (c1 c2) b - c1 d` needs them only where the product is not one, and where
//! `c1 c2 c3` is often exactly one. This pass computes, for every node read once, the cheapest
//! way to build `c * node` for the constants that reach it (multiplying on top, folding into a
//! constant factor, dropping a negation, passing it into one factor of a product, or into both
//! sides of a sum with the sign moved into the addition), and rebuilds the outputs and every
//! shared node that way when it saves operations. Constants are combined exactly, as rationals,
//! and rounded once.

use crate::algebra::rational::Rational;
use crate::lower::dag::Node;

use super::graph::Graph;
use crate::algebra::fast_hash::FastMap;

/// The longest chain of nodes read once that the pass walks (see [`push_constants`]).
const MAX_DEPTH: u32 = 400;

/// How `c * node` is built.
#[derive(Clone, Debug)]
enum Plan {
    /// The node as it is, times `c` on top (a negation for -1, nothing for 1).
    Top,
    /// A new constant `c * k`.
    Constant(Rational),
    /// `k * x` as `x` at `c k`.
    Fold(usize, Rational),
    /// `-x` as `x` at `-c`.
    Unneg(usize),
    /// A product with `c` passed into its first (or second) factor.
    Factor { first: bool },
    /// `c * node` built as `-(-c * node)`.
    Negate,
    /// A sum or difference rebuilt from its sides at `ca` and `cb`, subtracting the second
    /// (`subtract`) or adding it, with the sides swapped when `swap`.
    Sides {
        ca: Rational,
        cb: Rational,
        subtract: bool,
        swap: bool,
    },
}

/// Rewrites the outputs (and the shared nodes they read) with constants pushed down; returns
/// the new outputs. Nodes are appended to the graph; those no longer read are dropped later by
/// [`crate::lower::dag::Dag::compact`].
pub(super) fn push_constants(graph: &mut Graph, outputs: &[usize]) -> Vec<usize> {
    let n = graph.nodes.len();
    let mut live = vec![false; n];
    let mut uses = vec![0u32; n];
    // An output counts as read twice: it is built as it is, whoever else reads it.
    for &o in outputs {
        live[o] = true;
        uses[o] += 2;
    }
    for i in (0..n).rev() {
        if live[i] {
            for c in graph.nodes[i].children() {
                live[c] = true;
                uses[c] += 1;
            }
        }
    }
    // The plans recurse along chains of nodes read once; a chain deeper than this (a sum of
    // thousands of terms) is left as it is, so that no thread's stack is at risk.
    let mut depth = vec![0u32; n];
    for i in 0..n {
        if live[i] {
            let below = graph.nodes[i]
                .children()
                .filter(|&c| uses[c] == 1)
                .map(|c| depth[c])
                .max()
                .unwrap_or(0);
            depth[i] = below + 1;
        }
    }
    if depth.iter().any(|&d| d > MAX_DEPTH) {
        return outputs.to_vec();
    }
    let mut pass = Pass {
        uses,
        memo: FastMap::default(),
        map: vec![usize::MAX; n],
    };
    // Shared nodes (read twice or more, or outputs) in order, each rebuilt at scale one.
    for (i, _) in live.iter().enumerate().filter(|(_, l)| **l) {
        if pass.uses[i] != 1 {
            let new = pass.build(graph, i, &Rational::ONE);
            pass.map[i] = new;
        }
    }
    outputs.iter().map(|&o| pass.map[o]).collect()
}

struct Pass {
    uses: Vec<u32>,
    /// The cheapest plan and its cost for `(node, c)`, the node read once.
    memo: FastMap<(usize, Rational), (u32, Plan)>,
    /// The rebuilt node of each shared node.
    map: Vec<usize>,
}

impl Pass {
    fn shared(&self, n: usize) -> bool {
        self.uses[n] != 1
    }

    /// The cost of a child at scale `c`: a shared child is already built (a multiplication
    /// unless `c` is one), a child read once by its plan.
    fn child_cost(&mut self, graph: &Graph, n: usize, c: &Rational) -> u32 {
        if self.shared(n) {
            u32::from(!c.is_one())
        } else {
            self.cost(graph, n, c).0
        }
    }

    /// The ops a child costs at scale one: nothing when shared.
    fn base(&mut self, graph: &Graph, n: usize) -> u32 {
        self.child_cost(graph, n, &Rational::ONE)
    }

    /// The cheapest plan for `c * n` and its ops.
    fn cost(&mut self, graph: &Graph, n: usize, c: &Rational) -> (u32, Plan) {
        let key = (n, c.clone());
        if let Some(v) = self.memo.get(&key) {
            return v.clone();
        }
        let direct = self.raw(graph, n, c);
        let negated = self.raw(graph, n, &-c).0 + 1;
        let best = if negated < direct.0 {
            (negated, Plan::Negate)
        } else {
            direct
        };
        self.memo.insert(key, best.clone());
        best
    }

    /// The cheapest plan for `c * n` without negating the whole.
    fn raw(&mut self, graph: &Graph, n: usize, c: &Rational) -> (u32, Plan) {
        let node = graph.nodes[n];
        let mut rebuilt = u32::from(!matches!(node, Node::Input(_) | Node::Const(_)));
        for child in node.children() {
            rebuilt += self.base(graph, child);
        }
        let top = (rebuilt + u32::from(!c.is_one()), Plan::Top);
        let mut best = top;
        let mut consider = |cand: (u32, Plan)| {
            if cand.0 < best.0 {
                best = cand;
            }
        };
        match node {
            Node::Const(_) => {
                if let Some(k) = graph.exact_constant(n) {
                    consider((0, Plan::Constant(c * &k)));
                }
            }
            Node::Mul(a, b) => {
                let constant = [(a, b), (b, a)]
                    .into_iter()
                    .find_map(|(k, x)| graph.exact_constant(k).map(|k| (k, x)));
                if let Some((k, x)) = constant {
                    let ck = c * &k;
                    consider((self.child_cost(graph, x, &ck), Plan::Fold(x, ck)));
                } else {
                    let first = 1 + self.child_cost(graph, a, c) + self.base(graph, b);
                    consider((first, Plan::Factor { first: true }));
                    let second = 1 + self.base(graph, a) + self.child_cost(graph, b, c);
                    consider((second, Plan::Factor { first: false }));
                }
            }
            Node::Div(a, b) => {
                let first = 1 + self.child_cost(graph, a, c) + self.base(graph, b);
                consider((first, Plan::Factor { first: true }));
            }
            Node::Neg(a) => {
                let neg = -c;
                consider((self.child_cost(graph, a, &neg), Plan::Unneg(a)));
            }
            Node::Add(a, b) | Node::Sub(a, b) => {
                let neg = -c;
                // c (a + s b) with s = +1 (Add) or -1 (Sub): the sides at c and s c.
                let cb = if matches!(node, Node::Add(..)) {
                    c.clone()
                } else {
                    neg.clone()
                };
                let minus_cb = -&cb;
                // a@c + b@cb, a@c - b@(-cb), b@cb - a@(-c).
                let options = [
                    (c.clone(), cb.clone(), false, false),
                    (c.clone(), minus_cb, true, false),
                    (neg, cb, true, true),
                ];
                for (ca, cb, subtract, swap) in options {
                    let cost = 1 + self.child_cost(graph, a, &ca) + self.child_cost(graph, b, &cb);
                    consider((
                        cost,
                        Plan::Sides {
                            ca,
                            cb,
                            subtract,
                            swap,
                        },
                    ));
                }
            }
            Node::Input(_) | Node::Sin(_) | Node::Cos(_) => {}
        }
        best
    }

    /// Builds `c * n` by its plan (a shared `n` from its rebuilt node).
    fn build(&mut self, graph: &mut Graph, n: usize, c: &Rational) -> usize {
        if self.shared(n) && self.map[n] != usize::MAX {
            let built = self.map[n];
            return times(graph, built, c);
        }
        let (_, plan) = self.cost(graph, n, c);
        self.build_by(graph, n, c, plan)
    }

    /// Builds `c * n` by `plan`.
    fn build_by(&mut self, graph: &mut Graph, n: usize, c: &Rational, plan: Plan) -> usize {
        match plan {
            Plan::Top => {
                let node = graph.nodes[n];
                let rebuilt = self.rebuild_children(graph, node);
                let r = graph.node(rebuilt);
                times(graph, r, c)
            }
            Plan::Constant(k) => graph.constant(&k),
            Plan::Fold(x, ck) => self.build(graph, x, &ck),
            Plan::Unneg(a) => self.build(graph, a, &-c),
            Plan::Negate => {
                // The plan of `-c * n` that does not negate the whole, negated once.
                let minus = -c;
                let (_, plan) = self.raw(graph, n, &minus);
                let inner = self.build_by(graph, n, &minus, plan);
                graph.node(Node::Neg(inner))
            }
            Plan::Factor { first } => {
                let node = graph.nodes[n];
                let (a, b) = match node {
                    Node::Mul(a, b) | Node::Div(a, b) => (a, b),
                    _ => unreachable!("a factor plan is made for products and quotients only"),
                };
                let one = Rational::ONE;
                let (ca, cb) = if first { (c, &one) } else { (&one, c) };
                let a = self.build(graph, a, ca);
                let b = self.build(graph, b, cb);
                match node {
                    Node::Div(..) => graph.node(Node::Div(a, b)),
                    _ => graph.node(Node::Mul(a, b)),
                }
            }
            Plan::Sides {
                ca,
                cb,
                subtract,
                swap,
            } => {
                let (a, b) = match graph.nodes[n] {
                    Node::Add(a, b) | Node::Sub(a, b) => (a, b),
                    _ => unreachable!("a sides plan is made for sums and differences only"),
                };
                let a = self.build(graph, a, &ca);
                let b = self.build(graph, b, &cb);
                let (x, y) = if swap { (b, a) } else { (a, b) };
                if subtract {
                    graph.node(Node::Sub(x, y))
                } else {
                    graph.node(Node::Add(x, y))
                }
            }
        }
    }

    /// The node with each child replaced by its rebuilt form at scale one.
    fn rebuild_children(&mut self, graph: &mut Graph, node: Node) -> Node {
        let one = Rational::ONE;
        let mut m = |g: &mut Graph, a: usize| self.build(g, a, &one);
        match node {
            Node::Add(a, b) => Node::Add(m(graph, a), m(graph, b)),
            Node::Sub(a, b) => Node::Sub(m(graph, a), m(graph, b)),
            Node::Mul(a, b) => Node::Mul(m(graph, a), m(graph, b)),
            Node::Div(a, b) => Node::Div(m(graph, a), m(graph, b)),
            Node::Neg(a) => Node::Neg(m(graph, a)),
            Node::Sin(a) => Node::Sin(m(graph, a)),
            Node::Cos(a) => Node::Cos(m(graph, a)),
            leaf => leaf,
        }
    }
}

/// `c * n` on top of a built node: nothing for one, a negation for minus one.
fn times(graph: &mut Graph, n: usize, c: &Rational) -> usize {
    if c.is_one() {
        n
    } else if (-c).is_one() {
        graph.node(Node::Neg(n))
    } else {
        let k = graph.constant(c);
        graph.node(Node::Mul(k, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lower::dag::Dag;

    fn rational(n: i64, d: i64) -> Rational {
        Rational::new(n, d).expect("nonzero denominator")
    }

    /// The DAG of `outputs` before and after the pass, and their values at `x`.
    fn both(mut graph: Graph, outputs: Vec<usize>, x: &[f64]) -> [(usize, Vec<f64>); 2] {
        let new = push_constants(&mut graph, &outputs);
        let before = Dag::compact(graph.nodes.nodes().to_vec(), outputs, x.len());
        let after = Dag::compact(graph.nodes.into_nodes(), new, x.len());
        [before, after].map(|dag| {
            let mut scratch = vec![0.0; dag.scratch_len()];
            let mut out = vec![0.0; dag.outputs().len()];
            dag.eval(x, &mut scratch, &mut out).expect("lengths match");
            (dag.op_count().total(), out)
        })
    }

    #[test]
    fn nested_constant_factors_fold_into_one_where_their_product_is_one() {
        // (11/105) ((35/44) (12 a - b) - d) = a - b/12 - (11/105) d: 5 operations become 4.
        let mut g = Graph::new(3, 0);
        let [a, b, d] = [0, 1, 2].map(|i| g.node(Node::Input(i)));
        let k12 = g.constant(&Rational::integer(12));
        let t = g.node(Node::Mul(k12, a));
        let u = g.node(Node::Sub(t, b));
        let k2 = g.constant(&rational(35, 44));
        let v = g.node(Node::Mul(k2, u));
        let w = g.node(Node::Sub(v, d));
        let k3 = g.constant(&rational(11, 105));
        let out = g.node(Node::Mul(k3, w));
        let x = [0.7, -1.3, 2.9];
        let [(ops_before, before), (ops_after, after)] = both(g, vec![out], &x);
        assert_eq!((ops_before, ops_after), (5, 4));
        let want = x[0] - x[1] / 12.0 - 11.0 / 105.0 * x[2];
        for got in [before[0], after[0]] {
            assert!((got - want).abs() <= 1e-15 * want.abs(), "{got} vs {want}");
        }
    }

    #[test]
    fn a_negation_moves_into_the_difference_it_negates() {
        // -(a - b) as b - a, and -(2 (a * b)) as (-2) a * b: no negation left.
        let mut g = Graph::new(2, 0);
        let [a, b] = [0, 1].map(|i| g.node(Node::Input(i)));
        let diff = g.node(Node::Sub(a, b));
        let first = g.node(Node::Neg(diff));
        let prod = g.node(Node::Mul(a, b));
        let k2 = g.constant(&Rational::integer(2));
        let twice = g.node(Node::Mul(k2, prod));
        let second = g.node(Node::Neg(twice));
        let x = [0.25, 4.5];
        let [(ops_before, before), (ops_after, after)] = both(g, vec![first, second], &x);
        assert_eq!((ops_before, ops_after), (5, 3));
        assert_eq!(before, after);
        assert_eq!(after, vec![x[1] - x[0], -2.0 * x[0] * x[1]]);
    }

    #[test]
    fn a_chain_deeper_than_the_limit_is_left_as_it_is() {
        // 2 (a + a + ... + a) over more additions than the pass walks: the outputs come back
        // unchanged (and nothing recursed that deep).
        let mut g = Graph::new(1, 0);
        let a = g.node(Node::Input(0));
        let mut sum = a;
        for _ in 0..MAX_DEPTH + 10 {
            sum = g.node(Node::Add(sum, a));
        }
        let k2 = g.constant(&Rational::integer(2));
        let out = g.node(Node::Mul(k2, sum));
        assert_eq!(push_constants(&mut g, &[out]), vec![out]);
    }

    #[test]
    fn a_node_read_twice_is_built_once() {
        // s = 3 (a + b) is read by two outputs: it stays one node, scaled where it is read.
        let mut g = Graph::new(2, 0);
        let [a, b] = [0, 1].map(|i| g.node(Node::Input(i)));
        let sum = g.node(Node::Add(a, b));
        let k3 = g.constant(&Rational::integer(3));
        let s = g.node(Node::Mul(k3, sum));
        let first = g.node(Node::Mul(s, a));
        let second = g.node(Node::Mul(s, b));
        let x = [1.5, -0.5];
        let [(ops_before, before), (ops_after, after)] = both(g, vec![first, second], &x);
        assert_eq!((ops_before, ops_after), (4, 4));
        assert_eq!(before, after);
    }
}
