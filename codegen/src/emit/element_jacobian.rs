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

use crate::emit::body::{body, Parts};
use crate::emit::element::{element_kernel, rest_program, ElementSignature};
use crate::emit::functions::{Destination, Emitted, Names, Reads};
use crate::emit::tokens::{argument, doc};
use crate::lower::element::MeshKernels;
use crate::mechanics::ElementEquations;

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
    el: &ElementEquations,
    kernels: &MeshKernels,
    names: &Names,
    limit: usize,
) -> Vec<Emitted> {
    let at = el.particle.as_ref().map_or(0, |(c, _)| *c);
    let mut out = Vec::new();
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        out.push(element_kernel(
            &set.jacobians,
            ElementSignature::Jacobians,
            &format!("jacobians_{what}"),
            what,
            at,
            limit,
        ));
    }
    out.push(assembled(el, kernels, names, limit));
    out
}

/// `jacobians`: zero the output, the derivatives of the terms outside the elements, then each
/// element's (and the particle's on its element) scattered to the model's coordinates.
fn assembled(el: &ElementEquations, kernels: &MeshKernels, names: &Names, limit: usize) -> Emitted {
    let rest = &kernels.rest_jacobians;
    let reads = Reads::StateAndAcceleration;
    let parts = Parts {
        name: "jacobians_rest".into(),
        params: reads.params([true; 5]),
        args: quote!(p, q, qd, inputs, qdd),
    };
    let b = body(
        &rest_program(rest, Destination::Jacobians, names, limit),
        &parts,
    );
    let particle = match (&kernels.particle, &el.particle) {
        (Some(_), Some((c, _))) => {
            let u = names.coordinate(el.dof(0, *c).unwrap_or(0));
            quote! {
                if e == locate(&nodes, q[#u]) {
                    jacobians_particle(p, nodes[e], h_e, &qe, &qde, &qdde, &mut t);
                }
            }
        }
        _ => TokenStream::new(),
    };
    let inputs = argument(b.reads[3] || !b.helpers.is_empty(), "inputs");
    let stmts = &b.statements;
    let doc = doc(&format!(
        "Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one \
         state and acceleration `qdd`, what Newton's method and linearization need. Assembled \
         over the mesh from one element kernel ({} per element, {} for the particle on its \
         element) and the derivatives of the terms outside the elements ({}).",
        kernels.element.jacobians.dag.op_count(),
        kernels
            .particle
            .as_ref()
            .map(|s| s.jacobians.dag.op_count().to_string())
            .unwrap_or_else(|| "none".into()),
        rest.dag.op_count()
    ));
    let lints = crate::emit::functions::lints();
    let scatter = [
        quote!(rhs_position),
        quote!(rhs_velocity),
        quote!(mass_position),
    ]
    .map(|m| {
        quote! {
            for i in 0..NE {
                let Some(gi) = element_dof(e, i) else { continue };
                for j in 0..NE {
                    if let Some(gj) = element_dof(e, j) {
                        out.#m[gi][gj] += t.#m[i][j];
                    }
                }
            }
        }
    });
    let rest_doc = crate::emit::tokens::doc(&format!(
        "The derivatives of the terms outside the elements alone ({}), what a runtime that \
         assembles the element kernels itself adds to theirs.",
        rest.dag.op_count()
    ));
    Emitted {
        item: quote! {
            #rest_doc
            #lints
            #[allow(unused_variables)]
            pub fn jacobians_rest(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                #inputs: &[f64; NU],
                qdd: &[f64; N],
                out: &mut Jacobians,
            ) {
                *out = Jacobians::ZERO;
                #(#stmts)*
            }
            #doc
            #lints
            pub fn jacobians(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                #inputs: &[f64; NU],
                qdd: &[f64; N],
                out: &mut Jacobians,
            ) {
                *out = Jacobians::ZERO;
                #(#stmts)*
                let nodes = mesh_nodes(p);
                let h_e = element_length(p);
                for e in 0..ELEMENTS {
                    let (qe, qde) = element_state(q, qd, e);
                    let (qdde, _) = element_state(qdd, qdd, e);
                    let mut t = ElementJacobians::ZERO;
                    jacobians_element(p, nodes[e], h_e, &qe, &qde, &qdde, &mut t);
                    #particle
                    #(#scatter)*
                }
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}
