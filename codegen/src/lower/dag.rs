//! The straight-line program: a flat list of nodes whose children are earlier indices (a
//! topological order by construction), emitted as code in the same order and interpreted by a
//! single allocation-free loop. This is plain IR: [`crate::lower::cse`] builds it.

use std::fmt;

use crate::algebra::fast_hash::FastMap;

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

    /// The node with the operands of an addition or multiplication in ascending order, so
    /// that `a + b` and `b + a` hash-cons to one node.
    pub(crate) fn commuted(self) -> Node {
        match self {
            Node::Mul(a, b) if b < a => Node::Mul(b, a),
            Node::Add(a, b) if b < a => Node::Add(b, a),
            n => n,
        }
    }

    /// A hashable identity, for hash-consing.
    pub(crate) fn key(&self) -> (u8, u64, u64) {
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

/// Nodes hash-consed: each distinct node stored once, its commutative operands in ascending
/// order ([`Node::commuted`]). The map is only looked up, never iterated, so whatever is built
/// on it is deterministic. The CSE, the fused solve and the reassociation build on it.
#[derive(Clone, Debug, Default)]
pub(crate) struct NodeTable {
    nodes: Vec<Node>,
    index: FastMap<(u8, u64, u64), usize>,
}

impl NodeTable {
    /// A table holding `nodes`, each findable (the last of equal nodes).
    pub(crate) fn new(nodes: Vec<Node>) -> NodeTable {
        let index = nodes
            .iter()
            .enumerate()
            .map(|(i, n)| (n.key(), i))
            .collect();
        NodeTable { nodes, index }
    }

    /// The index of `n`, added if no equal node is there, and whether it was added.
    pub(crate) fn push(&mut self, n: Node) -> (usize, bool) {
        let n = n.commuted();
        let key = n.key();
        if let Some(&i) = self.index.get(&key) {
            return (i, false);
        }
        let i = self.nodes.len();
        self.nodes.push(n);
        self.index.insert(key, i);
        (i, true)
    }

    /// The index of a node equal to `n` (as [`NodeTable::push`] orders it), if there is one.
    pub(crate) fn find(&self, n: Node) -> Option<usize> {
        self.index.get(&n.commuted().key()).copied()
    }

    /// The nodes in the order they were added.
    pub(crate) fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The number of nodes.
    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The nodes, the table given up.
    pub(crate) fn into_nodes(self) -> Vec<Node> {
        self.nodes
    }
}

impl std::ops::Index<usize> for NodeTable {
    type Output = Node;

    fn index(&self, i: usize) -> &Node {
        &self.nodes[i]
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

    /// The nodes, outputs and input count, to extend the program (the fused accelerations
    /// append their solve to the DAG of M and `r - K q`) and [`Dag::compact`] it again.
    pub(crate) fn into_parts(self) -> (Vec<Node>, Vec<usize>, usize) {
        (self.nodes, self.outputs, self.inputs)
    }

    /// Keeps only the nodes some output needs, renumbered in the same order except that the
    /// calls on an input (`sin(theta)`) come first: every value live across a call is saved
    /// and restored around it, and at the start only the inputs are live.
    pub(crate) fn compact(nodes: Vec<Node>, outputs: Vec<usize>, inputs: usize) -> Dag {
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
        let leaf = |n: usize| matches!(nodes[n], Node::Input(_) | Node::Const(_));
        let early = |i: usize| match nodes[i] {
            Node::Input(_) | Node::Const(_) => true,
            Node::Sin(a) | Node::Cos(a) => leaf(a),
            _ => false,
        };
        let order = (0..nodes.len())
            .filter(|&i| live[i] && early(i))
            .chain((0..nodes.len()).filter(|&i| live[i] && !early(i)));
        let mut map = vec![usize::MAX; nodes.len()];
        let mut kept = Vec::new();
        for i in order {
            map[i] = kept.len();
            let m = |a: usize| map[a];
            kept.push(match nodes[i] {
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
    /// A generalized acceleration `<coord>_ddot`, read only by the Jacobian kernel (the
    /// `(dM/dq) q''` term).
    Acceleration,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_node_table_stores_each_node_once_whatever_the_order_of_commutative_operands() {
        let mut table = NodeTable::new(vec![Node::Input(0), Node::Input(1), Node::Sub(1, 0)]);
        assert_eq!(table.find(Node::Sub(1, 0)), Some(2));
        assert_eq!(
            table.find(Node::Sub(0, 1)),
            None,
            "a difference does not commute"
        );
        assert_eq!(table.push(Node::Mul(1, 0)), (3, true));
        assert_eq!(table.push(Node::Mul(0, 1)), (3, false));
        assert_eq!(table.push(Node::Add(1, 3)), (4, true));
        assert_eq!(table.find(Node::Add(3, 1)), Some(4));
        assert_eq!(table.push(Node::Const(2.0)), (5, true));
        assert_eq!(table.find(Node::Const(-2.0)), None);
        assert_eq!(table.len(), 6);
        assert_eq!(table[3], Node::Mul(0, 1));
        assert_eq!(table.into_nodes()[4], Node::Add(1, 3));
    }
}
