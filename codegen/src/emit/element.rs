//! The kernel module of a mesh model: element kernels, the assembly loops over the mesh and the
//! element lookup. Nothing in it grows with the number of elements (FFCx and TSFC do the same:
//! one `tabulate_tensor` per element type, the assembly outside it).
//!
//! Emitted items besides the model-level ones: `NE` (coordinates of one element), `ElementTerms`
//! (one element's M, K, r, T, V), `element_dof` (where element coordinate `i` of element `e`
//! goes in the model), `element_state`, one kernel per kind for the beam element and for the
//! particle on its element (`*_element`, `*_particle`), and `eval`, `mass_and_rhs`,
//! `mass_matrix` as loops over the elements adding the terms outside the elements.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use crate::emit::body::{body, operand, place, Body, Parts};
use crate::emit::element_change::change_functions;
use crate::emit::functions::{lints, Emitted};
use crate::emit::mesh::locate_items;
use crate::emit::tokens::{argument, doc, ident};
use crate::lower::element::MeshKernels;
use crate::plan::assembly::{set_kernel, Assembly, Scatter, Shape};
use crate::plan::element::{ElementKernel, ElementSignature, ASSEMBLED};
use crate::plan::functions::{Destination, Names};
use crate::plan::mesh::{ElementMesh, IntExpr};

/// The mesh constants, node values, lookup and element coordinate map.
pub(crate) fn element_mesh_items(mesh: &ElementMesh, names: &Names) -> TokenStream {
    let parts = Parts {
        name: "mesh_nodes".into(),
        params: quote!(p: &Params),
        args: quote!(p),
    };
    let b = body(&mesh.nodes, &parts);
    let p = argument(b.reads[0], "p");
    let (lower, span) = (operand(&mesh.lower), operand(&mesh.span));
    let stmts = &b.statements;
    let selecting = mesh.selecting.map(|g| names.coordinate(g));
    let element_coordinate = match &selecting {
        Some(s) => quote!(Some(#s)),
        None => quote!(None),
    };
    let ne = Literal::usize_unsuffixed(mesh.ne);
    let nelements = Literal::usize_unsuffixed(mesh.elements);
    let field = names.coordinate(mesh.field_start);
    let others = mesh.others.iter().map(|g| names.coordinate(*g));
    let others_len = Literal::usize_unsuffixed(mesh.others.len());
    let locate = match selecting {
        Some(s) => locate_items(&s, &quote!(ELEMENTS + 1)),
        None => quote! {
            /// Nothing selects an element: every element's terms apply.
            pub fn element_of(_p: &Params, _q: &[f64; N]) -> Option<usize> {
                Some(0)
            }
        },
    };
    let local = Literal::usize_unsuffixed(mesh.dof.local);
    let (node, field_dof, other) = (
        int_expr(&mesh.dof.node),
        int_expr(&mesh.dof.field),
        int_expr(&mesh.dof.other),
    );
    quote! {
        /// Number of mesh elements.
        pub const ELEMENTS: usize = #nelements;
        /// The coordinate that selects the mesh element whose particle terms apply.
        pub const ELEMENT_COORDINATE: Option<usize> = #element_coordinate;
        /// Coordinates of one element: deflection and slope of its two nodes, then the
        /// model's coordinates that are not the field's ([`ELEMENT_OTHERS`]).
        pub const NE: usize = #ne;
        /// The model index of the field's first coordinate; node `k` (from 1) has its
        /// deflection at `FIELD_START + 2 (k - 1)` and its slope next to it.
        pub const FIELD_START: usize = #field;
        /// The model indices of the element coordinates after the four of the field.
        pub const ELEMENT_OTHERS: [usize; #others_len] = [#(#others),*];
        /// The mesh nodes, increasing: element `e` spans `nodes[e] ..= nodes[e + 1]`.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        pub fn mesh_nodes(#p: &Params) -> [f64; ELEMENTS + 1] {
            #(#stmts)*
            let (lower, span) = (#lower, #span);
            let mut nodes = [0.0; ELEMENTS + 1];
            for (k, x) in nodes.iter_mut().enumerate() {
                *x = lower + (k as f64 / ELEMENTS as f64) * span;
            }
            nodes
        }
        /// The element length.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        pub fn element_length(#p: &Params) -> f64 {
            #(#stmts)*
            (1.0 / ELEMENTS as f64) * #span
        }
        /// The model coordinate of coordinate `i` of element `e`; `None` at the clamped node 0.
        pub const fn element_dof(e: usize, i: usize) -> Option<usize> {
            if i < #local {
                let node = #node;
                if node == 0 {
                    None
                } else {
                    Some(#field_dof)
                }
            } else if #other < ELEMENT_OTHERS.len() {
                Some(ELEMENT_OTHERS[#other])
            } else {
                None
            }
        }
        /// The coordinates and velocities of element `e` (zero at the clamped node).
        pub fn element_state(q: &[f64; N], qd: &[f64; N], e: usize) -> ([f64; NE], [f64; NE]) {
            let (mut qe, mut qde) = ([0.0; NE], [0.0; NE]);
            for i in 0..NE {
                if let Some(g) = element_dof(e, i) {
                    qe[i] = q[g];
                    qde[i] = qd[g];
                }
            }
            (qe, qde)
        }
        /// One element's terms in its own coordinates.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct ElementTerms {
            /// Element mass matrix, symmetric.
            pub mass: [[f64; NE]; NE],
            /// Element stiffness.
            pub stiffness: [[f64; NE]; NE],
            /// Element right-hand side.
            pub rhs: [f64; NE],
            /// Element kinetic energy.
            pub kinetic: f64,
            /// Element potential energy.
            pub potential: f64,
        }
        impl ElementTerms {
            /// All zeros, a buffer to add the terms of one element into.
            pub const ZERO: ElementTerms = ElementTerms {
                mass: [[0.0; NE]; NE],
                stiffness: [[0.0; NE]; NE],
                rhs: [0.0; NE],
                kinetic: 0.0,
                potential: 0.0,
            };
        }
        #locate
    }
}

/// An integer expression of the plan as Rust, parenthesized where precedence needs it.
fn int_expr(e: &IntExpr) -> TokenStream {
    let child = |c: &IntExpr, tighter: bool| {
        let t = int_expr(c);
        if c.precedence() < e.precedence() || (tighter && c.precedence() == e.precedence()) {
            quote!((#t))
        } else {
            t
        }
    };
    match e {
        IntExpr::Var(n) => {
            let n = ident(n);
            quote!(#n)
        }
        IntExpr::Literal(k) => {
            let k = Literal::usize_unsuffixed(*k);
            quote!(#k)
        }
        IntExpr::Const(n) => {
            let n = ident(n);
            quote!(#n)
        }
        IntExpr::Add(a, b) => {
            let (a, b) = (child(a, false), child(b, false));
            quote!(#a + #b)
        }
        IntExpr::Sub(a, b) => {
            let (a, b) = (child(a, false), child(b, true));
            quote!(#a - #b)
        }
        IntExpr::Mul(a, b) => {
            let (a, b) = (child(a, false), child(b, true));
            quote!(#a * #b)
        }
        IntExpr::Div(a, b) => {
            let (a, b) = (child(a, false), child(b, true));
            quote!(#a / #b)
        }
        IntExpr::Rem(a, b) => {
            let (a, b) = (child(a, false), child(b, true));
            quote!(#a % #b)
        }
    }
}

/// The element kernels and the assembled `eval`, `mass_and_rhs` and `mass_matrix`.
pub(crate) fn element_functions(
    mesh: &ElementMesh,
    kernels: &MeshKernels,
    assemblies: &[Assembly],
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
        for (name, kind, _) in ASSEMBLED {
            out.push(element_kernel(&ElementKernel::new(
                set_kernel(set, kind),
                ElementSignature::Terms(name),
                &format!("{name}_{what}"),
                what,
                mesh.at,
                limit,
            )));
        }
    }
    out.extend(change_functions(&kernels.change, limit));
    out.extend(assemblies.iter().map(|a| assembled(a, names)));
    out
}

/// One element kernel: `fn NAME(p, x_e, h_e, qe, qde, out: &mut ElementTerms)` (with `qdde`
/// before `out: &mut ElementJacobians` for the derivatives), adding its terms.
pub(crate) fn element_kernel(plan: &ElementKernel) -> Emitted {
    let (signature, name, at) = (plan.signature, plan.name.as_str(), plan.at);
    let used = plan.reads;
    let jacobians = matches!(signature, ElementSignature::Jacobians);
    let (qdde_param, qdde_arg) = if jacobians {
        (quote!(, qdde: &[f64; NE]), quote!(, qdde))
    } else {
        (TokenStream::new(), TokenStream::new())
    };
    // The parts of a split kernel get `s_e` from the kernel that bound it.
    let parts = if used.3 {
        Parts {
            name: name.into(),
            params: quote!(p: &Params, x_e: f64, h_e: f64, s_e: f64, qe: &[f64; NE], qde: &[f64; NE] #qdde_param),
            args: quote!(p, x_e, h_e, s_e, qe, qde #qdde_arg),
        }
    } else {
        Parts {
            name: name.into(),
            params: quote!(p: &Params, x_e: f64, h_e: f64, qe: &[f64; NE], qde: &[f64; NE] #qdde_param),
            args: quote!(p, x_e, h_e, qe, qde #qdde_arg),
        }
    };
    let mut b: Body = body(&plan.program, &parts);
    if used.3 {
        let at = Literal::usize_unsuffixed(at);
        b.statements
            .insert(0, quote!(let s_e = (qe[#at] - x_e) / h_e;));
    }
    let p = argument(used.0 || !b.helpers.is_empty(), "p");
    let x_e = argument(used.1 || used.3 || !b.helpers.is_empty(), "x_e");
    let h_e = argument(used.2 || used.3 || !b.helpers.is_empty(), "h_e");
    let qe = argument(b.reads[1] || used.3 || !b.helpers.is_empty(), "qe");
    let qde = argument(b.reads[2] || !b.helpers.is_empty(), "qde");
    let (qdde, out_type) = match signature {
        ElementSignature::Terms(_) => (TokenStream::new(), quote!(ElementTerms)),
        ElementSignature::Jacobians => {
            let qdde = argument(b.reads[4] || !b.helpers.is_empty(), "qdde");
            (quote!(#qdde: &[f64; NE],), quote!(ElementJacobians))
        }
        ElementSignature::Shapes(len) => {
            let len = Literal::usize_unsuffixed(len);
            (TokenStream::new(), quote!([f64; #len]))
        }
    };
    let f = ident(name);
    let lints = lints();
    let doc = doc(&plan.doc);
    let stmts = &b.statements;
    Emitted {
        item: quote! {
            #doc
            #lints
            pub fn #f(#p: &Params, #x_e: f64, #h_e: f64, #qe: &[f64; NE], #qde: &[f64; NE], #qdde out: &mut #out_type) {
                #(#stmts)*
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}

/// An assembled function: zero the outputs, the terms outside the elements, then each
/// element's (and the particle's on its element) scattered to the model's coordinates; and,
/// where the plan has one, the terms outside the elements alone as `NAME_rest`.
pub(crate) fn assembled(a: &Assembly, names: &Names) -> Emitted {
    let parts = Parts {
        name: format!("{}_rest", a.name),
        params: a.reads.params([true; 5]),
        args: a.reads.args(&[]),
    };
    let b = body(&a.rest, &parts);
    let mut used = [true; 5];
    used[3] = b.reads[3];
    let params = a.reads.params(used);
    let outputs: Vec<TokenStream> = a
        .destination
        .outputs()
        .into_iter()
        .map(|(n, ty)| {
            let n = ident(n);
            quote!(#n: #ty)
        })
        .collect();
    let zero = match a.destination {
        Destination::Output => quote!(*out = Output::ZERO;),
        Destination::MassAndRhs => quote!(*mass = [[0.0; N]; N]; *rhs = [0.0; N];),
        Destination::Jacobians => quote!(*out = Jacobians::ZERO;),
        _ => quote!(*out = [[0.0; N]; N];),
    };
    let stmts = &b.statements;
    let lints = lints();
    let rest_item = a.rest_doc.as_ref().map(|rest_doc| {
        let rest_f = format_ident!("{}_rest", a.name);
        let rest_doc = doc(rest_doc);
        quote! {
            #rest_doc
            #lints
            #[allow(unused_variables)]
            pub fn #rest_f(#params, #(#outputs),*) {
                #zero
                #(#stmts)*
            }
        }
    });
    let element = ident(&a.kernel("element"));
    let (qdde, qdde_arg, terms) = if a.derivatives {
        (
            quote!(let (qdde, _) = element_state(qdd, qdd, e);),
            quote!(&qdde,),
            quote!(ElementJacobians),
        )
    } else {
        (TokenStream::new(), TokenStream::new(), quote!(ElementTerms))
    };
    let particle = match (a.particle, a.selecting) {
        (true, Some(g)) => {
            let call = ident(&a.kernel("particle"));
            let u = names.coordinate(g);
            quote! {
                if e == locate(&nodes, q[#u]) {
                    #call(p, nodes[e], h_e, &qe, &qde, #qdde_arg &mut t);
                }
            }
        }
        _ => TokenStream::new(),
    };
    let qd = if a.configuration() {
        quote!(&[0.0; N])
    } else {
        quote!(qd)
    };
    let scatter = a.scatter.iter().map(scatter);
    let f: Ident = ident(a.name);
    let doc = doc(&a.doc);
    Emitted {
        item: quote! {
            #rest_item
            #doc
            #lints
            pub fn #f(#params, #(#outputs),*) {
                #zero
                #(#stmts)*
                let nodes = mesh_nodes(p);
                let h_e = element_length(p);
                for e in 0..ELEMENTS {
                    let (qe, qde) = element_state(q, #qd, e);
                    #qdde
                    let mut t = #terms::ZERO;
                    #element(p, nodes[e], h_e, &qe, &qde, #qdde_arg &mut t);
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

/// One of the element's terms `t` added into the model's output through `element_dof`.
fn scatter(s: &Scatter) -> TokenStream {
    let into = place(&s.into);
    let from = ident(s.from);
    match s.shape {
        Shape::Matrix => quote! {
            for i in 0..NE {
                let Some(gi) = element_dof(e, i) else { continue };
                for j in 0..NE {
                    if let Some(gj) = element_dof(e, j) {
                        #into[gi][gj] += t.#from[i][j];
                    }
                }
            }
        },
        Shape::Vector => quote! {
            for i in 0..NE {
                if let Some(gi) = element_dof(e, i) {
                    #into[gi] += t.#from[i];
                }
            }
        },
        Shape::Scalar => quote!(#into += t.#from;),
    }
}
