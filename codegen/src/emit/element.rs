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

use crate::emit::body::{body, Body, Parts};
use crate::emit::element_change::change_functions;
use crate::emit::error::EmitError;
use crate::emit::functions::{dag_body, dag_program, lints, Destination, Emitted, Names};
use crate::emit::mesh::locate_items;
use crate::emit::program::{lower, Index, Operand, Place, Program};
use crate::emit::tokens::{argument, doc, ident};
use crate::lang::sema::{ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL};
use crate::lower::cse;
use crate::lower::dag::{Dag, InputClass, Node};
use crate::lower::element::MeshKernels;
use crate::lower::element_change::SHARED_PREFIX;
use crate::lower::kernel::{Block, Kernel, Slot};
use crate::mechanics::{ElementEquations, EquationsOfMotion};

/// The three assembled functions: name, kernel index in [`MeshKernels::rest`], destination.
const ASSEMBLED: [(&str, usize, Destination); 3] = [
    ("eval", 0, Destination::Output),
    ("mass_and_rhs", 1, Destination::MassAndRhs),
    ("mass_matrix", 2, Destination::Mass),
];

/// The mesh constants, node values, lookup and element coordinate map.
pub(crate) fn element_mesh_items(
    eom: &EquationsOfMotion,
    el: &ElementEquations,
    names: &Names,
    limit: usize,
) -> Result<TokenStream, EmitError> {
    let inputs = Kernel::state_inputs(eom);
    let span = el.step.scale(&crate::algebra::rational::Rational::integer(
        el.elements as i64,
    ));
    let dag = cse::optimise(&inputs, &[el.lower.clone(), span])?;
    let kernel = Kernel {
        inputs,
        slots: Vec::new(),
        dag: dag.clone(),
        elements: None,
    };
    let parts = Parts {
        name: "mesh_nodes".into(),
        params: quote!(p: &Params),
        args: quote!(p),
    };
    let b = dag_body(&kernel, &dag, limit, &parts);
    if b.reads[1..].iter().any(|r| *r) {
        return Err(EmitError::MovingMesh {
            model: eom.name.clone(),
        });
    }
    let p = argument(b.reads[0], "p");
    let (lower, span) = (&b.operands[dag.outputs()[0]], &b.operands[dag.outputs()[1]]);
    let stmts = &b.statements;
    let (c, _) = el
        .particle
        .as_ref()
        .map_or((None, ()), |(c, _)| (el.dof(0, *c), ()));
    let selecting = c.map(|g| names.coordinate(g));
    let element_coordinate = match &selecting {
        Some(s) => quote!(Some(#s)),
        None => quote!(None),
    };
    let ne = Literal::usize_unsuffixed(el.coordinates.len());
    let nelements = Literal::usize_unsuffixed(el.elements);
    let field = names.coordinate(el.field_start);
    let others = el.global.iter().map(|g| names.coordinate(*g));
    let others_len = Literal::usize_unsuffixed(el.global.len());
    let locate = match selecting {
        Some(s) => locate_items(&s, &quote!(ELEMENTS + 1)),
        None => quote! {
            /// Nothing selects an element: every element's terms apply.
            pub fn element_of(_p: &Params, _q: &[f64; N]) -> Option<usize> {
                Some(0)
            }
        },
    };
    Ok(quote! {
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
            if i < 4 {
                let node = e + i / 2;
                if node == 0 {
                    None
                } else {
                    Some(FIELD_START + 2 * (node - 1) + i % 2)
                }
            } else if i - 4 < ELEMENT_OTHERS.len() {
                Some(ELEMENT_OTHERS[i - 4])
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
    })
}

/// The element kernels and the assembled `eval`, `mass_and_rhs` and `mass_matrix`.
pub(crate) fn element_functions(
    eom: &EquationsOfMotion,
    el: &ElementEquations,
    kernels: &MeshKernels,
    names: &Names,
    limit: usize,
) -> Vec<Emitted> {
    let mut out = Vec::new();
    let at = el.particle.as_ref().map_or(0, |(c, _)| *c);
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        for (name, kind, _) in ASSEMBLED {
            let kernel = [&set.fused, &set.mass_rhs, &set.mass][kind];
            let signature = ElementSignature::Terms(name);
            out.push(element_kernel(
                kernel,
                signature,
                &format!("{name}_{what}"),
                what,
                at,
                limit,
            ));
        }
    }
    out.extend(change_functions(&kernels.change, limit));
    for (name, kind, destination) in ASSEMBLED {
        out.push(assembled(
            eom,
            el,
            kernels,
            names,
            limit,
            name,
            kind,
            destination,
        ));
    }
    out
}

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

/// One element kernel: `fn NAME(p, x_e, h_e, qe, qde, out: &mut ElementTerms)` (with `qdde`
/// before `out: &mut ElementJacobians` for the derivatives), adding its terms; `at` is the
/// element coordinate of the particle (what `s_e` is computed from).
pub(crate) fn element_kernel(
    kernel: &Kernel,
    signature: ElementSignature,
    name: &str,
    what: &str,
    at: usize,
    limit: usize,
) -> Emitted {
    let used = read_inputs(&kernel.dag, &kernel.inputs);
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
    let mut b: Body = body(&element_program(kernel, limit), &parts);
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
    let (qdde, out_type, of) = match signature {
        ElementSignature::Terms(of) => (TokenStream::new(), quote!(ElementTerms), of),
        ElementSignature::Jacobians => {
            let qdde = argument(b.reads[4] || !b.helpers.is_empty(), "qdde");
            (
                quote!(#qdde: &[f64; NE],),
                quote!(ElementJacobians),
                "jacobians",
            )
        }
        ElementSignature::Shapes(len) => {
            let len = Literal::usize_unsuffixed(len);
            (TokenStream::new(), quote!([f64; #len]), "shapes")
        }
    };
    let f = ident(name);
    let lints = lints();
    let doc = doc(&match signature {
        ElementSignature::Shapes(_) => format!(
            "The {what}'s positions of `shapes` on one element from `x_e` to `x_e + h_e`, \
             written to `out` ({}).",
            kernel.dag.op_count()
        ),
        _ => format!(
            "The {what}'s terms of `{of}` on one element from `x_e` to `x_e + h_e`, added to \
             `out` ({}).",
            kernel.dag.op_count()
        ),
    });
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

/// An assembled function: zero the outputs, the terms outside the elements, then each
/// element's (and the particle's on its element) scattered to the model's coordinates.
#[allow(clippy::too_many_arguments)]
fn assembled(
    eom: &EquationsOfMotion,
    el: &ElementEquations,
    kernels: &MeshKernels,
    names: &Names,
    limit: usize,
    name: &str,
    kind: usize,
    destination: Destination,
) -> Emitted {
    let rest = &kernels.rest[kind];
    let configuration = destination == Destination::Mass;
    let params = if configuration {
        quote!(p: &Params, q: &[f64; N])
    } else {
        quote!(p: &Params, q: &[f64; N], qd: &[f64; N], inputs: &[f64; NU])
    };
    let args = if configuration {
        quote!(p, q)
    } else {
        quote!(p, q, qd, inputs)
    };
    let parts = Parts {
        name: format!("{name}_rest"),
        params: params.clone(),
        args,
    };
    let b = body(&rest_program(rest, destination, names, limit), &parts);
    let kernel_of = |what: &str| format_ident!("{name}_{what}");
    let element = kernel_of("element");
    let qd = if configuration {
        quote!(&[0.0; N])
    } else {
        quote!(qd)
    };
    let particle = match (&kernels.particle, &el.particle) {
        (Some(_), Some((c, _))) => {
            let call = kernel_of("particle");
            let u = names.coordinate(el.dof(0, *c).unwrap_or(0));
            quote! {
                if e == locate(&nodes, q[#u]) {
                    #call(p, nodes[e], h_e, &qe, &qde, &mut t);
                }
            }
        }
        _ => TokenStream::new(),
    };
    let (zero, scatter) = scatter(destination);
    let stmts = &b.statements;
    let outputs = destination.outputs().into_iter().map(|(n, ty)| {
        let n = ident(n);
        quote!(#n: #ty)
    });
    let inputs_used = b.reads[3];
    let params = if configuration {
        params
    } else {
        let inputs = argument(inputs_used, "inputs");
        quote!(p: &Params, q: &[f64; N], qd: &[f64; N], #inputs: &[f64; NU])
    };
    let f: Ident = ident(name);
    let doc = doc(&format!(
        "{} Assembled over the mesh from one element kernel ({} per element, {} for the \
         particle on its element) and the terms outside the elements ({}).",
        match destination {
            Destination::Output => "Evaluates M, K, r, T, V and the outputs at one state.",
            Destination::MassAndRhs =>
                "Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K.",
            _ => "Evaluates the mass matrix M(q) alone.",
        },
        [&kernels.element.fused, &kernels.element.mass_rhs, &kernels.element.mass][kind]
            .dag
            .op_count(),
        kernels
            .particle
            .as_ref()
            .map(|s| [&s.fused, &s.mass_rhs, &s.mass][kind].dag.op_count().to_string())
            .unwrap_or_else(|| "none".into()),
        rest.dag.op_count()
    ));
    let _ = eom;
    let lints = lints();
    // The terms outside the elements alone, for a runtime that assembles the element kernels
    // itself (`flexlink_kernel_api::MeshKernel`).
    let rest_item = (!configuration).then(|| {
        let rest_f = format_ident!("{name}_rest");
        let outputs = destination.outputs().into_iter().map(|(n, ty)| {
            let n = ident(n);
            quote!(#n: #ty)
        });
        let rest_doc = crate::emit::tokens::doc(&format!(
            "The terms of `{name}` outside the elements alone ({}), what a runtime that \
             assembles the element kernels itself adds to theirs.",
            rest.dag.op_count()
        ));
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
                    let mut t = ElementTerms::ZERO;
                    #element(p, nodes[e], h_e, &qe, &qde, &mut t);
                    #particle
                    #scatter
                }
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}

/// The zeroing of a destination and the scatter of one element's terms `t` into it.
fn scatter(destination: Destination) -> (TokenStream, TokenStream) {
    let matrix = |m: TokenStream, from: TokenStream| {
        quote! {
            for i in 0..NE {
                let Some(gi) = element_dof(e, i) else { continue };
                for j in 0..NE {
                    if let Some(gj) = element_dof(e, j) {
                        #m[gi][gj] += #from[i][j];
                    }
                }
            }
        }
    };
    let vector = |v: TokenStream, from: TokenStream| {
        quote! {
            for i in 0..NE {
                if let Some(gi) = element_dof(e, i) {
                    #v[gi] += #from[i];
                }
            }
        }
    };
    match destination {
        Destination::Output => {
            let m = matrix(quote!(out.mass), quote!(t.mass));
            let k = matrix(quote!(out.stiffness), quote!(t.stiffness));
            let r = vector(quote!(out.rhs), quote!(t.rhs));
            (
                quote!(*out = Output::ZERO;),
                quote!(#m #k #r out.kinetic += t.kinetic; out.potential += t.potential;),
            )
        }
        Destination::MassAndRhs => {
            let m = matrix(quote!(mass), quote!(t.mass));
            let r = vector(quote!(rhs), quote!(t.rhs));
            (
                quote!(*mass = [[0.0; N]; N]; *rhs = [0.0; N];),
                quote!(#m #r),
            )
        }
        _ => {
            let m = matrix(quote!(out), quote!(t.mass));
            (quote!(*out = [[0.0; N]; N];), m)
        }
    }
}
