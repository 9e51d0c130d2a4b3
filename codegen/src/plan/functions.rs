//! The kernel functions of a model described as data: each [`KernelFunction`] names its kernel,
//! what it reads ([`Reads`]), where each output goes ([`Destination`]) and its documentation;
//! and the program of each, its outputs assigned to named places. Every printer prints these
//! (`emit::functions` as Rust, `emit::c::kernels` as C).
//!
//! To emit a new kernel function, build its [`Kernel`] in [`Kernels`], add a [`Destination`]
//! (its output parameters and where each [`Slot`] is written) and one entry to
//! [`kernel_functions`]; each printer spells the destination's parameters.

use crate::lower::dag::{Dag, InputClass};
use crate::lower::kernel::{Block, Kernel, Slot};
use crate::lower::kernels::Kernels;
use crate::mechanics::EquationsOfMotion;
use crate::plan::program::{lower, Index, Operand, Place, Program};

/// The argument names of every kernel function, in order.
pub(crate) const ARGUMENTS: [&str; 5] = ["p", "q", "qd", "inputs", "qdd"];

/// What a kernel function reads besides its outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Reads {
    /// `p, q, qd, inputs`: parameters, the full state and the inputs.
    State,
    /// `p, q, qd`: parameters and the state, no inputs.
    Motion,
    /// `p, q`: parameters and coordinates only.
    Configuration,
    /// `p, q, qd, inputs, qdd`: the state, the inputs and the accelerations.
    StateAndAcceleration,
}

impl Reads {
    /// How many of [`ARGUMENTS`] the function takes.
    pub(crate) fn count(self) -> usize {
        match self {
            Reads::State => 4,
            Reads::Motion => 3,
            Reads::Configuration => 2,
            Reads::StateAndAcceleration => 5,
        }
    }
}

/// Where the outputs of a kernel function go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Destination {
    /// One `out: &mut Output` holding M, K, r, T, V and the named outputs.
    Output,
    /// `mass: &mut [[f64; N]; N]` and `rhs: &mut [f64; N]`.
    MassAndRhs,
    /// `out: &mut [[f64; N]; N]`, the mass matrix.
    Mass,
    /// `out: &mut [f64; N]`, the generalized forces.
    Forces,
    /// `out: &mut f64`, the dissipated power.
    Power,
    /// `out: &mut Jacobians`, the exact derivatives.
    Jacobians,
    /// `out: &mut [f64; NS]`, the positions of the shapes.
    Shapes,
}

impl Destination {
    /// The places one output is written to: both mirror entries of a symmetric matrix, none
    /// for a slot this function does not hold.
    pub(crate) fn targets(self, slot: Slot, names: &Names) -> Vec<Place> {
        let coordinate = |i: usize| Index::Coordinate(names.coordinates[i].clone());
        let out = |field: &str, index| vec![Place::field("out", field, index)];
        match (self, slot) {
            (Destination::Output, Slot::Mass(i, j)) => names.mirrored("out", Some("mass"), i, j),
            (Destination::Output, Slot::Stiffness(i, j)) => {
                names.mirrored("out", Some("stiffness"), i, j)
            }
            (Destination::Output, Slot::Rhs(i) | Slot::Force(i)) => out("rhs", vec![coordinate(i)]),
            (Destination::Output, Slot::Kinetic) => out("kinetic", vec![]),
            (Destination::Output, Slot::Potential) => out("potential", vec![]),
            (Destination::Output, Slot::DissipatedPower) => out("dissipated_power", vec![]),
            (Destination::Output, Slot::Output(k)) => {
                out("outputs", vec![Index::Output(names.outputs[k].clone())])
            }
            (Destination::MassAndRhs, Slot::Mass(i, j)) => names.mirrored("mass", None, i, j),
            (Destination::MassAndRhs, Slot::Rhs(i)) => vec![Place::at("rhs", vec![coordinate(i)])],
            (Destination::Mass, Slot::Mass(i, j)) => names.mirrored("out", None, i, j),
            (Destination::Forces, Slot::Force(i)) => vec![Place::at("out", vec![coordinate(i)])],
            (Destination::Power, Slot::DissipatedPower) => vec![Place::deref("out")],
            (Destination::Shapes, Slot::Shape(k)) => {
                vec![Place::at("out", vec![Index::Literal(k)])]
            }
            (Destination::Jacobians, Slot::Derivative(block, i, j)) => {
                let field = match block {
                    Block::RhsPosition => "rhs_position",
                    Block::RhsVelocity => "rhs_velocity",
                    Block::MassPosition => "mass_position",
                    Block::RhsInput => {
                        let k = Index::Input(names.inputs[j].clone());
                        return out("rhs_input", vec![coordinate(i), k]);
                    }
                };
                out(field, vec![coordinate(i), coordinate(j)])
            }
            _ => Vec::new(),
        }
    }
}

/// One emitted kernel function.
pub(crate) struct KernelFunction<'a> {
    /// Its name, also the prefix of its parts and element functions.
    pub(crate) name: &'static str,
    /// The DAGs it evaluates.
    pub(crate) kernel: &'a Kernel,
    /// Its arguments before the outputs.
    pub(crate) reads: Reads,
    /// Its outputs.
    pub(crate) destination: Destination,
    /// Its documentation.
    pub(crate) doc: String,
}

/// Every kernel function of a model, in the order they are emitted.
pub(crate) fn kernel_functions(kernels: &Kernels) -> Vec<KernelFunction<'_>> {
    let mut functions = vec![
        KernelFunction {
            name: "eval",
            kernel: &kernels.fused,
            reads: Reads::State,
            destination: Destination::Output,
            doc: format!(
                "Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, \
                 sharing every temporary ({}).",
                kernels.fused.dag.op_count()
            ),
        },
        KernelFunction {
            name: "mass_and_rhs",
            kernel: &kernels.mass_rhs,
            reads: Reads::State,
            destination: Destination::MassAndRhs,
            doc: format!(
                "Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the \
                 constant K ({}).",
                kernels.mass_rhs.dag.op_count()
            ),
        },
        KernelFunction {
            name: "mass_matrix",
            kernel: &kernels.mass,
            reads: Reads::Configuration,
            destination: Destination::Mass,
            doc: format!(
                "Evaluates the mass matrix M(q) alone ({}).",
                kernels.mass.dag.op_count()
            ),
        },
        KernelFunction {
            name: "generalized_forces",
            kernel: &kernels.forces,
            reads: Reads::State,
            destination: Destination::Forces,
            doc: "Evaluates the generalized forces Q of the inputs and `force` items (part of r)."
                .into(),
        },
        dissipated_power(&kernels.dissipation),
    ];
    if let Some(jacobians) = &kernels.jacobians {
        functions.push(KernelFunction {
            name: "jacobians",
            kernel: jacobians,
            reads: Reads::StateAndAcceleration,
            destination: Destination::Jacobians,
            doc: format!(
                "Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at \
                 one state and acceleration `qdd`, what Newton's method and linearization need \
                 ({}).",
                jacobians.dag.op_count()
            ),
        });
    }
    if let Some(kernel) = &kernels.shapes {
        functions.push(shapes(kernel));
    }
    functions
}

/// The function of the shapes' positions, emitted for every model (with or without a mesh).
pub(crate) fn shapes(kernel: &Kernel) -> KernelFunction<'_> {
    KernelFunction {
        name: "shapes",
        kernel,
        reads: Reads::Configuration,
        destination: Destination::Shapes,
        doc: "Evaluates the positions of the `shape` items (`x`, `y` and, for a shape in \
              space, `z` of each point, shape after shape), what pictures of the arm draw."
            .into(),
    }
}

/// The function of the dissipated power, emitted for every model (with or without a mesh).
pub(crate) fn dissipated_power(kernel: &Kernel) -> KernelFunction<'_> {
    KernelFunction {
        name: "dissipated_power",
        kernel,
        reads: Reads::Motion,
        destination: Destination::Power,
        doc: "Evaluates the power `q' . dD/dq'` the dissipation function `D` takes out of the \
              system (zero without `dissipation` items), so that `d(T + V)/dt = Q . q' - P`."
            .into(),
    }
}

/// The names the kernel code indexes with, as declared (each syntax spells its constants).
pub(crate) struct Names {
    /// One per coordinate, e.g. `theta`.
    pub(crate) coordinates: Vec<String>,
    /// One per named output, e.g. `tip`.
    pub(crate) outputs: Vec<String>,
    /// One per input, e.g. `tau`.
    pub(crate) inputs: Vec<String>,
}

impl Names {
    /// The names of a model.
    pub(crate) fn of(eom: &EquationsOfMotion) -> Names {
        Names {
            coordinates: eom
                .coordinate_names()
                .iter()
                .map(|c| c.to_string())
                .collect(),
            outputs: eom
                .outputs
                .iter()
                .map(|(d, _)| d.name.name.clone())
                .collect(),
            inputs: eom.input_names().iter().map(|n| n.to_string()).collect(),
        }
    }

    /// `root.field[i][j]`, and `[j][i]` off the diagonal.
    fn mirrored(&self, root: &'static str, field: Option<&str>, i: usize, j: usize) -> Vec<Place> {
        let at = |a: usize, b: usize| {
            let index = vec![
                Index::Coordinate(self.coordinates[a].clone()),
                Index::Coordinate(self.coordinates[b].clone()),
            ];
            match field {
                Some(f) => Place::field(root, f, index),
                None => Place::at(root, index),
            }
        };
        if i == j {
            vec![at(i, j)]
        } else {
            vec![at(i, j), at(j, i)]
        }
    }
}

/// How the kernel code refers to one input of a DAG.
pub(crate) fn input_refs(kernel: &Kernel) -> Vec<Operand> {
    kernel
        .inputs
        .iter()
        .map(|(name, class)| {
            let strip = |suffix: &str| name.strip_suffix(suffix).unwrap_or(name).to_string();
            Operand::Place(match class {
                InputClass::Parameter => Place::field("p", name, vec![]),
                InputClass::Coordinate => Place::at("q", vec![Index::Coordinate(name.clone())]),
                InputClass::Velocity => Place::at("qd", vec![Index::Coordinate(strip("_dot"))]),
                InputClass::Input => Place::at("inputs", vec![Index::Input(name.clone())]),
                InputClass::Acceleration => {
                    Place::at("qdd", vec![Index::Coordinate(strip("_ddot"))])
                }
            })
        })
        .collect()
}

/// The program of `dag` over the kernel's inputs.
pub(crate) fn dag_program(kernel: &Kernel, dag: &Dag, limit: usize) -> Program {
    let refs = input_refs(kernel);
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    lower(dag, &refs, &classes, limit)
}

/// The program of one of a function's DAGs (its own or an element's) with every output
/// assigned to its targets, or added to them with `add`; and whether it writes anything.
pub(crate) fn function_program(
    f: &KernelFunction<'_>,
    dag: &Dag,
    limit: usize,
    names: &Names,
    add: bool,
) -> (Program, bool) {
    let mut program = dag_program(f.kernel, dag, limit);
    // An element's outputs start at the kernel's first output its pieces add to.
    let first = match (&f.kernel.elements, add) {
        (Some(el), true) => el.first,
        _ => 0,
    };
    let slots = &f.kernel.slots[first..];
    let writes = program.write_outputs(dag, &mut |k| f.destination.targets(slots[k], names), add);
    (program, writes)
}
