//! The C form of a mesh model's exact Jacobians: the element kernels of the derivatives (the
//! same programs as the Rust module's `jacobians_element` and `jacobians_particle`) and
//! `jacobians` assembling them over the mesh, as in [`crate::emit::element_jacobian`].

use crate::emit::c::assembly::assembled;
use crate::emit::c::element_kernel::element_kernel;
use crate::emit::c::header::record;
use crate::emit::c::syntax::{CNames, Function};
use crate::lower::element::MeshKernels;
use crate::plan::assembly::Assembly;
use crate::plan::element::{ElementKernel, ElementSignature};
use crate::plan::functions::Names;
use crate::plan::mesh::ElementMesh;

/// The `element_jacobians` type.
pub(crate) fn element_jacobians_type(out: &mut String, cn: &CNames) {
    let ne = cn.konst("NE");
    let field = |name: &str, doc: &str| (format!("double {name}[{ne}][{ne}]"), doc.to_string());
    record(
        out,
        "One element's exact derivatives in its own coordinates: rows are element equations, \
         columns element coordinates (`element_dof` maps both to the model's).",
        &cn.item("element_jacobians"),
        &[
            field("rhs_position", "`dr_i/dq_j` of the element's terms."),
            field("rhs_velocity", "`dr_i/dq'_j` of the element's terms."),
            field(
                "mass_position",
                "`sum_k dM_ik/dq_j qdd_k` of the element's terms.",
            ),
        ],
    );
}

/// `jacobians_element`, `jacobians_particle` and the assembled `jacobians`.
pub(crate) fn jacobian_functions(
    mesh: &ElementMesh,
    kernels: &MeshKernels,
    jacobians: &Assembly,
    names: &Names,
    cn: &CNames,
    limit: usize,
    selecting: Option<&str>,
) -> Vec<Function> {
    let mut functions = Vec::new();
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        let plan = ElementKernel::new(
            &set.jacobians,
            ElementSignature::Jacobians,
            &format!("jacobians_{what}"),
            what,
            mesh.at,
            limit,
        );
        functions.extend(element_kernel(&plan, cn));
    }
    functions.extend(assembled(jacobians, names, cn, selecting));
    functions
}
