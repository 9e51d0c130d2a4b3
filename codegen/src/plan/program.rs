//! The one lowering every printer reads: the straight-line statements of a DAG over named
//! places (`p.l`, `q[THETA]`, `out.mass[Q1][U]`), split into parts when a function would grow
//! too large. Nothing here is Rust or C: [`crate::emit::body`] prints a [`Program`] as Rust
//! tokens, [`crate::emit::c`] as C99 text, so both syntaxes carry the same operations in the
//! same order.

use crate::lower::dag::{Dag, InputClass, Node};

/// An index into an array place, named the way each syntax names its index constants.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Index {
    /// The index constant of the coordinate with this name (`THETA`).
    Coordinate(String),
    /// The index constant of the input with this name (`IN_TAU`).
    Input(String),
    /// The index constant of the named output with this name (`OUT_TIP`).
    Output(String),
    /// A plain number.
    Literal(usize),
}

/// A variable, field or array entry that a kernel reads or writes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Place {
    /// The argument or local it starts from, e.g. `out`.
    pub(crate) root: &'static str,
    /// A field of the struct `root` refers to, e.g. `mass`.
    pub(crate) field: Option<String>,
    /// Array indices after the field, outermost first.
    pub(crate) index: Vec<Index>,
    /// Whether `root` is a pointer to a scalar that is written through (`*out`).
    pub(crate) deref: bool,
}

impl Place {
    /// A plain variable, e.g. `x_e`.
    pub(crate) fn var(root: &'static str) -> Place {
        Place {
            root,
            field: None,
            index: Vec::new(),
            deref: false,
        }
    }

    /// `root[index...]`.
    pub(crate) fn at(root: &'static str, index: Vec<Index>) -> Place {
        Place {
            index,
            ..Place::var(root)
        }
    }

    /// `root.field[index...]`.
    pub(crate) fn field(root: &'static str, field: &str, index: Vec<Index>) -> Place {
        Place {
            field: Some(field.to_string()),
            index,
            ..Place::var(root)
        }
    }

    /// `*root`.
    pub(crate) fn deref(root: &'static str) -> Place {
        Place {
            deref: true,
            ..Place::var(root)
        }
    }
}

/// A value one operation reads.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Operand {
    /// The local temporary `t<k>`.
    Temp(usize),
    /// Entry `k` of the shared array `t` of a split function.
    Shared(usize),
    /// A constant.
    Const(f64),
    /// An argument's entry.
    Place(Place),
}

/// One operation of a DAG node.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Op {
    /// `a + b`.
    Add(Operand, Operand),
    /// `a - b`.
    Sub(Operand, Operand),
    /// `a * b`, a constant factor first.
    Mul(Operand, Operand),
    /// `a / b`.
    Div(Operand, Operand),
    /// `-a`.
    Neg(Operand),
    /// `sin(a)`.
    Sin(Operand),
    /// `cos(a)`.
    Cos(Operand),
}

/// One statement.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Stmt {
    /// `t<k> = op`, a new immutable temporary.
    Let(usize, Op),
    /// `t[slot] = t<k>`: a temporary another part reads.
    Store(usize, usize),
    /// Call part `k` with the function's own arguments and the shared array.
    Part(usize),
    /// `place = value`.
    Assign(Place, Operand),
    /// `place += value`.
    AddAssign(Place, Operand),
}

/// The statements evaluating a DAG and a way to name any of its nodes.
#[derive(Clone, Debug)]
pub(crate) struct Program {
    /// The function's own statements: the whole DAG, or the calls of its parts.
    pub(crate) statements: Vec<Stmt>,
    /// The statements of each part when split; empty otherwise.
    pub(crate) parts: Vec<Vec<Stmt>>,
    /// The length of the shared array the parts fill; zero when not split.
    pub(crate) shared: usize,
    /// The operand naming each node, valid after the statements.
    pub(crate) operands: Vec<Operand>,
    /// Whether any statement calls `sin`.
    pub(crate) uses_sin: bool,
    /// Whether any statement calls `cos`.
    pub(crate) uses_cos: bool,
    /// Which of the argument classes (parameters, coordinates, velocities, inputs,
    /// accelerations) the statements read; all when split (the parts take every argument).
    pub(crate) reads: [bool; 5],
}

impl Program {
    /// Assigns (or, with `add`, adds) each output of `dag` to its targets; an added zero is
    /// left out. Returns whether anything was written. In a program of one part each write
    /// follows the statement that computes its value, so that value need not stay in a
    /// register to the end (measured 3% faster on `beam_particle`'s M + r); the kernels'
    /// places written are never read (the arguments do not alias), so the order is free.
    pub(crate) fn write_outputs(
        &mut self,
        dag: &Dag,
        targets: &mut dyn FnMut(usize) -> Vec<Place>,
        add: bool,
    ) -> bool {
        let mut writes = false;
        let mut after: Vec<Vec<Stmt>> = Vec::new();
        let mut last: Vec<Stmt> = Vec::new();
        let early = self.parts.is_empty();
        for (k, &node) in dag.outputs().iter().enumerate() {
            if add && matches!(dag.nodes()[node], Node::Const(c) if c == 0.0) {
                continue;
            }
            let value = self.operands[node].clone();
            for target in targets(k) {
                writes = true;
                let write = if add {
                    Stmt::AddAssign(target, value.clone())
                } else {
                    Stmt::Assign(target, value.clone())
                };
                match value {
                    Operand::Temp(t) if early => {
                        if after.len() <= t {
                            after.resize_with(t + 1, Vec::new);
                        }
                        after[t].push(write);
                    }
                    _ => last.push(write),
                }
            }
        }
        if !after.is_empty() {
            let statements = std::mem::take(&mut self.statements);
            for s in statements {
                let t = match s {
                    Stmt::Let(t, _) => Some(t),
                    _ => None,
                };
                self.statements.push(s);
                if let Some(writes) = t.and_then(|t| after.get_mut(t)) {
                    self.statements.append(writes);
                }
            }
        }
        self.statements.append(&mut last);
        writes
    }
}

/// The operation of one node, its operands named by `operand`; `None` for a leaf (an input or a
/// constant), which is an operand and computes nothing.
fn operation(dag: &Dag, node: Node, operand: &dyn Fn(usize) -> Operand) -> Option<Op> {
    Some(match node {
        Node::Input(_) | Node::Const(_) => return None,
        Node::Add(a, b) => Op::Add(operand(a), operand(b)),
        Node::Sub(a, b) => Op::Sub(operand(a), operand(b)),
        Node::Mul(a, b) => {
            // Constants first reads as a coefficient.
            let (a, b) = if matches!(dag.nodes()[b], Node::Const(_)) {
                (b, a)
            } else {
                (a, b)
            };
            Op::Mul(operand(a), operand(b))
        }
        Node::Div(a, b) => Op::Div(operand(a), operand(b)),
        Node::Neg(a) => Op::Neg(operand(a)),
        Node::Sin(a) => Op::Sin(operand(a)),
        Node::Cos(a) => Op::Cos(operand(a)),
    })
}

/// The index of an input class in [`Program::reads`].
fn class_index(class: InputClass) -> usize {
    match class {
        InputClass::Parameter => 0,
        InputClass::Coordinate => 1,
        InputClass::Velocity => 2,
        InputClass::Input => 3,
        InputClass::Acceleration => 4,
    }
}

/// The program of `dag` whose input `k` is `refs[k]` of class `classes[k]`, split into parts
/// of at most `limit` operations that pass the temporaries they share through one array.
pub(crate) fn lower(dag: &Dag, refs: &[Operand], classes: &[InputClass], limit: usize) -> Program {
    let nodes = dag.nodes();
    let limit = limit.max(1);
    let mut reads = [false; 5];
    // Leaves are named the same everywhere: inputs by reference, constants as literals.
    let mut leaf: Vec<Option<Operand>> = vec![None; nodes.len()];
    let mut temp = vec![0usize; nodes.len()];
    let mut count = 0usize;
    for (i, node) in nodes.iter().enumerate() {
        match *node {
            Node::Input(k) => {
                reads[class_index(classes[k])] = true;
                leaf[i] = Some(refs[k].clone());
            }
            Node::Const(c) => leaf[i] = Some(Operand::Const(c)),
            _ => {
                temp[i] = count;
                count += 1;
            }
        }
    }
    let local = |i: usize| leaf[i].clone().unwrap_or(Operand::Temp(temp[i]));
    let uses = |f: fn(&Node) -> bool| nodes.iter().any(f);
    let uses_sin = uses(|n| matches!(n, Node::Sin(_)));
    let uses_cos = uses(|n| matches!(n, Node::Cos(_)));
    if count <= limit {
        let statements = nodes
            .iter()
            .enumerate()
            .filter_map(|(i, node)| Some(Stmt::Let(temp[i], operation(dag, *node, &local)?)))
            .collect();
        return Program {
            statements,
            parts: Vec::new(),
            shared: 0,
            operands: (0..nodes.len()).map(local).collect(),
            uses_sin,
            uses_cos,
            reads,
        };
    }
    // Split: part k holds operations k*limit .. (k+1)*limit; a temporary read by a later part
    // or by an output is stored in the shared array `t`.
    let part = |i: usize| temp[i] / limit;
    let mut exported = vec![false; nodes.len()];
    for (j, node) in nodes.iter().enumerate() {
        for c in node.children() {
            if leaf[c].is_none() && leaf[j].is_none() && part(c) != part(j) {
                exported[c] = true;
            }
        }
    }
    for &o in dag.outputs() {
        if leaf[o].is_none() {
            exported[o] = true;
        }
    }
    let mut slot = vec![0usize; nodes.len()];
    let mut shared = 0usize;
    for i in 0..nodes.len() {
        if exported[i] {
            slot[i] = shared;
            shared += 1;
        }
    }
    let mut parts = Vec::new();
    for k in 0..count.div_ceil(limit) {
        let operand = |i: usize| {
            if leaf[i].is_none() && part(i) != k {
                Operand::Shared(slot[i])
            } else {
                local(i)
            }
        };
        let mut stmts = Vec::new();
        for (i, node) in nodes.iter().enumerate() {
            if part(i) != k {
                continue;
            }
            if let Some(op) = operation(dag, *node, &operand) {
                stmts.push(Stmt::Let(temp[i], op));
                if exported[i] {
                    stmts.push(Stmt::Store(slot[i], temp[i]));
                }
            }
        }
        parts.push(stmts);
    }
    let operands = (0..nodes.len())
        .map(|i| {
            if leaf[i].is_none() {
                Operand::Shared(slot[i])
            } else {
                local(i)
            }
        })
        .collect();
    Program {
        statements: (0..parts.len()).map(Stmt::Part).collect(),
        parts,
        shared,
        operands,
        uses_sin,
        uses_cos,
        reads: [true; 5],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn program(limit: usize) -> (Dag, Program) {
        // t0 = x0 * x1, t1 = t0 + x0, t2 = t1 * t1; outputs t1, t0 (to two places), t2.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Mul(0, 1),
            Node::Add(2, 0),
            Node::Mul(3, 3),
        ];
        let dag = Dag::compact(nodes, vec![3, 2, 4], 2);
        let refs = [
            Place::at("q", vec![Index::Literal(0)]),
            Place::at("q", vec![Index::Literal(1)]),
        ]
        .map(Operand::Place);
        let program = lower(&dag, &refs, &[InputClass::Coordinate; 2], limit);
        (dag, program)
    }

    fn out(k: usize) -> Place {
        Place::at("out", vec![Index::Literal(k)])
    }

    #[test]
    fn each_output_is_written_right_after_its_value() {
        let (dag, mut program) = program(10);
        let targets = &mut |k: usize| {
            if k == 1 {
                vec![out(1), out(3)]
            } else {
                vec![out(k)]
            }
        };
        assert!(program.write_outputs(&dag, targets, false));
        let kinds: Vec<String> = program
            .statements
            .iter()
            .map(|s| match s {
                Stmt::Let(t, _) => format!("t{t}"),
                Stmt::Assign(p, Operand::Temp(t)) => format!("{:?}=t{t}", p.index),
                other => format!("{other:?}"),
            })
            .collect();
        assert_eq!(
            kinds,
            [
                "t0",
                "[Literal(1)]=t0",
                "[Literal(3)]=t0",
                "t1",
                "[Literal(0)]=t1",
                "t2",
                "[Literal(2)]=t2"
            ]
        );
    }

    #[test]
    fn a_split_program_writes_its_outputs_after_its_parts() {
        let (dag, mut program) = program(1);
        assert_eq!(program.parts.len(), 3);
        assert!(program.write_outputs(&dag, &mut |k| vec![out(k)], true));
        let calls = program
            .statements
            .iter()
            .take_while(|s| matches!(s, Stmt::Part(_)));
        assert_eq!(calls.count(), 3);
        assert!(program.statements[3..]
            .iter()
            .all(|s| matches!(s, Stmt::AddAssign(_, Operand::Shared(_)))));
    }
}
