//! Emission of straight-line Rust from the shared DAGs of a model, as a token stream built with
//! `quote!` (what the proc macro expands to) and as a formatted file (what `generated/` holds).
//!
//! The kernels use fixed-size arrays with constant indices only, never allocate, never panic and
//! need nothing but `core`; `sin`/`cos` go through private shims that call `libm` when the
//! compiling crate has a `libm` feature enabled, and the inherent `f64` methods otherwise (a crate
//! without that feature expands the macro inside `#[allow(unexpected_cfgs)]`).

use std::fmt::Write as _;
use std::path::Path;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::dag::{CseError, Dag, InputClass, Node, OpCount};
use crate::kernel::{Kernel, Slot};
use crate::mechanics::EquationsOfMotion;
use crate::parse::Declaration;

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
        format!(
            "{}\n// {}\n// {}",
            one("eval", &self.fused),
            one("mass_and_rhs", &self.mass_rhs),
            one("mass_matrix", &self.mass)
        )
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

/// The formatted module file for `generated/src/<model>.rs`, with its `@generated` header;
/// `source` is the model's path relative to the workspace root, e.g. `model/beam_particle.flex`.
pub fn kernel_file(eom: &EquationsOfMotion, source: &str) -> Result<String, EmitError> {
    let kernels = Kernels::new(eom)?;
    let tokens = items(eom, &kernels, MAX_OPERATIONS_PER_FUNCTION)?;
    let file: syn::File = syn::parse2(tokens).map_err(|e| EmitError::Syntax {
        message: e.to_string(),
    })?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "// @generated from {source} by flexlink generate; do not edit."
    );
    let _ = writeln!(out, "// {}", kernels.figures());
    let _ = writeln!(out, "//! Kernels of the model `{}`.", eom.name);
    if let Some(doc) = &eom.doc {
        let _ = writeln!(out, "//!");
        for line in doc.lines() {
            let line = line.strip_prefix(' ').unwrap_or(line);
            if line.is_empty() {
                let _ = writeln!(out, "//!");
            } else {
                let _ = writeln!(out, "//! {line}");
            }
        }
    }
    out.push('\n');
    out.push_str(&prettyplease::unparse(&file));
    Ok(out)
}

/// One emitted file, its path relative to the workspace root and its contents.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// E.g. `generated/src/beam_particle.rs`.
    pub path: String,
    /// The full text.
    pub contents: String,
}

/// Everything `flexlink generate` writes for the workspace at `root`: one module per
/// `model/*.flex` (sorted by name) and `generated/src/lib.rs` declaring them.
pub fn generate_workspace(root: &Path) -> Result<Vec<GeneratedFile>, EmitError> {
    let dir = root.join("model");
    let entries = std::fs::read_dir(&dir).map_err(|e| EmitError::Model {
        message: format!("cannot read `{}`: {e}", dir.display()),
    })?;
    let mut stems: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let path = e.path();
            let is_flex = path.extension().is_some_and(|x| x == "flex") && path.is_file();
            let stem = path.file_stem()?.to_str()?.to_string();
            is_flex.then_some(stem)
        })
        .collect();
    stems.sort();
    let mut files = Vec::with_capacity(stems.len() + 1);
    let mut modules = Vec::with_capacity(stems.len());
    for stem in &stems {
        let source = format!("model/{stem}.flex");
        let text = std::fs::read_to_string(root.join(&source)).map_err(|e| EmitError::Model {
            message: format!("cannot read `{source}`: {e}"),
        })?;
        let eom = EquationsOfMotion::from_source(&text).map_err(|d| EmitError::Model {
            message: d.render(&source, &text),
        })?;
        files.push(GeneratedFile {
            path: format!("generated/src/{stem}.rs"),
            contents: kernel_file(&eom, &source)?,
        });
        modules.push((stem.clone(), eom.doc.clone()));
    }
    files.push(GeneratedFile {
        path: "generated/src/lib.rs".into(),
        contents: lib_file(&modules),
    });
    Ok(files)
}

fn lib_file(modules: &[(String, Option<String>)]) -> String {
    let mut out = String::new();
    out.push_str("// @generated from model/*.flex by flexlink generate; do not edit.\n");
    out.push_str("//! Generated dynamics kernels of the models in `model/`.\n");
    out.push_str("//!\n");
    out.push_str("//! Every module is emitted by `flexlink generate` and must not be edited by hand; a test in\n");
    out.push_str(
        "//! the root package regenerates them in memory and fails when these files are stale.\n",
    );
    out.push_str("//! Build without `std` with `--no-default-features --features libm`.\n");
    out.push_str("#![cfg_attr(not(feature = \"std\"), no_std)]\n");
    out.push_str("#![forbid(unsafe_code)]\n\n");
    out.push_str("#[cfg(not(any(feature = \"std\", feature = \"libm\")))]\n");
    out.push_str("compile_error!(\"flexlink-kernels needs the `std` or the `libm` feature for sin and cos\");\n\n");
    for (stem, doc) in modules {
        // The first paragraph of the model's documentation, rewrapped.
        let summary: Vec<&str> = doc
            .as_deref()
            .unwrap_or("")
            .lines()
            .map(str::trim)
            .take_while(|l| !l.is_empty())
            .collect();
        let mut line = String::from("///");
        for word in summary.join(" ").split_whitespace() {
            if line.len() + word.len() + 1 > 96 {
                let _ = writeln!(out, "{line}");
                line = String::from("///");
            }
            line.push(' ');
            line.push_str(word);
        }
        if line.len() > 3 {
            let _ = writeln!(out, "{line}");
        }
        // Formatted by prettyplease, not rustfmt; `cargo fmt --check` must not fight it.
        let _ = writeln!(out, "#[rustfmt::skip]");
        let _ = writeln!(out, "pub mod {stem};");
    }
    out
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

fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

fn coordinate_const(name: &str) -> Ident {
    ident(&name.to_uppercase())
}

fn input_const(name: &str) -> Ident {
    ident(&format!("IN_{}", name.to_uppercase()))
}

fn output_const(name: &str) -> Ident {
    ident(&format!("OUT_{}", name.to_uppercase()))
}

fn literal(v: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(v.abs());
    if v.is_sign_negative() {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// The statements evaluating a DAG and a way to name any of its nodes.
struct Body {
    statements: Vec<TokenStream>,
    operands: Vec<TokenStream>,
    /// Private functions the statements call when the DAG is split.
    helpers: Vec<TokenStream>,
    uses_sin: bool,
    uses_cos: bool,
    reads: [bool; 4],
}

/// How a split function's parts are declared and called.
struct Parts {
    /// Name prefix of the parts, e.g. `eval`.
    name: String,
    /// The parent's arguments without its outputs, e.g. `p: &Params, q: &[f64; N]`.
    params: TokenStream,
    /// The same as call arguments, e.g. `p, q`.
    args: TokenStream,
}

/// Most operations one emitted function holds; larger DAGs are split into parts that pass the
/// temporaries they share through one array, so rustc never sees a giant function.
pub const MAX_OPERATIONS_PER_FUNCTION: usize = 2000;

/// The expression of one operation node, its operands named by `operand`.
fn operation(
    dag: &Dag,
    node: Node,
    operand: &dyn Fn(usize) -> TokenStream,
    trig: &mut (bool, bool),
) -> TokenStream {
    match node {
        Node::Input(_) | Node::Const(_) => TokenStream::new(),
        Node::Add(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a + #b)
        }
        Node::Sub(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a - #b)
        }
        Node::Mul(a, b) => {
            // Constants first reads as a coefficient.
            let (a, b) = if matches!(dag.nodes()[b], Node::Const(_)) {
                (b, a)
            } else {
                (a, b)
            };
            let (a, b) = (operand(a), operand(b));
            quote!(#a * #b)
        }
        Node::Div(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a / #b)
        }
        Node::Neg(a) => {
            let a = operand(a);
            quote!(-#a)
        }
        Node::Sin(a) => {
            trig.0 = true;
            let a = operand(a);
            quote!(sin(#a))
        }
        Node::Cos(a) => {
            trig.1 = true;
            let a = operand(a);
            quote!(cos(#a))
        }
    }
}

fn body(
    dag: &Dag,
    refs: &[TokenStream],
    classes: &[InputClass],
    limit: usize,
    parts: &Parts,
) -> Body {
    let nodes = dag.nodes();
    let mut reads = [false; 4];
    // Leaves are named the same everywhere: inputs by reference, constants as literals.
    let mut leaf: Vec<Option<TokenStream>> = vec![None; nodes.len()];
    let mut temp = vec![0usize; nodes.len()];
    let mut count = 0usize;
    for (i, node) in nodes.iter().enumerate() {
        match *node {
            Node::Input(k) => {
                reads[match classes[k] {
                    InputClass::Parameter => 0,
                    InputClass::Coordinate => 1,
                    InputClass::Velocity => 2,
                    InputClass::Input => 3,
                }] = true;
                leaf[i] = Some(refs[k].clone());
            }
            Node::Const(c) => leaf[i] = Some(literal(c)),
            _ => {
                temp[i] = count;
                count += 1;
            }
        }
    }
    let local = |i: usize| -> TokenStream {
        match &leaf[i] {
            Some(t) => t.clone(),
            None => {
                let t = format_ident!("t{}", temp[i]);
                quote!(#t)
            }
        }
    };
    let mut trig = (false, false);
    if count <= limit {
        let mut statements = Vec::with_capacity(count);
        for (i, node) in nodes.iter().enumerate() {
            if leaf[i].is_none() {
                let t = format_ident!("t{}", temp[i]);
                let expr = operation(dag, *node, &local, &mut trig);
                statements.push(quote!(let #t = #expr;));
            }
        }
        return Body {
            statements,
            operands: (0..nodes.len()).map(local).collect(),
            helpers: Vec::new(),
            uses_sin: trig.0,
            uses_cos: trig.1,
            reads,
        };
    }
    // Split: part k holds operations k*limit .. (k+1)*limit; a temporary read by a later part
    // or by an output is stored in the shared array `t`.
    let part = |i: usize| temp[i] / limit;
    let mut exported = vec![false; nodes.len()];
    for (j, node) in nodes.iter().enumerate() {
        for c in node.children() {
            if leaf[c].is_none() && leaf[j].is_none() && part(c) != part(j) {
                exported[c] = true;
            }
        }
    }
    for &o in dag.outputs() {
        if leaf[o].is_none() {
            exported[o] = true;
        }
    }
    let mut slot = vec![0usize; nodes.len()];
    let mut shared = 0usize;
    for i in 0..nodes.len() {
        if exported[i] {
            slot[i] = shared;
            shared += 1;
        }
    }
    let stored = |i: usize| {
        let k = Literal::usize_unsuffixed(slot[i]);
        quote!(t[#k])
    };
    let width = Literal::usize_unsuffixed(shared);
    let (name, params, args) = (&parts.name, &parts.params, &parts.args);
    let mut helpers = Vec::new();
    let mut statements = vec![quote!(let mut t = [0.0; #width];)];
    for k in 0..count.div_ceil(limit) {
        let mut stmts = Vec::new();
        let operand = |i: usize| {
            if leaf[i].is_none() && part(i) != k {
                stored(i)
            } else {
                local(i)
            }
        };
        for (i, node) in nodes.iter().enumerate() {
            if leaf[i].is_none() && part(i) == k {
                let t = format_ident!("t{}", temp[i]);
                let expr = operation(dag, *node, &operand, &mut trig);
                stmts.push(quote!(let #t = #expr;));
                if exported[i] {
                    let s = stored(i);
                    stmts.push(quote!(#s = #t;));
                }
            }
        }
        let f = format_ident!("{}_part{}", name, k);
        let doc = doc(&format!(
            "Part {k} of [`{name}`], split to keep functions small."
        ));
        helpers.push(quote! {
            #doc
            #[allow(unused_variables, clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
            fn #f(#params, t: &mut [f64; #width]) {
                #(#stmts)*
            }
        });
        statements.push(quote!(#f(#args, &mut t);));
    }
    let operands = (0..nodes.len())
        .map(|i| {
            if leaf[i].is_none() {
                stored(i)
            } else {
                local(i)
            }
        })
        .collect();
    Body {
        statements,
        operands,
        helpers,
        uses_sin: trig.0,
        uses_cos: trig.1,
        reads: [true; 4],
    }
}

fn doc(text: &str) -> TokenStream {
    let text = format!(" {text}");
    quote!(#[doc = #text])
}

fn describe(d: &Declaration, kind: &str) -> String {
    let mut s = format!("{kind} `{}`", d.name.name);
    if let Some(doc) = &d.doc {
        let doc = doc.split_whitespace().collect::<Vec<_>>().join(" ");
        let _ = write!(s, ": {}", doc.trim_end_matches('.'));
    }
    if let Some(unit) = &d.unit {
        let _ = write!(s, " [{unit}]");
    }
    s.push('.');
    s
}

fn items(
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

    let fused = function_body(
        &kernels.fused,
        limit,
        Parts {
            name: "eval".into(),
            params: quote!(p: &Params, q: &[f64; N], qd: &[f64; N], inputs: &[f64; NU]),
            args: quote!(p, q, qd, inputs),
        },
        |slot| match slot {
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
        },
    );
    let mass_rhs = function_body(
        &kernels.mass_rhs,
        limit,
        Parts {
            name: "mass_and_rhs".into(),
            params: quote!(p: &Params, q: &[f64; N], qd: &[f64; N], inputs: &[f64; NU]),
            args: quote!(p, q, qd, inputs),
        },
        |slot| match slot {
            Slot::Mass(i, j) => mirrored(quote!(mass), &coord_idents, i, j),
            Slot::Rhs(i) => {
                let c = &coord_idents[i];
                vec![quote!(rhs[#c])]
            }
            _ => Vec::new(),
        },
    );
    let mass = function_body(
        &kernels.mass,
        limit,
        Parts {
            name: "mass_matrix".into(),
            params: quote!(p: &Params, q: &[f64; N]),
            args: quote!(p, q),
        },
        |slot| match slot {
            Slot::Mass(i, j) => mirrored(quote!(out), &coord_idents, i, j),
            _ => Vec::new(),
        },
    );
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

    fn beam() -> EquationsOfMotion {
        let text = include_str!("../../model/beam_particle.flex");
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
