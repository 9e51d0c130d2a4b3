//! The Rust printer of the kernel functions of [`crate::plan::functions`]: one emitter turns a
//! [`KernelFunction`] into the function, its parts when it is split and, on a mesh of
//! piecewise terms, one function per element with the `match` that selects it; and the Rust
//! spelling of the plan's argument lists and output parameters.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use crate::emit::body::{body, Body, Parts};
use crate::emit::tokens::{argument, coordinate_const, doc, ident};
use crate::lower::dag::Dag;
use crate::lower::kernel::Kernel;
use crate::plan::functions::{
    dag_program, function_program, Destination, KernelFunction, Names, Reads, ARGUMENTS,
};

impl Reads {
    /// The parameter list, e.g. `p: &Params, q: &[f64; N]`; an argument whose `used` entry is
    /// false is `_`-prefixed.
    pub(crate) fn params(self, used: [bool; 5]) -> TokenStream {
        let types = [
            quote!(&Params),
            quote!(&[f64; N]),
            quote!(&[f64; N]),
            quote!(&[f64; NU]),
            quote!(&[f64; N]),
        ];
        let params = (0..self.count()).map(|i| {
            let name = argument(used[i], ARGUMENTS[i]);
            let ty = &types[i];
            quote!(#name: #ty)
        });
        quote!(#(#params),*)
    }

    /// The argument names, e.g. `p, q`, followed by `outputs`.
    pub(crate) fn args(self, outputs: &[(&str, TokenStream)]) -> TokenStream {
        let names = ARGUMENTS[..self.count()]
            .iter()
            .chain(outputs.iter().map(|(n, _)| n))
            .map(|n| ident(n));
        quote!(#(#names),*)
    }

    /// How the parts of a split function are declared and called.
    fn parts(self, name: &str) -> Parts {
        Parts {
            name: name.into(),
            params: self.params([true; 5]),
            args: self.args(&[]),
        }
    }
}

impl Destination {
    /// The output parameters, names and types.
    pub(crate) fn outputs(self) -> Vec<(&'static str, TokenStream)> {
        match self {
            Destination::Output => vec![("out", quote!(&mut Output))],
            Destination::MassAndRhs => vec![
                ("mass", quote!(&mut [[f64; N]; N])),
                ("rhs", quote!(&mut [f64; N])),
            ],
            Destination::Mass => vec![("out", quote!(&mut [[f64; N]; N]))],
            Destination::Forces => vec![("out", quote!(&mut [f64; N]))],
            Destination::Power => vec![("out", quote!(&mut f64))],
            Destination::Jacobians => vec![("out", quote!(&mut Jacobians))],
            Destination::Shapes => vec![("out", quote!(&mut [f64; NS]))],
        }
    }
}

impl Names {
    /// The Rust index constant of coordinate `i`, e.g. `THETA`.
    pub(crate) fn coordinate(&self, i: usize) -> Ident {
        coordinate_const(&self.coordinates[i])
    }
}

/// A function's item and the private items it calls.
pub(crate) struct Emitted {
    /// The `pub fn`.
    pub(crate) item: TokenStream,
    /// Its parts and element functions.
    pub(crate) helpers: Vec<TokenStream>,
    /// Whether it calls `sin`.
    pub(crate) uses_sin: bool,
    /// Whether it calls `cos`.
    pub(crate) uses_cos: bool,
}

/// The allow list of every emitted kernel function.
pub(crate) fn lints() -> TokenStream {
    quote!(
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::too_many_lines
        )]
    )
}

/// Emits one kernel function; `select` is the expression of the element index on a mesh.
pub(crate) fn emit_function(
    f: &KernelFunction<'_>,
    names: &Names,
    limit: usize,
    select: Option<&TokenStream>,
) -> Emitted {
    let program = function_program(f, &f.kernel.dag, limit, names, false).0;
    let mut base = body(&program, &f.reads.parts(f.name));
    if let (Some(el), Some(select)) = (&f.kernel.elements, select) {
        let outputs = f.destination.outputs();
        let mut arms = Vec::new();
        for (e, piece) in el.pieces.iter().enumerate() {
            let name = format!("{}_element{e}", f.name);
            let (item, b) = element_function(f, piece, limit, &name, &outputs, names, e);
            base.uses_sin |= b.uses_sin;
            base.uses_cos |= b.uses_cos;
            base.helpers.extend(b.helpers);
            base.helpers.push(item);
            let call = ident(&name);
            let args = f.reads.args(&outputs);
            if e + 1 == el.pieces.len() {
                arms.push(quote!(_ => #call(#args),));
            } else {
                let e = Literal::usize_unsuffixed(e);
                arms.push(quote!(#e => #call(#args),));
            }
        }
        base.statements.push(quote!(match #select { #(#arms)* }));
        base.reads = [true; 5];
    }
    let doc = doc(&f.doc);
    let lints = lints();
    let name = ident(f.name);
    let params = f.reads.params(base.reads);
    let outputs = f.destination.outputs().into_iter().map(|(n, ty)| {
        let n = ident(n);
        quote!(#n: #ty)
    });
    let stmts = &base.statements;
    // What a time step calls may be inlined into a caller in another crate, as into its own.
    let inline = matches!(f.destination, Destination::MassAndRhs).then(|| quote!(#[inline]));
    Emitted {
        item: quote! {
            #doc
            #lints
            #inline
            pub fn #name(#params, #(#outputs),*) {
                #(#stmts)*
            }
        },
        helpers: base.helpers,
        uses_sin: base.uses_sin,
        uses_cos: base.uses_cos,
    }
}

/// The Rust statements of `dag` over the kernel's inputs.
pub(crate) fn dag_body(kernel: &Kernel, dag: &Dag, limit: usize, parts: &Parts) -> Body {
    body(&dag_program(kernel, dag, limit), parts)
}

/// One element's function: its own shared temporaries, then its terms added to the outputs.
fn element_function(
    f: &KernelFunction<'_>,
    piece: &Dag,
    limit: usize,
    name: &str,
    outputs: &[(&str, TokenStream)],
    names: &Names,
    element: usize,
) -> (TokenStream, Body) {
    let (program, writes) = function_program(f, piece, limit, names, true);
    let b = body(&program, &f.reads.parts(name));
    let params = f.reads.params(b.reads);
    // An element that adds nothing leaves its outputs untouched.
    let outputs = outputs.iter().map(|(n, ty)| {
        let n = argument(writes, n);
        quote!(#n: #ty)
    });
    let call = ident(name);
    let doc = doc(&format!(
        "The terms of element {element} alone, added to the shared ones ({}).",
        piece.op_count()
    ));
    let stmts = &b.statements;
    let item = quote! {
        #doc
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
        fn #call(#params, #(#outputs),*) {
            #(#stmts)*
        }
    };
    (item, b)
}
