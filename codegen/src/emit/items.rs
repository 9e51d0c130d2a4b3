//! Emission of straight-line Rust from the shared DAGs of a model, as a token stream built with
//! `quote!` (what the proc macro expands to) and as a formatted file (what `generated/` holds).
//!
//! The kernels use fixed-size arrays with constant indices only, never allocate, never panic and
//! need nothing but `core`; `sin`/`cos` go through private shims that call `libm` when the
//! compiling crate has a `libm` feature enabled, and the inherent `f64` methods otherwise (a crate
//! without that feature expands the macro inside `#[allow(unexpected_cfgs)]`).

use std::fmt::Write as _;

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use crate::emit::body::{body, Body, Parts, MAX_OPERATIONS_PER_FUNCTION};
use crate::emit::tokens::{coordinate_const, describe, doc, ident, input_const, output_const};
use crate::lower::dag::{CseError, Dag, InputClass, Node, OpCount};
use crate::lower::kernel::{ElementKernels, Kernel, Slot};
use crate::mechanics::EquationsOfMotion;

/// Why a model could not be emitted.
#[derive(Debug, thiserror::Error)]
pub enum EmitError {
    /// The expressions could not be turned into a DAG.
    #[error(transparent)]
    Cse(#[from] CseError),
    /// Two generated constants would have the same name, e.g. a coordinate `n` and `N`.
    #[error("generated name `{name}` is used twice; rename the declaration that produces it")]
    NameClash {
        /// The clashing constant name.
        name: String,
    },
    /// The mesh nodes must be numbers fixed by the parameters; a node that moves with the state
    /// (a bound written with a coordinate) cannot select an element before the state is known.
    #[error("the mesh nodes of `{model}` depend on the state; bound the space by parameters")]
    MovingMesh {
        /// The model.
        model: String,
    },
    /// The emitted tokens did not parse as a Rust file (a defect of the emitter).
    #[error("emitted code does not parse: {message}")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// A model file could not be read or has errors; the message is fully rendered.
    #[error("{message}")]
    Model {
        /// The rendered diagnostics, `model/x.flex:line:col: error: ...`.
        message: String,
    },
}

/// The three kernels of a model with their figures.
#[derive(Clone, Debug)]
pub struct Kernels {
    /// M, K, r, T, V and the outputs.
    pub fused: Kernel,
    /// M alone.
    pub mass: Kernel,
    /// M and r.
    pub mass_rhs: Kernel,
    /// The generalized forces Q.
    pub forces: Kernel,
}

impl Kernels {
    /// Builds all three kernels of a model.
    pub fn new(eom: &EquationsOfMotion) -> Result<Kernels, CseError> {
        Ok(Kernels {
            fused: Kernel::fused(eom)?,
            mass: Kernel::mass(eom)?,
            mass_rhs: Kernel::mass_rhs(eom)?,
            forces: Kernel::forces(eom)?,
        })
    }

    /// The header line with the figures: outputs, temporaries and operations of each function.
    pub fn figures(&self) -> String {
        let one = |name: &str, k: &Kernel| {
            let c: OpCount = k.dag.op_count();
            format!(
                "{name}: {} outputs, {} temporaries, {} adds, {} multiplies, {} divides, {} calls",
                k.slots.len(),
                k.dag.temporaries(),
                c.adds,
                c.muls,
                c.divs,
                c.calls
            )
        };
        let mut text = format!(
            "{}\n// {}\n// {}",
            one("eval", &self.fused),
            one("mass_and_rhs", &self.mass_rhs),
            one("mass_matrix", &self.mass)
        );
        for (name, k) in [
            ("eval", &self.fused),
            ("mass_and_rhs", &self.mass_rhs),
            ("mass_matrix", &self.mass),
        ] {
            if let Some(el) = &k.elements {
                let counts: Vec<String> = el
                    .pieces
                    .iter()
                    .map(|d| d.op_count().total().to_string())
                    .collect();
                let _ = write!(
                    text,
                    "\n// {name}_element0..{}: {} operations each",
                    el.pieces.len().saturating_sub(1),
                    counts.join(", ")
                );
            }
        }
        if let Some(el) = &self.mass.elements {
            let _ = write!(
                text,
                "\n// mesh_nodes: {} operations",
                el.nodes.op_count().total()
            );
        }
        text
    }
}

/// The items of a model's kernel module: what both the macro and `generated/` contain.
pub fn kernel_items(eom: &EquationsOfMotion) -> Result<TokenStream, EmitError> {
    kernel_items_split(eom, MAX_OPERATIONS_PER_FUNCTION)
}

/// [`kernel_items`] with functions split into parts of at most `max_operations` operations.
pub fn kernel_items_split(
    eom: &EquationsOfMotion,
    max_operations: usize,
) -> Result<TokenStream, EmitError> {
    let kernels = Kernels::new(eom)?;
    items(eom, &kernels, max_operations)
}

/// How the kernel code refers to one input of a DAG.
fn input_refs(kernel: &Kernel) -> Vec<TokenStream> {
    kernel
        .inputs
        .iter()
        .map(|(name, class)| match class {
            InputClass::Parameter => {
                let f = ident(name);
                quote!(p.#f)
            }
            InputClass::Coordinate => {
                let c = coordinate_const(name);
                quote!(q[#c])
            }
            InputClass::Velocity => {
                let c = coordinate_const(name.strip_suffix("_dot").unwrap_or(name));
                quote!(qd[#c])
            }
            InputClass::Input => {
                let c = input_const(name);
                quote!(inputs[#c])
            }
        })
        .collect()
}

pub(crate) fn items(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    limit: usize,
) -> Result<TokenStream, EmitError> {
    let limit = limit.max(1);
    let n = eom.coordinates.len();
    let np = eom.parameters.len();
    let nu = eom.inputs.len();
    let no = eom.outputs.len();

    // Constant names must be unique.
    let mut names: Vec<String> = ["N", "NP", "NU", "NO", "COORDINATES", "PARAMETERS"]
        .iter()
        .chain(["INPUTS", "OUTPUTS"].iter())
        .map(|s| s.to_string())
        .collect();
    names.extend(
        eom.coordinates
            .iter()
            .map(|d| coordinate_const(&d.name.name).to_string()),
    );
    names.extend(
        eom.inputs
            .iter()
            .map(|(d, _)| input_const(&d.name.name).to_string()),
    );
    names.extend(
        eom.outputs
            .iter()
            .map(|(d, _)| output_const(&d.name.name).to_string()),
    );
    let mut sorted = names.clone();
    sorted.sort();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(EmitError::NameClash { name: w[0].clone() });
    }

    let param_fields = eom.parameters.iter().map(|d| {
        let f = ident(&d.name.name);
        let doc = doc(&describe(d, "Parameter"));
        quote!(#doc pub #f: f64,)
    });
    let param_names: Vec<&str> = eom.parameter_names();
    let param_idents: Vec<Ident> = param_names.iter().map(|s| ident(s)).collect();
    let param_index: Vec<Literal> = (0..np).map(Literal::usize_unsuffixed).collect();
    let coord_consts = eom.coordinates.iter().enumerate().map(|(i, d)| {
        let c = coordinate_const(&d.name.name);
        let doc = doc(&format!("Index of {}", describe(d, "coordinate")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let input_consts = eom.inputs.iter().enumerate().map(|(i, (d, on))| {
        let c = input_const(&d.name.name);
        let on = eom
            .coordinates
            .get(*on)
            .map_or(String::new(), |c| format!(" It acts on `{}`.", c.name.name));
        let doc = doc(&format!("Index of {}{on}", describe(d, "input")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let output_consts = eom.outputs.iter().enumerate().map(|(i, (d, _))| {
        let c = output_const(&d.name.name);
        let doc = doc(&format!("Index of {}", describe(d, "output")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let coord_names = eom.coordinate_names();
    let input_names = eom.input_names();
    let output_names: Vec<&str> = eom
        .outputs
        .iter()
        .map(|(d, _)| d.name.name.as_str())
        .collect();
    let (n_lit, np_lit, nu_lit, no_lit) = (
        Literal::usize_unsuffixed(n),
        Literal::usize_unsuffixed(np),
        Literal::usize_unsuffixed(nu),
        Literal::usize_unsuffixed(no),
    );

    let coord_idents: Vec<Ident> = coord_names.iter().map(|c| coordinate_const(c)).collect();
    let output_idents: Vec<Ident> = output_names.iter().map(|c| output_const(c)).collect();

    let fused_targets = |slot| match slot {
        Slot::Mass(i, j) => mirrored(quote!(out.mass), &coord_idents, i, j),
        Slot::Stiffness(i, j) => mirrored(quote!(out.stiffness), &coord_idents, i, j),
        Slot::Rhs(i) => {
            let c = &coord_idents[i];
            vec![quote!(out.rhs[#c])]
        }
        Slot::Kinetic => vec![quote!(out.kinetic)],
        Slot::Potential => vec![quote!(out.potential)],
        Slot::Output(k) => {
            let c = &output_idents[k];
            vec![quote!(out.outputs[#c])]
        }
        Slot::Force(i) => {
            let c = &coord_idents[i];
            vec![quote!(out.rhs[#c])]
        }
    };
    let mass_rhs_targets = |slot| match slot {
        Slot::Mass(i, j) => mirrored(quote!(mass), &coord_idents, i, j),
        Slot::Rhs(i) => {
            let c = &coord_idents[i];
            vec![quote!(rhs[#c])]
        }
        _ => Vec::new(),
    };
    let mass_targets = |slot| match slot {
        Slot::Mass(i, j) => mirrored(quote!(out), &coord_idents, i, j),
        _ => Vec::new(),
    };
    let state_parts = |name: &str| Parts {
        name: name.into(),
        params: quote!(p: &Params, q: &[f64; N], qd: &[f64; N], inputs: &[f64; NU]),
        args: quote!(p, q, qd, inputs),
    };
    let mass_parts = |name: &str| Parts {
        name: name.into(),
        params: quote!(p: &Params, q: &[f64; N]),
        args: quote!(p, q),
    };
    let mut fused = function_body(&kernels.fused, limit, state_parts("eval"), fused_targets);
    let mut mass_rhs = function_body(
        &kernels.mass_rhs,
        limit,
        state_parts("mass_and_rhs"),
        mass_rhs_targets,
    );
    let mut mass = function_body(
        &kernels.mass,
        limit,
        mass_parts("mass_matrix"),
        mass_targets,
    );
    let mesh = match (
        &kernels.fused.elements,
        &kernels.mass_rhs.elements,
        &kernels.mass.elements,
    ) {
        (Some(fe), Some(re), Some(me)) => {
            let selecting = &coord_idents[me.coordinate];
            let select = quote!(locate(&mesh_nodes(p), q[#selecting]));
            let mut items = Vec::new();
            for (base, kernel, el, name, outs, outs_ty, targets) in [
                (
                    &mut fused,
                    &kernels.fused,
                    fe,
                    "eval",
                    quote!(out),
                    vec![("out", quote!(&mut Output))],
                    &fused_targets as &dyn Fn(Slot) -> Vec<TokenStream>,
                ),
                (
                    &mut mass_rhs,
                    &kernels.mass_rhs,
                    re,
                    "mass_and_rhs",
                    quote!(mass, rhs),
                    vec![
                        ("mass", quote!(&mut [[f64; N]; N])),
                        ("rhs", quote!(&mut [f64; N])),
                    ],
                    &mass_rhs_targets,
                ),
                (
                    &mut mass,
                    &kernels.mass,
                    me,
                    "mass_matrix",
                    quote!(out),
                    vec![("out", quote!(&mut [[f64; N]; N]))],
                    &mass_targets,
                ),
            ] {
                let state = name != "mass_matrix";
                let mut arms = Vec::new();
                for (e, piece) in el.pieces.iter().enumerate() {
                    let f = format!("{name}_element{e}");
                    let parts = if state {
                        state_parts(&f)
                    } else {
                        mass_parts(&f)
                    };
                    let (item, b) =
                        element_function(kernel, piece, limit, parts, &outs_ty, targets, e);
                    base.uses_sin |= b.uses_sin;
                    base.uses_cos |= b.uses_cos;
                    base.helpers.extend(b.helpers);
                    base.helpers.push(item);
                    let f = ident(&f);
                    let args = if state {
                        quote!(p, q, qd, inputs, #outs)
                    } else {
                        quote!(p, q, #outs)
                    };
                    let e_lit = Literal::usize_unsuffixed(e);
                    if e + 1 == el.pieces.len() {
                        arms.push(quote!(_ => #f(#args),));
                    } else {
                        arms.push(quote!(#e_lit => #f(#args),));
                    }
                }
                base.statements.push(quote!(match #select { #(#arms)* }));
                base.reads = [true; 4];
                if !state {
                    base.reads = [true, true, false, false];
                }
            }
            items.push(mesh_items(eom, me, &kernels.mass, limit, selecting)?);
            Some(items)
        }
        _ => None,
    };
    let mesh_consts = match &mesh {
        Some(items) => quote!(#(#items)*),
        None => {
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
    };
    let forces = function_body(
        &kernels.forces,
        limit,
        Parts {
            name: "generalized_forces".into(),
            params: quote!(p: &Params, q: &[f64; N], qd: &[f64; N], inputs: &[f64; NU]),
            args: quote!(p, q, qd, inputs),
        },
        |slot| match slot {
            Slot::Force(i) => {
                let c = &coord_idents[i];
                vec![quote!(out[#c])]
            }
            _ => Vec::new(),
        },
    );
    let uses_sin = fused.uses_sin || mass_rhs.uses_sin || mass.uses_sin || forces.uses_sin;
    let uses_cos = fused.uses_cos || mass_rhs.uses_cos || mass.uses_cos || forces.uses_cos;
    let arg = |used: bool, name: &str| {
        if used {
            ident(name)
        } else {
            ident(&format!("_{name}"))
        }
    };
    let (fp, fq, fqd, fin) = (
        arg(fused.reads[0], "p"),
        arg(fused.reads[1], "q"),
        arg(fused.reads[2], "qd"),
        arg(fused.reads[3], "inputs"),
    );
    let (mp, mq) = (arg(mass.reads[0], "p"), arg(mass.reads[1], "q"));
    let (rp, rq, rqd, rin) = (
        arg(mass_rhs.reads[0], "p"),
        arg(mass_rhs.reads[1], "q"),
        arg(mass_rhs.reads[2], "qd"),
        arg(mass_rhs.reads[3], "inputs"),
    );
    let mass_rhs_stmts = &mass_rhs.statements;
    let mass_rhs_doc = doc(&format!(
        "Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant \
         K ({}).",
        kernels.mass_rhs.dag.op_count()
    ));
    let (gp, gq, gqd, gin) = (
        arg(forces.reads[0], "p"),
        arg(forces.reads[1], "q"),
        arg(forces.reads[2], "qd"),
        arg(forces.reads[3], "inputs"),
    );
    let fused_stmts = &fused.statements;
    let mass_stmts = &mass.statements;
    let forces_stmts = &forces.statements;
    let helpers = fused
        .helpers
        .iter()
        .chain(&mass_rhs.helpers)
        .chain(&mass.helpers)
        .chain(&forces.helpers);
    let fused_doc = doc(&format!(
        "Evaluates M, K, r, T, V and the outputs at one state, sharing every temporary ({}).",
        kernels.fused.dag.op_count()
    ));
    let mass_doc = doc(&format!(
        "Evaluates the mass matrix M(q) alone ({}).",
        kernels.mass.dag.op_count()
    ));
    let lints = quote!(
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::too_many_lines
        )]
    );
    let sin_shim = uses_sin.then(|| {
        quote!(
            /// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
            #[cfg(feature = "libm")]
            #[inline(always)]
            fn sin(x: f64) -> f64 {
                ::libm::sin(x)
            }
            /// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
            #[cfg(not(feature = "libm"))]
            #[inline(always)]
            fn sin(x: f64) -> f64 {
                x.sin()
            }
        )
    });
    let cos_shim = uses_cos.then(|| {
        quote!(
            /// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
            #[cfg(feature = "libm")]
            #[inline(always)]
            fn cos(x: f64) -> f64 {
                ::libm::cos(x)
            }
            /// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
            #[cfg(not(feature = "libm"))]
            #[inline(always)]
            fn cos(x: f64) -> f64 {
                x.cos()
            }
        )
    });
    let model_doc = doc(&format!("Parameters of the model `{}`.", eom.name));

    Ok(quote! {
        #model_doc
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Params {
            #(#param_fields)*
        }

        impl Params {
            /// The parameters from values in [`PARAMETERS`] order.
            pub const fn from_array(values: [f64; NP]) -> Params {
                Params { #(#param_idents: values[#param_index],)* }
            }

            /// The values in [`PARAMETERS`] order.
            pub const fn to_array(&self) -> [f64; NP] {
                [#(self.#param_idents,)*]
            }
        }

        /// Number of coordinates: rows and columns of M and K, length of r.
        pub const N: usize = #n_lit;
        /// Number of parameters.
        pub const NP: usize = #np_lit;
        /// Number of inputs.
        pub const NU: usize = #nu_lit;
        /// Number of named outputs.
        pub const NO: usize = #no_lit;
        #(#coord_consts)*
        #(#input_consts)*
        #(#output_consts)*
        #mesh_consts
        /// Coordinate names in index order; velocities are `<name>_dot`.
        pub const COORDINATES: [&str; N] = [#(#coord_names),*];
        /// Parameter names in [`Params::from_array`] order.
        pub const PARAMETERS: [&str; NP] = [#(#param_names),*];
        /// Input names in index order.
        pub const INPUTS: [&str; NU] = [#(#input_names),*];
        /// Output names in index order.
        pub const OUTPUTS: [&str; NO] = [#(#output_names),*];

        /// Everything [`eval`] computes; matrices and vectors are indexed by the coordinate
        /// constants, `outputs` by the `OUT_` constants.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Output {
            /// Mass matrix M(q), symmetric.
            pub mass: [[f64; N]; N],
            /// Constant stiffness K.
            pub stiffness: [[f64; N]; N],
            /// Right-hand side r(q, q', inputs) of M q'' + K q = r.
            pub rhs: [f64; N],
            /// Kinetic energy T.
            pub kinetic: f64,
            /// Potential energy V.
            pub potential: f64,
            /// The named outputs.
            pub outputs: [f64; NO],
        }

        impl Output {
            /// All zeros, a buffer to evaluate into.
            pub const ZERO: Output = Output {
                mass: [[0.0; N]; N],
                stiffness: [[0.0; N]; N],
                rhs: [0.0; N],
                kinetic: 0.0,
                potential: 0.0,
                outputs: [0.0; NO],
            };
        }

        impl Default for Output {
            fn default() -> Output {
                Output::ZERO
            }
        }

        #fused_doc
        #lints
        pub fn eval(#fp: &Params, #fq: &[f64; N], #fqd: &[f64; N], #fin: &[f64; NU], out: &mut Output) {
            #(#fused_stmts)*
        }

        #mass_rhs_doc
        #lints
        pub fn mass_and_rhs(
            #rp: &Params,
            #rq: &[f64; N],
            #rqd: &[f64; N],
            #rin: &[f64; NU],
            mass: &mut [[f64; N]; N],
            rhs: &mut [f64; N],
        ) {
            #(#mass_rhs_stmts)*
        }

        #mass_doc
        #lints
        pub fn mass_matrix(#mp: &Params, #mq: &[f64; N], out: &mut [[f64; N]; N]) {
            #(#mass_stmts)*
        }

        /// Evaluates the generalized forces Q of the inputs and `force` items (part of r).
        #lints
        pub fn generalized_forces(#gp: &Params, #gq: &[f64; N], #gqd: &[f64; N], #gin: &[f64; NU], out: &mut [f64; N]) {
            #(#forces_stmts)*
        }

        #(#helpers)*

        #sin_shim
        #cos_shim
    })
}

/// One element's function: its own shared temporaries, then its terms added to the outputs.
#[allow(clippy::too_many_arguments)]
fn element_function(
    kernel: &Kernel,
    piece: &Dag,
    limit: usize,
    parts: Parts,
    outs_ty: &[(&str, TokenStream)],
    targets: &dyn Fn(Slot) -> Vec<TokenStream>,
    element: usize,
) -> (TokenStream, Body) {
    let refs = input_refs(kernel);
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    let mut b = body(piece, &refs, &classes, limit, &parts);
    let mut writes = false;
    for (slot, &node) in kernel.slots.iter().zip(piece.outputs()) {
        if matches!(piece.nodes()[node], Node::Const(c) if c == 0.0) {
            continue;
        }
        let value = b.operands[node].clone();
        for target in targets(*slot) {
            writes = true;
            b.statements.push(quote!(#target += #value;));
        }
    }
    let arg = |used: bool, name: &str| {
        if used {
            ident(name)
        } else {
            ident(&format!("_{name}"))
        }
    };
    let (p, q) = (arg(b.reads[0], "p"), arg(b.reads[1], "q"));
    let params = if parts.name.starts_with("mass_matrix") {
        quote!(#p: &Params, #q: &[f64; N])
    } else {
        let (qd, inputs) = (arg(b.reads[2], "qd"), arg(b.reads[3], "inputs"));
        quote!(#p: &Params, #q: &[f64; N], #qd: &[f64; N], #inputs: &[f64; NU])
    };
    // An element that adds nothing leaves its outputs untouched.
    let outs_ty = outs_ty.iter().map(|(name, ty)| {
        let name = arg(writes, name);
        quote!(#name: #ty)
    });
    let f = ident(&parts.name);
    let doc = doc(&format!(
        "The terms of element {element} alone, added to the shared ones ({}).",
        piece.op_count()
    ));
    let stmts = &b.statements;
    let item = quote! {
        #doc
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
        fn #f(#params, #(#outs_ty),*) {
            #(#stmts)*
        }
    };
    (item, b)
}

/// The mesh items: element count, selecting coordinate, node values and element lookup.
fn mesh_items(
    eom: &EquationsOfMotion,
    el: &ElementKernels,
    kernel: &Kernel,
    limit: usize,
    selecting: &Ident,
) -> Result<TokenStream, EmitError> {
    let refs = input_refs(kernel);
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    let parts = Parts {
        name: "mesh_nodes".into(),
        params: quote!(p: &Params),
        args: quote!(p),
    };
    let b = body(&el.nodes, &refs, &classes, limit, &parts);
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
        #(#helpers)*
    })
}

fn mirrored(target: TokenStream, idents: &[Ident], i: usize, j: usize) -> Vec<TokenStream> {
    let (a, b) = (&idents[i], &idents[j]);
    if i == j {
        vec![quote!(#target[#a][#b])]
    } else {
        vec![quote!(#target[#a][#b]), quote!(#target[#b][#a])]
    }
}

fn function_body(
    kernel: &Kernel,
    limit: usize,
    parts: Parts,
    targets: impl Fn(Slot) -> Vec<TokenStream>,
) -> Body {
    let refs = input_refs(kernel);
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    let mut b = body(&kernel.dag, &refs, &classes, limit, &parts);
    for (slot, &node) in kernel.slots.iter().zip(kernel.dag.outputs()) {
        let value = b.operands[node].clone();
        for target in targets(*slot) {
            b.statements.push(quote!(#target = #value;));
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::workspace::kernel_file;

    fn beam() -> EquationsOfMotion {
        let text = include_str!("../../../model/beam_particle.flex");
        EquationsOfMotion::from_source(text).expect("model derives")
    }

    /// Operations (`let` statements) of each function in the emitted items.
    fn operations_per_function(tokens: TokenStream) -> Vec<(String, usize)> {
        let file: syn::File = syn::parse2(tokens).expect("emitted code parses");
        file.items
            .iter()
            .filter_map(|item| match item {
                syn::Item::Fn(f) => Some((
                    f.sig.ident.to_string(),
                    f.block
                        .stmts
                        .iter()
                        .filter(|s| matches!(s, syn::Stmt::Local(_)))
                        .count(),
                )),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn large_functions_are_split_into_parts_within_the_limit() {
        let eom = beam();
        let whole = operations_per_function(kernel_items(&eom).expect("emits"));
        assert!(whole.iter().all(|(name, _)| !name.contains("_part")));
        let split = operations_per_function(kernel_items_split(&eom, 60).expect("emits"));
        let parts: Vec<&(String, usize)> = split
            .iter()
            .filter(|(n, _)| n.starts_with("eval_part"))
            .collect();
        let eval_ops = whole
            .iter()
            .find(|(n, _)| n == "eval")
            .map_or(0, |(_, k)| *k);
        assert_eq!(parts.len(), eval_ops.div_ceil(60), "{split:?}");
        assert!(split.iter().all(|(_, k)| *k <= 60), "{split:?}");
        // Every operation is still emitted exactly once.
        assert_eq!(parts.iter().map(|(_, k)| k).sum::<usize>(), eval_ops);
    }

    #[test]
    fn element_functions_are_split_too_and_every_name_is_unique() {
        let text = include_str!("../../../tests/ui/mesh_model.flex");
        let eom = EquationsOfMotion::from_source(text).expect("model derives");
        let split = operations_per_function(kernel_items_split(&eom, 60).expect("emits"));
        assert!(split.iter().all(|(_, k)| *k <= 60), "{split:?}");
        for name in [
            "eval_element0_part0",
            "eval_element1_part0",
            "mass_matrix_element1",
        ] {
            assert!(split.iter().any(|(n, _)| n == name), "{name}: {split:?}");
        }
        // `sin` and `cos` have one definition per `cfg`; every other name is unique.
        let mut names: Vec<&String> = split
            .iter()
            .map(|(n, _)| n)
            .filter(|n| *n != "sin" && *n != "cos")
            .collect();
        names.sort();
        let count = names.len();
        names.dedup();
        assert_eq!(names.len(), count);
        // Unsplit, each element has one function holding all its operations.
        let whole = operations_per_function(kernel_items(&eom).expect("emits"));
        let kernels = Kernels::new(&eom).expect("kernels build");
        let pieces = &kernels.fused.elements.as_ref().expect("elements").pieces;
        for (e, piece) in pieces.iter().enumerate() {
            let name = format!("eval_element{e}");
            let lets = whole.iter().find(|(n, _)| *n == name).map(|(_, k)| *k);
            assert_eq!(lets, Some(piece.temporaries()), "{name}");
        }
    }

    #[test]
    fn the_file_is_the_items_with_a_header() {
        let eom = beam();
        let file = kernel_file(&eom, "model/beam_particle.flex").expect("emits");
        let items: syn::File = syn::parse2(kernel_items(&eom).expect("emits")).expect("parses");
        assert!(file.starts_with(
            "// @generated from model/beam_particle.flex by flexlink generate; do not edit.\n"
        ));
        assert!(file.ends_with(&prettyplease::unparse(&items)));
    }
}
