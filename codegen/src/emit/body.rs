//! Straight-line statements from a DAG, split into parts when a function would grow too large.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::emit::tokens::{doc, literal};
use crate::lower::dag::{Dag, InputClass, Node};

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

pub(crate) fn body(
    dag: &Dag,
    refs: &[TokenStream],
    classes: &[InputClass],
    limit: usize,
    parts: &Parts,
) -> Body {
    let nodes = dag.nodes();
    let mut reads = [false; 5];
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
                    InputClass::Acceleration => 4,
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
        reads: [true; 5],
    }
}
