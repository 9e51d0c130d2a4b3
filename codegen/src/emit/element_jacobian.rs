//! The exact Jacobians of a mesh model the element way: one kernel of the element's
//! derivatives (and one of the particle's on its element) in the element's coordinates, and
//! `jacobians` assembling them over the mesh around the derivatives of the terms outside the
//! elements, exactly as `mass_and_rhs` assembles M and r. Nothing in it grows with the number
//! of elements.
//!
//! Emitted items: `ElementJacobians` (one element's `dr/dq`, `dr/dq'`, `(dM/dq) qdd` over its
//! `NE` coordinates), `jacobians_element`, `jacobians_particle` and `jacobians`, the same
//! function plain models have.

use proc_macro2::TokenStream;
use quote::quote;

use crate::emit::element::{assembled, element_kernel};
use crate::emit::functions::Emitted;
use crate::lower::element::MeshKernels;
use crate::plan::assembly::Assembly;
use crate::plan::element::{ElementKernel, ElementSignature};
use crate::plan::functions::Names;
use crate::plan::mesh::ElementMesh;

/// The `ElementJacobians` struct and its zero constant.
pub(crate) fn element_jacobians_struct() -> TokenStream {
    quote! {
        /// One element's exact derivatives in its own coordinates: rows are element equations,
        /// columns element coordinates ([`element_dof`] maps both to the model's).
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct ElementJacobians {
            /// `dr_i/dq_j` of the element's terms.
            pub rhs_position: [[f64; NE]; NE],
            /// `dr_i/dq'_j` of the element's terms.
            pub rhs_velocity: [[f64; NE]; NE],
            /// `sum_k dM_ik/dq_j qdd_k` of the element's terms.
            pub mass_position: [[f64; NE]; NE],
        }
        impl ElementJacobians {
            /// All zeros, a buffer to add the derivatives of one element into.
            pub const ZERO: ElementJacobians = ElementJacobians {
                rhs_position: [[0.0; NE]; NE],
                rhs_velocity: [[0.0; NE]; NE],
                mass_position: [[0.0; NE]; NE],
            };
        }
    }
}

/// `jacobians_element`, `jacobians_particle` and the assembled `jacobians`.
pub(crate) fn element_jacobian_functions(
    mesh: &ElementMesh,
    kernels: &MeshKernels,
    jacobians: &Assembly,
    names: &Names,
    limit: usize,
) -> Vec<Emitted> {
    let mut out = Vec::new();
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        out.push(element_kernel(&ElementKernel::new(
            &set.jacobians,
            ElementSignature::Jacobians,
            &format!("jacobians_{what}"),
            what,
            mesh.at,
            limit,
        )));
    }
    out.push(assembled(jacobians, names));
    out
}
