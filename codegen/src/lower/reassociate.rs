//! Reassociation of the chains of one operation, products or signed sums, whose inner nodes
//! are read once: each chain is flattened to its operands and built again in two steps.
//!
//! 1. Sharing: a pair of operands that several chains hold is built once and read by all of
//!    them, the pair held most often first (each saves one operation per holder but one),
//!    until no pair is held twice. This finds what a careful hand writes as `m n1` once for
//!    `m n1 n1`, `m n1 n2`, `m n1 u`, which factoring each output on its own cannot see.
//!    Before that, a pair that an earlier chain of just those two computes is read from it.
//! 2. Height: an integrator's stages wait on each kernel's result, and a core retires three or
//!    four of a kernel's operations per cycle but waits on chains of dependent ones, so each
//!    chain is built as the tree
//!    that combines the two operands ready first, as a Huffman code merges the two lightest
//!    weights. That tree is the shortest under the latency model below, and `k` operands take
//!    `k - 1` operations whatever its shape.
//!
//! Results change by rounding only: floating-point operations are reassociated, as no
//! compiler may. The latency model is a current x86-64 or AArch64 core's: 3 cycles for an add
//! or multiply, 13 for a divide, a `sin` or `cos` call ready 20 cycles after its argument.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use crate::lower::dag::{Dag, Node, NodeTable};

/// Cycles from the operands to the result of an add, subtract, negate or multiply.
const ARITHMETIC: u32 = 3;
/// Cycles of a divide.
const DIVIDE: u32 = 13;
/// Cycles from the argument to the result of a `sin` or `cos` call.
const CALL: u32 = 20;

/// The cycles after which node `n` is ready, given when its children are.
fn ready(n: &Node, at: &[u32]) -> u32 {
    let after = |c: usize, cost: u32| at[c] + cost;
    match *n {
        Node::Input(_) | Node::Const(_) => 0,
        Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
            after(a, ARITHMETIC).max(after(b, ARITHMETIC))
        }
        Node::Div(a, b) => after(a, DIVIDE).max(after(b, DIVIDE)),
        Node::Neg(a) => after(a, ARITHMETIC),
        Node::Sin(a) | Node::Cos(a) => after(a, CALL),
    }
}

/// The critical path of `dag` under the latency model: the cycles until its last output is
/// ready on a core with unlimited units.
pub(crate) fn critical_path(dag: &Dag) -> u32 {
    let mut at = Vec::with_capacity(dag.nodes().len());
    for n in dag.nodes() {
        at.push(ready(n, &at));
    }
    dag.outputs().iter().map(|&o| at[o]).max().unwrap_or(0)
}

/// The two kinds of chain that are rebuilt.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Chain {
    Product,
    Sum,
}

fn chain(n: &Node) -> Option<Chain> {
    match n {
        Node::Mul(..) => Some(Chain::Product),
        Node::Add(..) | Node::Sub(..) | Node::Neg(_) => Some(Chain::Sum),
        _ => None,
    }
}

/// `dag` with every chain flattened, its shared pairs built once and the rest rebuilt for
/// the shortest critical path; outputs are kept and no operation is added (a product of two
/// constants is folded, a node built twice shared).
pub(crate) fn reassociate(dag: Dag) -> Dag {
    let (nodes, outputs, inputs) = dag.into_parts();
    let n = nodes.len();
    let mut uses = vec![0usize; n];
    let mut user = vec![usize::MAX; n];
    for (i, node) in nodes.iter().enumerate() {
        for c in node.children() {
            uses[c] += 1;
            user[c] = i;
        }
    }
    for &o in &outputs {
        uses[o] += 2;
    }
    // Inner: read once, by a node of the same chain, so it need not exist on its own.
    let inner: Vec<bool> = (0..n)
        .map(|i| {
            chain(&nodes[i]).is_some() && uses[i] == 1 && chain(&nodes[user[i]]) == chain(&nodes[i])
        })
        .collect();
    // The chains, each the signed operands of its root (products: all `true`).
    let mut chains = Vec::new();
    let mut chain_of = vec![usize::MAX; n];
    let mut roots = Vec::new();
    for (i, node) in nodes.iter().enumerate() {
        let Some(kind) = chain(node).filter(|_| !inner[i]) else {
            continue;
        };
        let mut leaves = Vec::new();
        chain_leaves(&nodes, &inner, i, true, &mut leaves);
        chain_of[i] = chains.len();
        chains.push(Flat { kind, leaves });
        roots.push(i);
    }
    reuse_nodes(&mut chains, &roots);
    let pairs = share_pairs(&mut chains, n);
    let mut out = Rebuilt::default();
    let mut map = vec![usize::MAX; n];
    let mut built = vec![usize::MAX; pairs.len()];
    for (i, node) in nodes.iter().enumerate() {
        if inner[i] {
            continue;
        }
        map[i] = match chain_of[i] {
            usize::MAX => out.push(match *node {
                Node::Div(a, b) => Node::Div(map[a], map[b]),
                Node::Sin(a) => Node::Sin(map[a]),
                Node::Cos(a) => Node::Cos(map[a]),
                leaf => leaf,
            }),
            c => {
                let flat = &chains[c];
                let leaves: Vec<(usize, bool)> = flat
                    .leaves
                    .iter()
                    .map(|&(id, sign)| (out.operand(id, &map, &pairs, &mut built), sign))
                    .collect();
                match flat.kind {
                    Chain::Product => out.product(leaves.into_iter().map(|(l, _)| l).collect()),
                    Chain::Sum => out.sum(leaves),
                }
            }
        };
    }
    let outputs = outputs.iter().map(|&o| map[o]).collect();
    Dag::compact(out.table.into_nodes(), outputs, inputs)
}

/// One chain flattened: its kind and signed operands, each a node below `n` or a shared
/// pair `n + k`.
struct Flat {
    kind: Chain,
    leaves: Vec<(usize, bool)>,
}

/// Two operands of a chain, `a <= b`: in a sum `same` tells `a + b` from `a - b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct Pair {
    product: bool,
    a: usize,
    b: usize,
    same: bool,
}

impl Pair {
    /// The pair of the signed operands `x` and `y` of a chain of `kind`, and the sign of its
    /// `a` there.
    fn of(kind: Chain, x: (usize, bool), y: (usize, bool)) -> (Pair, bool) {
        let ((a, sa), (b, sb)) = (x.min(y), x.max(y));
        let pair = Pair {
            product: kind == Chain::Product,
            a,
            b,
            same: sa == sb,
        };
        (pair, sa)
    }
}

/// Chains longer than this are not searched for pairs: their pairs grow with the square of
/// their length, and such sums (assembly over many elements) rarely share pairs.
const PAIR_SEARCH_LIMIT: usize = 48;

/// The distinct pairs of operands `flat` holds.
fn pairs_in(flat: &Flat) -> Vec<Pair> {
    let l = &flat.leaves;
    if l.len() > PAIR_SEARCH_LIMIT {
        return Vec::new();
    }
    let mut pairs = Vec::with_capacity(l.len() * l.len().saturating_sub(1) / 2);
    for x in 0..l.len() {
        for y in x + 1..l.len() {
            pairs.push(Pair::of(flat.kind, l[x], l[y]).0);
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    pairs
}

/// Replaces one occurrence of `pair` in `flat` by the operand `id`, which is `a + b` or
/// `a - b`, negated with `flip`; false when `flat` does not hold it (any more).
fn replace_pair(flat: &mut Flat, pair: Pair, id: usize, flip: bool) -> bool {
    let l = &flat.leaves;
    for x in 0..l.len() {
        if l[x].0 != pair.a {
            continue;
        }
        let found = (0..l.len()).find(|&y| {
            y != x && l[y].0 == pair.b && (pair.product || (l[x].1 == l[y].1) == pair.same)
        });
        if let Some(y) = found {
            // `sa a + sb b` is `sa (a + b)` or, with `sb = -sa`, `sa (a - b)`.
            let sign = l[x].1 != flip;
            let (hi, lo) = (x.max(y), x.min(y));
            flat.leaves.remove(hi);
            flat.leaves.remove(lo);
            flat.leaves.push((id, sign));
            return true;
        }
    }
    false
}

/// Replaces, in every chain, a pair of operands that an earlier chain of just those two
/// computes already by that chain's root (`rho_a l^2` built as `rho_a (l l)` in one output
/// and as `l^2 rho_a` in another), until none is left: each replacement saves an operation.
fn reuse_nodes(chains: &mut [Flat], roots: &[usize]) {
    // A pair, the root of the first chain of just those two, and the sign of `a` there.
    let mut built: HashMap<Pair, (usize, bool)> = HashMap::new();
    for (c, &root) in roots.iter().enumerate() {
        'replaced: loop {
            for pair in pairs_in(&chains[c]) {
                let Some(&(node, sign)) = built.get(&pair) else {
                    continue;
                };
                if node < root && replace_pair(&mut chains[c], pair, node, !sign) {
                    continue 'replaced;
                }
            }
            break;
        }
        if let [x, y] = chains[c].leaves[..] {
            let (pair, sign) = Pair::of(chains[c].kind, x, y);
            built.entry(pair).or_insert((root, sign));
        }
    }
}

/// Builds every pair that two or more chains hold as a new operand (`n + k` for the pair
/// `k` returned), the pair held most often first, ties to the smallest pair.
fn share_pairs(chains: &mut [Flat], n: usize) -> Vec<Pair> {
    let mut count: HashMap<Pair, usize> = HashMap::new();
    let mut holders: HashMap<Pair, Vec<usize>> = HashMap::new();
    for (c, flat) in chains.iter().enumerate() {
        for p in pairs_in(flat) {
            *count.entry(p).or_default() += 1;
            holders.entry(p).or_default().push(c);
        }
    }
    let mut heap: BinaryHeap<(usize, Reverse<Pair>)> = count
        .iter()
        .filter(|(_, &k)| k >= 2)
        .map(|(&p, &k)| (k, Reverse(p)))
        .collect();
    let mut pairs = Vec::new();
    while let Some((k, Reverse(pair))) = heap.pop() {
        if count.get(&pair) != Some(&k) || k < 2 {
            continue;
        }
        let id = n + pairs.len();
        pairs.push(pair);
        let mut held = holders.remove(&pair).unwrap_or_default();
        held.dedup();
        for c in held {
            let before = pairs_in(&chains[c]);
            if !replace_pair(&mut chains[c], pair, id, false) {
                continue;
            }
            for p in before {
                if let Some(k) = count.get_mut(&p) {
                    *k -= 1;
                }
            }
            for p in pairs_in(&chains[c]) {
                let k = count.entry(p).or_default();
                *k += 1;
                holders.entry(p).or_default().push(c);
                if *k >= 2 {
                    heap.push((*k, Reverse(p)));
                }
            }
        }
        count.remove(&pair);
    }
    pairs
}

/// The signed operands of the chain rooted at `i` (`true`: added; a product's are all
/// `true`), through its inner nodes, which are of the same chain.
fn chain_leaves(
    nodes: &[Node],
    inner: &[bool],
    i: usize,
    sign: bool,
    leaves: &mut Vec<(usize, bool)>,
) {
    let (first, second) = match nodes[i] {
        Node::Mul(a, b) | Node::Add(a, b) => ((a, sign), Some((b, sign))),
        Node::Sub(a, b) => ((a, sign), Some((b, !sign))),
        Node::Neg(a) => ((a, !sign), None),
        _ => return,
    };
    for (c, s) in std::iter::once(first).chain(second) {
        if inner[c] {
            chain_leaves(nodes, inner, c, s, leaves);
        } else {
            leaves.push((c, s));
        }
    }
}

/// The nodes being rebuilt, hash-consed, with the cycle each is ready at.
#[derive(Default)]
struct Rebuilt {
    table: NodeTable,
    at: Vec<u32>,
}

impl Rebuilt {
    fn push(&mut self, n: Node) -> usize {
        let (i, added) = self.table.push(n);
        if added {
            self.at.push(ready(&self.table[i], &self.at));
        }
        i
    }

    /// The node of operand `id`: a node of the old DAG through `map`, or a shared pair, built
    /// on its first use.
    fn operand(&mut self, id: usize, map: &[usize], pairs: &[Pair], built: &mut [usize]) -> usize {
        let Some(k) = id.checked_sub(map.len()) else {
            return map[id];
        };
        if built[k] == usize::MAX {
            let p = pairs[k];
            let a = self.operand(p.a, map, pairs, built);
            let b = self.operand(p.b, map, pairs, built);
            built[k] = match (p.product, p.same) {
                (true, _) => self.push(Node::Mul(a, b)),
                (false, true) => self.push(Node::Add(a, b)),
                (false, false) => self.push(Node::Sub(a, b)),
            };
        }
        built[k]
    }

    /// The product of `leaves`, the two ready first multiplied first.
    fn product(&mut self, leaves: Vec<usize>) -> usize {
        let mut heap: BinaryHeap<Reverse<(u32, usize)>> =
            leaves.iter().map(|&c| Reverse((self.at[c], c))).collect();
        loop {
            let Some(Reverse((_, a))) = heap.pop() else {
                return self.push(Node::Const(1.0));
            };
            let Some(Reverse((_, b))) = heap.pop() else {
                return a;
            };
            let ab = match (self.table[a], self.table[b]) {
                (Node::Const(x), Node::Const(y)) => self.push(Node::Const(x * y)),
                _ => self.push(Node::Mul(a, b)),
            };
            heap.push(Reverse((self.at[ab], ab)));
        }
    }

    /// The sum of the signed `leaves`, the two ready first combined first. A positive term
    /// stays positive after every step, so a negation is only needed when no term is added.
    fn sum(&mut self, leaves: Vec<(usize, bool)>) -> usize {
        let mut heap: BinaryHeap<Reverse<(u32, usize, bool)>> = leaves
            .iter()
            .map(|&(c, s)| Reverse((self.at[c], c, s)))
            .collect();
        loop {
            let Some(Reverse((_, a, sa))) = heap.pop() else {
                return self.push(Node::Const(0.0));
            };
            let Some(Reverse((_, b, sb))) = heap.pop() else {
                return if sa { a } else { self.push(Node::Neg(a)) };
            };
            let (ab, s) = match (sa, sb) {
                (true, true) => (self.push(Node::Add(a, b)), true),
                (true, false) => (self.push(Node::Sub(a, b)), true),
                (false, true) => (self.push(Node::Sub(b, a)), true),
                (false, false) => (self.push(Node::Add(a, b)), false),
            };
            heap.push(Reverse((self.at[ab], ab, s)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `((((x0 * x1) + x2) * x3) * x4) * x5` over inputs, and `x0 - (x1 + (x2 - x3))` beside it.
    fn chains() -> Dag {
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Input(2),
            Node::Input(3),
            Node::Input(4),
            Node::Input(5),
            Node::Mul(0, 1),
            Node::Add(6, 2),
            Node::Mul(7, 3),
            Node::Mul(8, 4),
            Node::Mul(9, 5),
            Node::Sub(2, 3),
            Node::Add(1, 11),
            Node::Sub(0, 12),
        ];
        Dag::compact(nodes, vec![10, 13], 6)
    }

    fn eval(dag: &Dag, x: &[f64]) -> Vec<f64> {
        let mut scratch = vec![0.0; dag.scratch_len()];
        let mut out = vec![0.0; dag.outputs().len()];
        dag.eval(x, &mut scratch, &mut out).expect("lengths match");
        out
    }

    #[test]
    fn a_chain_multiplies_the_late_operand_last_and_keeps_its_operations() {
        let before = chains();
        let after = reassociate(before.clone());
        assert_eq!(after.op_count(), before.op_count());
        // Before: the sum at 6 cycles, then three multiplies; after: x3 x4 x5 beside the sum.
        assert_eq!((critical_path(&before), critical_path(&after)), (15, 9));
        let x = [1.5, -2.0, 0.75, 3.0, -0.5, 2.5];
        let (b, a) = (eval(&before, &x), eval(&after, &x));
        for (u, v) in b.iter().zip(&a) {
            assert!((u - v).abs() <= 1e-15 * u.abs(), "{b:?} vs {a:?}");
        }
    }

    #[test]
    fn signed_terms_keep_their_signs_and_need_no_negation_beside_a_positive_one() {
        // -(x0 + x1) - x2 as Neg and Sub: two subtractions and an add suffice with x3 added.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Input(2),
            Node::Input(3),
            Node::Add(0, 1),
            Node::Neg(4),
            Node::Sub(5, 2),
            Node::Add(6, 3),
            Node::Neg(6),
        ];
        let before = Dag::compact(nodes, vec![7, 8], 4);
        let after = reassociate(before.clone());
        assert!(after.op_count().total() <= before.op_count().total());
        let x = [0.25, -1.5, 2.0, 4.0];
        assert_eq!(eval(&after, &x), eval(&before, &x));
    }

    #[test]
    fn a_node_read_twice_is_an_operand_and_is_built_once() {
        // s = x0 * x1 is read by two products: it stays, and each product reads it.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Input(2),
            Node::Mul(0, 1),
            Node::Mul(3, 2),
            Node::Mul(3, 3),
        ];
        let before = Dag::compact(nodes, vec![4, 5], 3);
        let after = reassociate(before.clone());
        assert_eq!(after.op_count().muls, 3);
        assert_eq!(eval(&after, &[2.0, 3.0, 5.0]), [30.0, 36.0]);
    }

    /// The leaves and products of [`share_pairs`]'s example: `m n1` held by four products.
    #[test]
    fn a_pair_several_products_hold_is_built_once() {
        // Inputs m, a, b, c, u; outputs m a a, m a b, m a c, u m a, each built on its own.
        let mut nodes: Vec<Node> = (0..5).map(Node::Input).collect();
        let mut outputs = Vec::new();
        for (x, y, z) in [(0, 1, 1), (0, 1, 2), (0, 1, 3), (4, 0, 1)] {
            nodes.push(Node::Mul(x, y));
            nodes.push(Node::Mul(nodes.len() - 1, z));
            outputs.push(nodes.len() - 1);
        }
        let before = Dag::compact(nodes, outputs, 5);
        let after = reassociate(before.clone());
        assert_eq!((before.op_count().muls, after.op_count().muls), (8, 5));
        let x = [0.1, 1.5, -2.0, 0.75, 3.0];
        for (u, v) in eval(&before, &x).iter().zip(eval(&after, &x)) {
            assert!((u - v).abs() <= 1e-15 * u.abs(), "{u} vs {v}");
        }
    }

    #[test]
    fn a_pair_an_earlier_node_computes_is_read_from_it() {
        // s = r (l l) is an output; c (r (l l)) grouped as (l l) (c r) needs no new product.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Input(2),
            Node::Mul(1, 1),
            Node::Mul(0, 3),
            Node::Mul(2, 0),
            Node::Mul(3, 5),
        ];
        let before = Dag::compact(nodes, vec![4, 6, 3], 3);
        let after = reassociate(before.clone());
        assert_eq!((before.op_count().muls, after.op_count().muls), (4, 3));
        assert_eq!(
            eval(&after, &[0.5, 3.0, 2.0]),
            eval(&before, &[0.5, 3.0, 2.0])
        );
    }

    #[test]
    fn a_difference_two_sums_hold_with_opposite_signs_is_built_once() {
        // (x0 - x1) + x2 and (x1 - x0) + x3: x0 - x1 once, subtracted in the second.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Input(2),
            Node::Input(3),
            Node::Sub(0, 1),
            Node::Add(4, 2),
            Node::Sub(1, 0),
            Node::Add(6, 3),
        ];
        let before = Dag::compact(nodes, vec![5, 7], 4);
        let after = reassociate(before.clone());
        assert_eq!((before.op_count().adds, after.op_count().adds), (4, 3));
        let x = [0.25, -1.5, 2.0, 4.0];
        assert_eq!(eval(&after, &x), eval(&before, &x));
    }

    /// A small deterministic generator (xorshift), so a failure reproduces.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
    }

    /// `dag` evaluated with every value replaced by its magnitude and every difference by a
    /// sum: the scale that bounds the rounding of any order of the same operations.
    fn magnitudes(dag: &Dag, x: &[f64]) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(dag.nodes().len());
        for n in dag.nodes() {
            let m = match *n {
                Node::Input(k) => x[k].abs(),
                Node::Const(c) => c.abs(),
                Node::Add(a, b) | Node::Sub(a, b) => v[a] + v[b],
                Node::Mul(a, b) => v[a] * v[b],
                Node::Neg(a) => v[a],
                _ => unreachable!("the random programs hold no divisions or calls"),
            };
            v.push(m);
        }
        dag.outputs().iter().map(|&o| v[o]).collect()
    }

    #[test]
    fn random_programs_keep_their_values_and_never_gain_operations() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for case in 0..200 {
            let inputs = 2 + rng.below(5);
            let mut nodes: Vec<Node> = (0..inputs).map(Node::Input).collect();
            nodes.push(Node::Const(0.5 + rng.below(7) as f64));
            for _ in 0..10 + rng.below(60) {
                // Operands mostly among the latest nodes, so that chains form.
                let len = nodes.len();
                let pick = |rng: &mut Rng| len - 1 - rng.below(len.min(6));
                let (a, b) = (pick(&mut rng), pick(&mut rng));
                nodes.push(match rng.below(7) {
                    0 | 1 => Node::Mul(a, b),
                    2 | 3 => Node::Add(a, b),
                    4 | 5 => Node::Sub(a, b),
                    _ => Node::Neg(a),
                });
            }
            let outputs: Vec<usize> = (0..1 + rng.below(4))
                .map(|_| inputs + rng.below(nodes.len() - inputs))
                .collect();
            let before = Dag::compact(nodes, outputs, inputs);
            let after = reassociate(before.clone());
            assert!(
                after.op_count().total() <= before.op_count().total(),
                "case {case}: {} -> {}",
                before.op_count(),
                after.op_count()
            );
            let x: Vec<f64> = (0..inputs)
                .map(|_| (rng.below(2001) as f64 - 1000.0) / 400.0)
                .collect();
            let (b, a, m) = (eval(&before, &x), eval(&after, &x), magnitudes(&before, &x));
            for k in 0..b.len() {
                // Each of at most 70 operations rounds by half an ulp of a value below `m`.
                let bound = 2.0 * 70.0 * f64::EPSILON * m[k];
                assert!(
                    (b[k] - a[k]).abs() <= bound,
                    "case {case}, output {k}: {} vs {} (scale {})",
                    b[k],
                    a[k],
                    m[k]
                );
            }
        }
    }
}
