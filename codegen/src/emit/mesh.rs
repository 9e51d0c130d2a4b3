//! The mesh items of a kernel module: element count, selecting coordinate, node values and the
//! emitted element lookup, or their one-element stand-ins for a model without a mesh.
//!
//! The emitted `locate` is the generated form of [`crate::mechanics::mesh::locate`], the rule
//! every consumer of a mesh follows: the lower element at a shared node, the end elements
//! outside; [`locate_items`] is the only place that writes it.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use crate::emit::body::Parts;
use crate::emit::error::EmitError;
use crate::emit::functions::dag_body;
use crate::emit::tokens::{doc, ident};
use crate::lower::kernel::{ElementKernels, Kernel};
use crate::mechanics::EquationsOfMotion;

/// The expression of the element that holds the state, as the kernel functions `match` on it.
pub(crate) fn select(selecting: &Ident) -> TokenStream {
    quote!(locate(&mesh_nodes(p), q[#selecting]))
}

/// The mesh items: element count, selecting coordinate, node values and element lookup.
pub(crate) fn mesh_items(
    eom: &EquationsOfMotion,
    el: &ElementKernels,
    kernel: &Kernel,
    limit: usize,
    selecting: &Ident,
) -> Result<TokenStream, EmitError> {
    let parts = Parts {
        name: "mesh_nodes".into(),
        params: quote!(p: &Params),
        args: quote!(p),
    };
    let b = dag_body(kernel, &el.nodes, limit, &parts);
    if b.reads[1..].iter().any(|r| *r) {
        return Err(EmitError::MovingMesh {
            model: eom.name.clone(),
        });
    }
    let p = if b.reads[0] { ident("p") } else { ident("_p") };
    let values: Vec<&TokenStream> = el.nodes.outputs().iter().map(|&o| &b.operands[o]).collect();
    let stmts = &b.statements;
    let helpers = &b.helpers;
    let ne = Literal::usize_unsuffixed(el.pieces.len());
    let nn = Literal::usize_unsuffixed(el.pieces.len() + 1);
    let locate = locate_items(selecting, &nn);
    Ok(quote! {
        /// Number of mesh elements.
        pub const ELEMENTS: usize = #ne;
        /// The coordinate that selects the mesh element whose terms apply.
        pub const ELEMENT_COORDINATE: Option<usize> = Some(#selecting);
        /// The mesh nodes, increasing: element `e` spans `nodes[e] ..= nodes[e + 1]`.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        pub fn mesh_nodes(#p: &Params) -> [f64; #nn] {
            #(#stmts)*
            [#(#values),*]
        }
        #locate
        #(#helpers)*
    })
}

/// `element_of` and `locate`: [`crate::mechanics::mesh::locate`] as emitted code over `nn`
/// nodes, the inside test public and the element index private.
pub(crate) fn locate_items(selecting: &Ident, nn: &dyn quote::ToTokens) -> TokenStream {
    quote! {
        /// The element that holds the selecting coordinate (the lower one at a shared node), or
        /// `None` outside the mesh, where the kernels extrapolate with the end element.
        pub fn element_of(p: &Params, q: &[f64; N]) -> Option<usize> {
            let nodes = mesh_nodes(p);
            let x = q[#selecting];
            if x >= nodes[0] && x <= nodes[ELEMENTS] {
                Some(locate(&nodes, x))
            } else {
                None
            }
        }
        /// The element of `x` by the nodes it passes; the end elements outside the mesh.
        fn locate(nodes: &[f64; #nn], x: f64) -> usize {
            nodes[1..ELEMENTS].iter().take_while(|b| x > **b).count()
        }
    }
}

/// The mesh items of a model without a mesh: one element, the whole line.
pub(crate) fn no_mesh_items(eom: &EquationsOfMotion) -> TokenStream {
    let doc = doc(&format!(
        "The model `{}` has no mesh: everything lies in its one element.",
        eom.name
    ));
    quote!(
        /// Number of mesh elements; one without a mesh.
        pub const ELEMENTS: usize = 1;
        /// The coordinate that selects the mesh element, if any.
        pub const ELEMENT_COORDINATE: Option<usize> = None;
        #doc
        pub fn element_of(_p: &Params, _q: &[f64; N]) -> Option<usize> {
            Some(0)
        }
        /// The nodes of the one element without a mesh: the whole line.
        pub fn mesh_nodes(_p: &Params) -> [f64; 2] {
            [f64::NEG_INFINITY, f64::INFINITY]
        }
    )
}
