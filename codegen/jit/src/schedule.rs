//! The order in which a function's nodes, checks and stores are emitted, chosen so that few
//! values are live at once: the machine code then keeps them in registers.
//!
//! Three choices, each leaving the results unchanged (the same operations on the same
//! operands):
//! - the calls (`sin`, `cos`) and what their arguments need come first: a call clobbers every
//!   floating-point register on the common ABIs, so a value live across it is spilled to the
//!   stack and reloaded;
//! - `sin x` and `cos x` of one `x` are one call computing both (what the Rust compiler makes
//!   of the emitted kernels' separate calls, `sincos`);
//! - each store follows the node it stores, as the emitted Rust writes each output right after
//!   the statement computing it, instead of every output being held to the end; a check
//!   follows the last node it and the checks before it read, and the stores wait for the last
//!   check, so that a failing check still writes nothing else.

use flexlink_codegen::ir::Node;

use crate::function::{Check, Function, Place, Store};

/// What follows a node in the emitted code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Action {
    /// The check at this index of [`Function::checks`].
    Check(usize),
    /// The store at this index of [`Function::stores`].
    Store(usize),
}

/// The emission order of one function.
#[derive(Clone, Debug)]
pub(crate) struct Schedule {
    /// Node indices in the order they are emitted; children before parents.
    pub(crate) order: Vec<usize>,
    /// For a `sin` or `cos` node, the `cos` or `sin` node of the same argument, computed by
    /// the same call.
    pub(crate) partner: Vec<Option<usize>>,
    /// The checks and stores emitted right after the node at each position of `order`.
    pub(crate) after: Vec<Vec<Action>>,
}

impl Schedule {
    /// The schedule of `f` (a validated function: children are earlier nodes, outputs exist).
    pub(crate) fn new(f: &Function<'_>) -> Schedule {
        Schedule::of(f.dag.nodes(), f.dag.outputs(), &f.checks, &f.stores)
    }

    /// The schedule of nodes whose outputs are `outputs`, with `checks` and `stores`.
    fn of(nodes: &[Node], outputs: &[usize], checks: &[Check], stores: &[Store]) -> Schedule {
        let roots = checks
            .iter()
            .flat_map(|c| std::iter::once(c.value).chain(c.scale))
            .chain(stores.iter().map(|s| s.output))
            .map(|o| outputs[o]);
        let order = calls_first(nodes, roots);
        let mut rank = vec![usize::MAX; nodes.len()];
        for (position, &node) in order.iter().enumerate() {
            rank[node] = position;
        }
        let node_of = |output: usize| outputs[output];
        let mut after = vec![Vec::new(); order.len()];
        let mut last_check = None;
        let mut running = 0;
        for (k, c) in checks.iter().enumerate() {
            running = running.max(rank[node_of(c.value)]);
            if let Some(s) = c.scale {
                running = running.max(rank[node_of(s)]);
            }
            after[running].push(Action::Check(k));
            last_check = Some(running);
        }
        // Stores to one place twice keep their order: all of them at the end.
        let end = order.len().saturating_sub(1);
        let in_place = !repeats(stores.iter().map(|s| s.place));
        for (k, s) in stores.iter().enumerate() {
            let at = if in_place {
                rank[node_of(s.output)]
            } else {
                end
            };
            after[at.max(last_check.unwrap_or(0))].push(Action::Store(k));
        }
        Schedule {
            partner: partners(nodes),
            order,
            after,
        }
    }
}

/// The nodes to emit: the calls and the nodes they need first, in index order; then, for each
/// of `roots` in turn (the values checked, then the values stored), the nodes it needs that
/// are not emitted yet, depth first, children before parents. An input is then loaded where
/// it is first needed rather than at the top, and what one store needs is computed right
/// before it (the machine-code generator places arithmetic at its first use after the loads,
/// stores and calls, so the order of those is what decides how long values live). Nodes no
/// root needs are left out.
fn calls_first(nodes: &[Node], roots: impl IntoIterator<Item = usize> + Clone) -> Vec<usize> {
    // What the roots need at all; the calls among it come first.
    let mut reached = vec![false; nodes.len()];
    for r in roots.clone() {
        reached[r] = true;
    }
    for i in (0..nodes.len()).rev() {
        if reached[i] {
            for c in nodes[i].children() {
                reached[c] = true;
            }
        }
    }
    let mut needed = vec![false; nodes.len()];
    for i in (0..nodes.len()).rev() {
        if reached[i] && matches!(nodes[i], Node::Sin(_) | Node::Cos(_)) {
            needed[i] = true;
        }
        if needed[i] {
            for c in nodes[i].children() {
                needed[c] = true;
            }
        }
    }
    let mut order: Vec<usize> = (0..nodes.len()).filter(|&i| needed[i]).collect();
    let mut emitted = needed;
    // An explicit stack: a program may be deeper than the thread's stack allows recursion.
    let mut stack: Vec<(usize, bool)> = Vec::new();
    for root in roots {
        stack.push((root, false));
        while let Some((i, expanded)) = stack.pop() {
            if emitted[i] {
                continue;
            }
            if expanded {
                emitted[i] = true;
                order.push(i);
                continue;
            }
            stack.push((i, true));
            // Pushed in reverse, so the first child is emitted first.
            let children: Vec<usize> = nodes[i].children().collect();
            for &c in children.iter().rev() {
                if !emitted[c] {
                    stack.push((c, false));
                }
            }
        }
    }
    order
}

/// The `sin` and `cos` nodes of one argument, each the other's partner.
fn partners(nodes: &[Node]) -> Vec<Option<usize>> {
    let mut sin_of = vec![None; nodes.len()];
    let mut cos_of = vec![None; nodes.len()];
    for (i, n) in nodes.iter().enumerate() {
        match *n {
            Node::Sin(x) => sin_of[x] = sin_of[x].or(Some(i)),
            Node::Cos(x) => cos_of[x] = cos_of[x].or(Some(i)),
            _ => {}
        }
    }
    let mut partner = vec![None; nodes.len()];
    for (s, c) in sin_of.into_iter().zip(cos_of) {
        if let (Some(s), Some(c)) = (s, c) {
            partner[s] = Some(c);
            partner[c] = Some(s);
        }
    }
    partner
}

/// Whether a place occurs twice.
fn repeats(places: impl Iterator<Item = Place>) -> bool {
    let mut seen: Vec<(usize, usize)> = places.map(|p| (p.argument, p.offset)).collect();
    let n = seen.len();
    seen.sort_unstable();
    seen.dedup();
    seen.len() != n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::function::StoreKind;

    #[test]
    fn calls_and_their_arguments_come_first() {
        // x0 * 2, sin(x1 + 1), cos(x1 + 1)
        let d = [
            Node::Input(0),
            Node::Const(2.0),
            Node::Mul(0, 1),
            Node::Input(1),
            Node::Const(1.0),
            Node::Add(3, 4),
            Node::Sin(5),
            Node::Cos(5),
        ];
        assert_eq!(calls_first(&d, [2, 6, 7]), vec![3, 4, 5, 6, 7, 0, 1, 2]);
        // Only what a root needs, depth first from each root in turn: no call for a root
        // that needs none.
        assert_eq!(calls_first(&d, [2]), vec![0, 1, 2]);
        assert_eq!(calls_first(&d, [6, 2]), vec![3, 4, 5, 6, 0, 1, 2]);
        assert_eq!(calls_first(&d[..3], []), Vec::<usize>::new());
        let p = partners(&d);
        assert_eq!((p[6], p[7], p[2]), (Some(7), Some(6), None));
    }

    #[test]
    fn stores_follow_their_node_and_wait_for_the_last_check() {
        let d = [
            Node::Input(0),
            Node::Const(2.0),
            Node::Mul(0, 1),
            Node::Add(0, 1),
            Node::Sub(3, 0),
        ];
        let outputs = [2, 3, 4];
        let store = |output, offset| Store {
            output,
            place: Place::new(0, offset),
            kind: StoreKind::Set,
        };
        let mut stores = vec![store(0, 0), store(2, 1)];
        let mut checks = Vec::new();
        let s = Schedule::of(&d, &outputs, &checks, &stores);
        assert_eq!(s.after[2], vec![Action::Store(0)]);
        assert_eq!(s.after[4], vec![Action::Store(1)]);
        checks.push(Check {
            value: 1,
            scale: None,
            report: Place::new(1, 0),
            code: 1,
        });
        // The checked value first, then what the stores need, each store after the check.
        let s = Schedule::of(&d, &outputs, &checks, &stores);
        assert_eq!(s.order, vec![0, 1, 3, 2, 4]);
        assert_eq!(s.after[2], vec![Action::Check(0)]);
        assert_eq!(s.after[3], vec![Action::Store(0)]);
        assert_eq!(s.after[4], vec![Action::Store(1)]);
        // Two stores to one place: both at the end, in their order.
        stores.push(store(1, 0));
        let s = Schedule::of(&d, &outputs, &checks, &stores);
        assert_eq!(
            s.after[4],
            vec![Action::Store(0), Action::Store(1), Action::Store(2)]
        );
    }
}
