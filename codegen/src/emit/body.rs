//! The Rust printer of a [`Program`]: its statements as `quote!` tokens, its parts as private
//! functions that share one array of temporaries.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::emit::tokens::{coordinate_const, doc, ident, input_const, literal, output_const};
use crate::plan::program::{Index, Op, Operand, Place, Program, Stmt};

/// The statements evaluating a DAG and a way to name any of its nodes.
pub(crate) struct Body {
    pub(crate) statements: Vec<TokenStream>,
    pub(crate) operands: Vec<TokenStream>,
    /// Private functions the statements call when the DAG is split.
    pub(crate) helpers: Vec<TokenStream>,
    pub(crate) uses_sin: bool,
    pub(crate) uses_cos: bool,
    pub(crate) reads: [bool; 5],
}

/// How a split function's parts are declared and called.
pub(crate) struct Parts {
    /// Name prefix of the parts, e.g. `eval`.
    pub(crate) name: String,
    /// The parent's arguments without its outputs, e.g. `p: &Params, q: &[f64; N]`.
    pub(crate) params: TokenStream,
    /// The same as call arguments, e.g. `p, q`.
    pub(crate) args: TokenStream,
}

/// Most operations one emitted function holds; larger DAGs are split into parts that pass the
/// temporaries they share through one array, so rustc never sees a giant function.
pub const MAX_OPERATIONS_PER_FUNCTION: usize = 2000;

/// A place as a Rust expression: `p.l`, `q[THETA]`, `*out`.
pub(crate) fn place(p: &Place) -> TokenStream {
    let root = ident(p.root);
    let mut t = if p.deref {
        quote!(*#root)
    } else {
        quote!(#root)
    };
    if let Some(f) = &p.field {
        let f = ident(f);
        t = quote!(#t.#f);
    }
    for i in &p.index {
        let i = match i {
            Index::Coordinate(n) => {
                let c = coordinate_const(n);
                quote!(#c)
            }
            Index::Input(n) => {
                let c = input_const(n);
                quote!(#c)
            }
            Index::Output(n) => {
                let c = output_const(n);
                quote!(#c)
            }
            Index::Literal(k) => {
                let k = Literal::usize_unsuffixed(*k);
                quote!(#k)
            }
        };
        t = quote!(#t[#i]);
    }
    t
}

/// An operand as a Rust expression.
pub(crate) fn operand(o: &Operand) -> TokenStream {
    match o {
        Operand::Temp(k) => {
            let t = format_ident!("t{}", k);
            quote!(#t)
        }
        Operand::Shared(k) => {
            let k = Literal::usize_unsuffixed(*k);
            quote!(t[#k])
        }
        Operand::Const(c) => literal(*c),
        Operand::Place(p) => place(p),
    }
}

/// An operation as a Rust expression.
fn operation(op: &Op) -> TokenStream {
    let two = |a: &Operand, b: &Operand| (operand(a), operand(b));
    match op {
        Op::Add(a, b) => {
            let (a, b) = two(a, b);
            quote!(#a + #b)
        }
        Op::Sub(a, b) => {
            let (a, b) = two(a, b);
            quote!(#a - #b)
        }
        Op::Mul(a, b) => {
            let (a, b) = two(a, b);
            quote!(#a * #b)
        }
        Op::Div(a, b) => {
            let (a, b) = two(a, b);
            quote!(#a / #b)
        }
        Op::Neg(a) => {
            let a = operand(a);
            quote!(-#a)
        }
        Op::Sin(a) => {
            let a = operand(a);
            quote!(sin(#a))
        }
        Op::Cos(a) => {
            let a = operand(a);
            quote!(cos(#a))
        }
    }
}

/// One statement; `call` names the parts.
fn statement(s: &Stmt, call: &dyn Fn(usize) -> TokenStream) -> TokenStream {
    match s {
        Stmt::Let(k, op) => {
            let t = format_ident!("t{}", k);
            let e = operation(op);
            quote!(let #t = #e;)
        }
        Stmt::Store(slot, k) => {
            let s = operand(&Operand::Shared(*slot));
            let t = format_ident!("t{}", k);
            quote!(#s = #t;)
        }
        Stmt::Part(k) => call(*k),
        Stmt::Assign(p, v) => {
            let (p, v) = (place(p), operand(v));
            quote!(#p = #v;)
        }
        Stmt::AddAssign(p, v) => {
            let (p, v) = (place(p), operand(v));
            quote!(#p += #v;)
        }
    }
}

/// The Rust statements of a program, its parts as private functions named after `parts`.
pub(crate) fn body(program: &Program, parts: &Parts) -> Body {
    let (name, params, args) = (&parts.name, &parts.params, &parts.args);
    let width = Literal::usize_unsuffixed(program.shared);
    let call = |k: usize| {
        let f = format_ident!("{}_part{}", name, k);
        quote!(#f(#args, &mut t);)
    };
    let mut statements = Vec::new();
    if !program.parts.is_empty() {
        statements.push(quote!(let mut t = [0.0; #width];));
    }
    statements.extend(program.statements.iter().map(|s| statement(s, &call)));
    let helpers = program
        .parts
        .iter()
        .enumerate()
        .map(|(k, stmts)| {
            let stmts = stmts.iter().map(|s| statement(s, &call));
            let f = format_ident!("{}_part{}", name, k);
            let doc = doc(&format!(
                "Part {k} of [`{name}`], split to keep functions small."
            ));
            quote! {
                #doc
                #[allow(unused_variables, clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines, clippy::too_many_arguments)]
                fn #f(#params, t: &mut [f64; #width]) {
                    #(#stmts)*
                }
            }
        })
        .collect();
    Body {
        statements,
        operands: program.operands.iter().map(operand).collect(),
        helpers,
        uses_sin: program.uses_sin,
        uses_cos: program.uses_cos,
        reads: program.reads,
    }
}
