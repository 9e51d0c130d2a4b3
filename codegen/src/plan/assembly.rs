//! The functions of a mesh model assembled from its element kernels (`eval`, `mass_and_rhs`,
//! `mass_matrix`, `jacobians`), decided once for every printer: what they read, the program
//! of the terms outside the elements, which element kernels each element calls (the
//! particle's only on the element that holds it), which of the element's terms are scattered
//! where, and the documentation. Each printer spells the loop over the elements and the
//! scatter through `element_dof`.

use crate::lower::element::{ElementKernelSet, MeshKernels};
use crate::lower::kernel::Kernel;
use crate::plan::element::{rest_program, ASSEMBLED};
use crate::plan::functions::{Destination, Names, Reads};
use crate::plan::mesh::ElementMesh;
use crate::plan::program::{Place, Program};

/// The shape of one of the element's terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// `NE x NE`, scattered to rows and columns.
    Matrix,
    /// `NE`, scattered to rows.
    Vector,
    /// One number, added.
    Scalar,
}

/// One of the element's terms added into the model's output.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Scatter {
    /// The model's output, e.g. `out.mass`.
    pub(crate) into: Place,
    /// The field of the element's terms, e.g. `mass`.
    pub(crate) from: &'static str,
    /// How it is added.
    pub(crate) shape: Shape,
}

/// One function assembled over the mesh.
#[derive(Clone, Debug)]
pub(crate) struct Assembly {
    /// Its name, e.g. `eval`; the element kernels are `NAME_element` and `NAME_particle`.
    pub(crate) name: &'static str,
    /// What it reads besides its outputs.
    pub(crate) reads: Reads,
    /// Its outputs.
    pub(crate) destination: Destination,
    /// Whether the element kernels compute derivatives (they read the element's `qdde` and
    /// add to `element_jacobians`) rather than terms.
    pub(crate) derivatives: bool,
    /// The terms outside the elements, written to the outputs.
    pub(crate) rest: Program,
    /// Whether there is a particle kernel, called on the element that holds the particle.
    pub(crate) particle: bool,
    /// The model coordinate that selects the particle's element.
    pub(crate) selecting: Option<usize>,
    /// The element's terms scattered into the outputs, in order.
    pub(crate) scatter: Vec<Scatter>,
    /// The documentation.
    pub(crate) doc: String,
    /// The documentation of the terms outside the elements alone as a function of their own
    /// (`NAME_rest`), for a runtime that assembles the element kernels itself; `None` where
    /// there is none.
    pub(crate) rest_doc: Option<String>,
}

impl Assembly {
    /// The name of its element kernel of `what` (`element` or `particle`).
    pub(crate) fn kernel(&self, what: &str) -> String {
        format!("{}_{what}", self.name)
    }

    /// Whether it reads no velocities (the elements' are zero).
    pub(crate) fn configuration(&self) -> bool {
        self.reads == Reads::Configuration
    }
}

/// The kernel of an element kernel set for the assembled function of `kind` (an index of
/// [`ASSEMBLED`]).
pub(crate) fn set_kernel(set: &ElementKernelSet, kind: usize) -> &Kernel {
    [&set.fused, &set.mass_rhs, &set.mass][kind]
}

/// The element's terms each destination receives.
fn scatter(destination: Destination) -> Vec<Scatter> {
    let into = |root: &'static str, field: Option<&str>| match field {
        Some(f) => Place::field(root, f, vec![]),
        None => Place::var(root),
    };
    let s = |into: Place, from: &'static str, shape: Shape| Scatter { into, from, shape };
    match destination {
        Destination::Output => vec![
            s(into("out", Some("mass")), "mass", Shape::Matrix),
            s(into("out", Some("stiffness")), "stiffness", Shape::Matrix),
            s(into("out", Some("rhs")), "rhs", Shape::Vector),
            s(into("out", Some("kinetic")), "kinetic", Shape::Scalar),
            s(into("out", Some("potential")), "potential", Shape::Scalar),
        ],
        Destination::MassAndRhs => vec![
            s(into("mass", None), "mass", Shape::Matrix),
            s(into("rhs", None), "rhs", Shape::Vector),
        ],
        Destination::Jacobians => ["rhs_position", "rhs_velocity", "mass_position"]
            .into_iter()
            .map(|m| s(into("out", Some(m)), m, Shape::Matrix))
            .collect(),
        _ => vec![s(into("out", None), "mass", Shape::Matrix)],
    }
}

/// The four assembled functions of a mesh model, in the order they are defined: `eval`,
/// `mass_and_rhs`, `mass_matrix` ([`ASSEMBLED`]) and `jacobians`.
pub(crate) fn assemblies(
    mesh: &ElementMesh,
    kernels: &MeshKernels,
    names: &Names,
    limit: usize,
) -> (Vec<Assembly>, Assembly) {
    let particle = kernels.particle.is_some() && mesh.selecting.is_some();
    let ops = |set: Option<&ElementKernelSet>, kernel: &dyn Fn(&ElementKernelSet) -> &Kernel| {
        set.map(|s| kernel(s).dag.op_count().to_string())
            .unwrap_or_else(|| "none".into())
    };
    let terms = ASSEMBLED
        .into_iter()
        .map(|(name, kind, destination)| {
            let rest = &kernels.rest[kind];
            let what = match destination {
                Destination::Output => "Evaluates M, K, r, T, V and the outputs at one state.",
                Destination::MassAndRhs => {
                    "Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides \
                     the constant K."
                }
                _ => "Evaluates the mass matrix M(q) alone.",
            };
            let doc = format!(
                "{what} Assembled over the mesh from one element kernel ({} per element, {} for \
                 the particle on its element) and the terms outside the elements ({}).",
                ops(Some(&kernels.element), &|s| set_kernel(s, kind)),
                ops(kernels.particle.as_ref(), &|s| set_kernel(s, kind)),
                rest.dag.op_count()
            );
            let configuration = destination == Destination::Mass;
            Assembly {
                name,
                reads: if configuration {
                    Reads::Configuration
                } else {
                    Reads::State
                },
                destination,
                derivatives: false,
                rest: rest_program(rest, destination, names, limit),
                particle,
                selecting: mesh.selecting,
                scatter: scatter(destination),
                doc,
                rest_doc: (!configuration).then(|| {
                    format!(
                        "The terms of `{name}` outside the elements alone ({}), what a runtime \
                         that assembles the element kernels itself adds to theirs.",
                        rest.dag.op_count()
                    )
                }),
            }
        })
        .collect();
    let rest = &kernels.rest_jacobians;
    let jacobians = Assembly {
        name: "jacobians",
        reads: Reads::StateAndAcceleration,
        destination: Destination::Jacobians,
        derivatives: true,
        rest: rest_program(rest, Destination::Jacobians, names, limit),
        particle,
        selecting: mesh.selecting,
        scatter: scatter(Destination::Jacobians),
        doc: format!(
            "Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one \
             state and acceleration `qdd`, what Newton's method and linearization need. \
             Assembled over the mesh from one element kernel ({} per element, {} for the \
             particle on its element) and the derivatives of the terms outside the elements \
             ({}).",
            kernels.element.jacobians.dag.op_count(),
            ops(kernels.particle.as_ref(), &|s| &s.jacobians),
            rest.dag.op_count()
        ),
        rest_doc: Some(format!(
            "The derivatives of the terms outside the elements alone ({}), what a runtime that \
             assembles the element kernels itself adds to theirs.",
            rest.dag.op_count()
        )),
    };
    (terms, jacobians)
}
