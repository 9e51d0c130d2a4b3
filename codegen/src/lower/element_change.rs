//! What changes in a beam element from one state to the next, as a kernel of its own.
//!
//! In a rotating frame most of an element's mass matrix is fixed by the parameters and the
//! element's `x_e` and `h_e` (`rho A int N^T N`, the coupling `rho A int x N` to the hub); an
//! assembly keeps those entries, and factors of them, across evaluations
//! (`flexlink::linalg::arrow::WindowLdl`), and needs only the right-hand side and the entries that
//! change. And every element reads the coordinates that are not the field's (the hub angle)
//! alike: the values made of those alone (`sin(theta)`, `theta'^2`, `g cos(theta)`) are the
//! same in every element, so they are computed once per state (`element_shared`) and read by
//! the element kernel, as a compiler hoists what a loop does not change.

use crate::algebra::poly::Expr;
use crate::lang::sema::{ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL};
use crate::lower::cse;
use crate::lower::dag::{CseError, Dag, InputClass, Node};
use crate::lower::element_inputs::element_inputs;
use crate::lower::kernel::{Kernel, Slot};
use crate::mechanics::element::LOCAL;
use crate::mechanics::{ElementEquations, EquationsOfMotion, PieceEquations};

/// The prefix of the inputs of [`ChangeKernels::change`] that are values of
/// [`ChangeKernels::shared`]: `#shared0`, `#shared1`, ...
pub(crate) const SHARED_PREFIX: &str = "#shared";

/// The kernels of what changes in one beam element.
#[derive(Clone, Debug)]
pub struct ChangeKernels {
    /// The element's right-hand side ([`Slot::Rhs`]) and the entries of its mass matrix that
    /// change ([`Slot::Mass`], `i <= j`, in the order of `mass_entries`), reading the shared
    /// values as inputs named [`SHARED_PREFIX`]`k`.
    pub change: Kernel,
    /// The shared values ([`Slot::Shape`] `k` for value `k`) over the element's inputs, of
    /// which it reads only the parameters and the coordinates that are not the field's.
    pub shared: Kernel,
    /// The mass entries `(i, j)` of `change`, `i <= j`.
    pub mass_entries: Vec<(usize, usize)>,
}

/// Whether a term of an element's mass matrix changes with the state: it reads something
/// other than the parameters, `x_e` and `h_e`.
pub(crate) fn changes_with_state(eom: &EquationsOfMotion, term: &Expr) -> bool {
    term.symbols().iter().any(|s| {
        let s: &str = s;
        s != ELEMENT_START
            && s != ELEMENT_LENGTH
            && !eom.parameters.iter().any(|d| d.name.name == s)
    })
}

impl ChangeKernels {
    /// The kernels of the beam element's `terms`.
    pub(crate) fn new(
        eom: &EquationsOfMotion,
        el: &ElementEquations,
        terms: &PieceEquations,
    ) -> Result<ChangeKernels, CseError> {
        let ne = el.coordinates.len();
        let inputs = element_inputs(eom, el);
        let mass_entries: Vec<(usize, usize)> = (0..ne)
            .flat_map(|i| (i..ne).map(move |j| (i, j)))
            .filter(|&(i, j)| changes_with_state(eom, &terms.mass[i][j]))
            .collect();
        let slots: Vec<Slot> = (0..ne)
            .map(Slot::Rhs)
            .chain(mass_entries.iter().map(|&(i, j)| Slot::Mass(i, j)))
            .collect();
        let exprs: Vec<Expr> = (0..ne)
            .map(|i| terms.rhs[i].clone())
            .chain(mass_entries.iter().map(|&(i, j)| terms.mass[i][j].clone()))
            .collect();
        let dag = cse::optimise(&inputs, &exprs)?;
        // The inputs every element has alike: the parameters (not `x_e`, `h_e`, `s_e`) and the
        // coordinates after the field's, with their rates.
        let global: Vec<bool> = inputs
            .iter()
            .map(|(name, class)| {
                let local = |n: &str| el.coordinates[..LOCAL.min(ne)].iter().any(|c| c == n);
                match class {
                    InputClass::Parameter => {
                        ![ELEMENT_START, ELEMENT_LENGTH, PARTICLE_LOCAL].contains(&name.as_str())
                    }
                    InputClass::Coordinate => !local(name),
                    InputClass::Velocity => !local(name.strip_suffix("_dot").unwrap_or(name)),
                    InputClass::Input | InputClass::Acceleration => false,
                }
            })
            .collect();
        let (shared, change) = hoist(dag, &global);
        let mut change_inputs = inputs.clone();
        change_inputs.extend(
            (0..shared.outputs().len())
                .map(|k| (format!("{SHARED_PREFIX}{k}"), InputClass::Parameter)),
        );
        Ok(ChangeKernels {
            shared: Kernel {
                slots: (0..shared.outputs().len()).map(Slot::Shape).collect(),
                inputs,
                dag: shared,
                elements: None,
            },
            change: Kernel {
                inputs: change_inputs,
                slots,
                dag: change,
                elements: None,
            },
            mass_entries,
        })
    }
}

/// Splits `dag` into the values made of `global` inputs alone that the rest reads (operations,
/// not inputs or constants: each a DAG output of the first result) and the rest, which reads
/// them as inputs numbered after `dag`'s own.
fn hoist(dag: Dag, global: &[bool]) -> (Dag, Dag) {
    let (nodes, outputs, inputs) = dag.into_parts();
    let mut is_global = vec![false; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        is_global[i] = match *node {
            Node::Input(k) => global[k],
            Node::Const(_) => true,
            _ => node.children().all(|c| is_global[c]),
        };
    }
    // A global operation is hoisted where something that is not global reads it, or where it
    // is an output.
    let mut hoisted = vec![false; nodes.len()];
    let operation = |i: usize| !matches!(nodes[i], Node::Input(_) | Node::Const(_));
    for (i, node) in nodes.iter().enumerate() {
        if !is_global[i] {
            for c in node.children() {
                hoisted[c] |= is_global[c] && operation(c);
            }
        }
    }
    for &o in &outputs {
        hoisted[o] |= is_global[o] && operation(o);
    }
    let values: Vec<usize> = (0..nodes.len()).filter(|&i| hoisted[i]).collect();
    let shared = Dag::compact(nodes.clone(), values.clone(), inputs);
    let mut rest = nodes;
    for (k, &i) in values.iter().enumerate() {
        rest[i] = Node::Input(inputs + k);
    }
    (shared, Dag::compact(rest, outputs, inputs + values.len()))
}
