//! The programs of a mesh model's element kernels (over `p`, `x_e`, `h_e`, `s_e`, `qe`, `qde`,
//! `qdde`, their terms added to `out`) and of the terms outside the elements, and the table of
//! the functions assembled from them: what the Rust and the C printers both print.

use crate::lang::sema::{ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL};
use crate::lower::dag::{Dag, InputClass, Node};
use crate::lower::element_change::SHARED_PREFIX;
use crate::lower::kernel::{Block, Kernel, Slot};
use crate::plan::functions::{dag_program, Destination, Names};
use crate::plan::program::{lower, Index, Operand, Place, Program};

/// The three functions assembled over the mesh: name, the index of their kernels in
/// [`crate::lower::element::MeshKernels::rest`] and in each element kernel set (fused, M and
/// r, M), destination. The one table both printers read.
pub(crate) const ASSEMBLED: [(&str, usize, Destination); 3] = [
    ("eval", 0, Destination::Output),
    ("mass_and_rhs", 1, Destination::MassAndRhs),
    ("mass_matrix", 2, Destination::Mass),
];

/// What an element kernel computes: the terms of one assembled function (its name) into
/// `ElementTerms`, or the exact derivatives into `ElementJacobians` (reading `qdde` too).
#[derive(Clone, Copy, Debug)]
pub(crate) enum ElementSignature {
    /// The terms of `eval`, `mass_and_rhs` or `mass_matrix`.
    Terms(&'static str),
    /// The derivatives of `jacobians`.
    Jacobians,
    /// The `len` positions of `shapes` into `out: &mut [f64; len]`.
    Shapes(usize),
}

/// One element kernel as every printer prints it: its name, what it computes, its program
/// with the terms added to `out`, which of `p`, `x_e`, `h_e`, `s_e` its DAG reads, the
/// element coordinate of the particle (what `s_e` is computed from) and its documentation.
#[derive(Clone, Debug)]
pub(crate) struct ElementKernel {
    /// E.g. `eval_element`.
    pub(crate) name: String,
    /// What it computes, and so its output type.
    pub(crate) signature: ElementSignature,
    /// The statements, the outputs added to `out`.
    pub(crate) program: Program,
    /// Whether the DAG reads a parameter, `x_e`, `h_e`, `s_e` ([`read_inputs`]).
    pub(crate) reads: (bool, bool, bool, bool),
    /// The element coordinate `s_e = (qe[at] - x_e) / h_e` is computed from.
    pub(crate) at: usize,
    /// The documentation.
    pub(crate) doc: String,
}

impl ElementKernel {
    /// The kernel `name` of `kernel` computing `signature` for `what` (`element`, `particle`,
    /// `beam element`).
    pub(crate) fn new(
        kernel: &Kernel,
        signature: ElementSignature,
        name: &str,
        what: &str,
        at: usize,
        limit: usize,
    ) -> ElementKernel {
        let ops = kernel.dag.op_count();
        let doc = match signature {
            ElementSignature::Shapes(_) => format!(
                "The {what}'s positions of `shapes` on one element from `x_e` to `x_e + h_e`, \
                 written to `out` ({ops})."
            ),
            ElementSignature::Terms(of) => format!(
                "The {what}'s terms of `{of}` on one element from `x_e` to `x_e + h_e`, added to \
                 `out` ({ops})."
            ),
            ElementSignature::Jacobians => format!(
                "The {what}'s terms of `jacobians` on one element from `x_e` to `x_e + h_e`, \
                 added to `out` ({ops})."
            ),
        };
        ElementKernel {
            name: name.to_string(),
            signature,
            program: element_program(kernel, limit),
            reads: read_inputs(&kernel.dag, &kernel.inputs),
            at,
            doc,
        }
    }
}

/// Whether a DAG reads any parameter, `x_e`, `h_e`, `s_e`.
pub(crate) fn read_inputs(dag: &Dag, inputs: &[(String, InputClass)]) -> (bool, bool, bool, bool) {
    let mut used = (false, false, false, false);
    for node in dag.nodes() {
        if let Node::Input(k) = node {
            match inputs[*k].0.as_str() {
                ELEMENT_START => used.1 = true,
                ELEMENT_LENGTH => used.2 = true,
                PARTICLE_LOCAL => used.3 = true,
                n if n.starts_with(SHARED_PREFIX) => {}
                _ if inputs[*k].1 == InputClass::Parameter => used.0 = true,
                _ => {}
            }
        }
    }
    used
}

/// The program of an element kernel with its terms added to `out: &mut ElementTerms`; shared
/// by the Rust and the C printers.
pub(crate) fn element_program(kernel: &Kernel, limit: usize) -> Program {
    let slots = &kernel.slots;
    element_program_into(kernel, limit, &mut |k| local_targets(slots[k]), true)
}

/// The program of an element kernel with output `k` written (`add`: added) to `targets(k)`.
pub(crate) fn element_program_into(
    kernel: &Kernel,
    limit: usize,
    targets: &mut dyn FnMut(usize) -> Vec<Place>,
    add: bool,
) -> Program {
    let refs: Vec<Operand> = kernel
        .inputs
        .iter()
        .map(|(n, class)| element_ref(n, *class, kernel))
        .collect();
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    let mut program = lower(&kernel.dag, &refs, &classes, limit);
    program.write_outputs(&kernel.dag, targets, add);
    program
}

/// How an element kernel refers to one of its inputs (`s_e` is bound at the top of the kernel).
pub(crate) fn element_ref(name: &str, class: InputClass, kernel: &Kernel) -> Operand {
    let index = |n: &str| {
        let i = kernel
            .inputs
            .iter()
            .filter(|(_, c)| *c == InputClass::Coordinate)
            .position(|(c, _)| c == n)
            .unwrap_or(0);
        vec![Index::Literal(i)]
    };
    // The values `element_shared` computed (`lower::element_change`).
    if let Some(k) = name.strip_prefix(SHARED_PREFIX) {
        return Operand::Place(Place::at(
            "shared",
            vec![Index::Literal(k.parse().unwrap_or(0))],
        ));
    }
    Operand::Place(match class {
        _ if name == ELEMENT_START => Place::var("x_e"),
        _ if name == ELEMENT_LENGTH => Place::var("h_e"),
        _ if name == PARTICLE_LOCAL => Place::var("s_e"),
        InputClass::Parameter | InputClass::Input => Place::field("p", name, vec![]),
        InputClass::Coordinate => Place::at("qe", index(name)),
        InputClass::Velocity => Place::at("qde", index(name.strip_suffix("_dot").unwrap_or(name))),
        InputClass::Acceleration => {
            Place::at("qdde", index(name.strip_suffix("_ddot").unwrap_or(name)))
        }
    })
}

/// Where an element kernel's slot goes in `out: &mut ElementTerms`.
fn local_targets(slot: Slot) -> Vec<Place> {
    let lit = Index::Literal;
    let mirrored = |m: &str, i: usize, j: usize| {
        if i == j {
            vec![Place::field("out", m, vec![lit(i), lit(j)])]
        } else {
            vec![
                Place::field("out", m, vec![lit(i), lit(j)]),
                Place::field("out", m, vec![lit(j), lit(i)]),
            ]
        }
    };
    match slot {
        Slot::Mass(i, j) => mirrored("mass", i, j),
        Slot::Stiffness(i, j) => mirrored("stiffness", i, j),
        Slot::Rhs(i) => vec![Place::field("out", "rhs", vec![lit(i)])],
        Slot::Kinetic => vec![Place::field("out", "kinetic", vec![])],
        Slot::Potential => vec![Place::field("out", "potential", vec![])],
        Slot::Derivative(block, i, j) => {
            let field = match block {
                Block::RhsPosition => "rhs_position",
                Block::RhsVelocity => "rhs_velocity",
                Block::MassPosition => "mass_position",
                // Element terms read no inputs.
                Block::RhsInput => return Vec::new(),
            };
            vec![Place::field("out", field, vec![lit(i), lit(j)])]
        }
        Slot::Shape(k) => vec![Place::at("out", vec![lit(k)])],
        Slot::Output(_)
        | Slot::Force(_)
        | Slot::DissipatedPower
        | Slot::Pivot(_)
        | Slot::PivotScale(_)
        | Slot::Acceleration(_) => Vec::new(),
    }
}

/// The program of the terms outside the elements, assigned to `destination`.
pub(crate) fn rest_program(
    rest: &Kernel,
    destination: Destination,
    names: &Names,
    limit: usize,
) -> Program {
    let mut program = dag_program(rest, &rest.dag, limit);
    let slots = &rest.slots;
    program.write_outputs(
        &rest.dag,
        &mut |k| destination.targets(slots[k], names),
        false,
    );
    program
}
