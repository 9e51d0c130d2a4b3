//! `element_shared` and `rhs_and_changing_mass_element`: what changes in a beam element from one
//! state to the next (see `lower::element_change`), for an assembly that keeps the fixed part
//! of the mass matrix and its factors. The kernel writes its outputs, so its buffer needs no
//! clearing between elements.

use proc_macro2::Literal;
use quote::quote;

use crate::emit::body::{body, Body, Parts};
use crate::emit::functions::{lints, Emitted};
use crate::emit::tokens::{argument, doc};
use crate::lower::dag::Node;
use crate::lower::element_change::{ChangeKernels, SHARED_PREFIX};
use crate::lower::kernel::{Kernel, Slot};
use crate::plan::element::{element_program_into, read_inputs};
use crate::plan::program::{Index, Place, Program};

/// Which arguments the program of `kernel` reads: `p`, `x_e`, `h_e`, `qe`, `qde`, `shared`
/// (`b` its body, which knows the coordinates and velocities read).
fn reads(kernel: &Kernel, b: &Body) -> [bool; 6] {
    let (p, x_e, h_e, _) = read_inputs(&kernel.dag, &kernel.inputs);
    let shared = kernel
        .dag
        .nodes()
        .iter()
        .any(|n| matches!(n, Node::Input(k) if kernel.inputs[*k].0.starts_with(SHARED_PREFIX)));
    [p, x_e, h_e, b.reads[1], b.reads[2], shared]
}

/// The program of `kernel` writing (not adding) each output to `targets` of its slot.
fn program(kernel: &Kernel, limit: usize, targets: &dyn Fn(usize) -> Place) -> Program {
    element_program_into(kernel, limit, &mut |k| vec![targets(k)], false)
}

/// The constants and the output type, then the two kernels.
pub(crate) fn change_functions(change: &ChangeKernels, limit: usize) -> Vec<Emitted> {
    let lit = Literal::usize_unsuffixed;
    let shared_len = lit(change.shared.slots.len());
    let changes = lit(change.mass_entries.len());
    let entries = change.mass_entries.iter().map(|&(i, j)| {
        let (i, j) = (lit(i), lit(j));
        quote!((#i, #j))
    });
    let lints = lints();

    let shared = program(&change.shared, limit, &|k| {
        Place::at("out", vec![Index::Literal(k)])
    });
    let parts = Parts {
        name: "element_shared".into(),
        params: quote!(p: &Params, qe: &[f64; NE], qde: &[f64; NE]),
        args: quote!(p, qe, qde),
    };
    let b = body(&shared, &parts);
    let split = !b.helpers.is_empty();
    let used = reads(&change.shared, &b);
    let (p, qe, qde) = (
        argument(used[0] || split, "p"),
        argument(used[3] || split, "qe"),
        argument(used[4] || split, "qde"),
    );
    let out = argument(!change.shared.slots.is_empty(), "out");
    let stmts = &b.statements;
    let shared_doc = doc(&format!(
        "The values every element's `rhs_and_changing_mass_element` reads that depend only on \
         the parameters and the coordinates all elements share (every element's `qe` holds \
         the same values after the field's): computed once per state, written to `out` ({}).",
        change.shared.dag.op_count()
    ));
    let first = Emitted {
        item: quote! {
            /// The number of values of [`element_shared`].
            pub const ELEMENT_SHARED: usize = #shared_len;
            /// The number of entries of the beam element's mass matrix that change with the
            /// state (in its upper triangle).
            pub const ELEMENT_MASS_CHANGES: usize = #changes;
            /// Those entries `(i, j)`, `i <= j`, in the order of [`ElementChange::mass`]: the
            /// others are fixed by the parameters, `x_e` and `h_e`.
            pub const ELEMENT_MASS_CHANGING: [(usize, usize); ELEMENT_MASS_CHANGES] = [#(#entries),*];
            /// What changes in one beam element from one state to the next: its right-hand
            /// side and the entries of its mass matrix that are not fixed.
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct ElementChange {
                /// The element's right-hand side.
                pub rhs: [f64; NE],
                /// The entries of its mass matrix at [`ELEMENT_MASS_CHANGING`].
                pub mass: [f64; ELEMENT_MASS_CHANGES],
            }
            impl ElementChange {
                /// All zeros.
                pub const ZERO: ElementChange = ElementChange {
                    rhs: [0.0; NE],
                    mass: [0.0; ELEMENT_MASS_CHANGES],
                };
            }
            #shared_doc
            #lints
            pub fn element_shared(#p: &Params, #qe: &[f64; NE], #qde: &[f64; NE], #out: &mut [f64; ELEMENT_SHARED]) {
                #(#stmts)*
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    };

    let kernel = &change.change;
    let ne = kernel.slots.len() - change.mass_entries.len();
    let prog = program(kernel, limit, &|k| {
        let lit = Index::Literal;
        match kernel.slots[k] {
            Slot::Rhs(i) => Place::field("out", "rhs", vec![lit(i)]),
            _ => Place::field("out", "mass", vec![lit(k - ne)]),
        }
    });
    let parts = Parts {
        name: "rhs_and_changing_mass_element".into(),
        params: quote!(p: &Params, x_e: f64, h_e: f64, qe: &[f64; NE], qde: &[f64; NE], shared: &[f64; ELEMENT_SHARED]),
        args: quote!(p, x_e, h_e, qe, qde, shared),
    };
    let b = body(&prog, &parts);
    let split = !b.helpers.is_empty();
    let used = reads(kernel, &b);
    let names = ["p", "x_e", "h_e", "qe", "qde", "shared"];
    let [p, x_e, h_e, qe, qde, shared] =
        std::array::from_fn(|k| argument(used[k] || split, names[k]));
    let stmts = &b.statements;
    let change_doc = doc(&format!(
        "The beam element's right-hand side and the entries of its mass matrix that change \
         with the state ([`ELEMENT_MASS_CHANGING`]) on one element from `x_e` to `x_e + h_e`, \
         written to `out`; `shared` from [`element_shared`] at the same state ({}).",
        kernel.dag.op_count()
    ));
    let second = Emitted {
        item: quote! {
            #change_doc
            #lints
            pub fn rhs_and_changing_mass_element(#p: &Params, #x_e: f64, #h_e: f64, #qe: &[f64; NE], #qde: &[f64; NE], #shared: &[f64; ELEMENT_SHARED], out: &mut ElementChange) {
                #(#stmts)*
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    };
    vec![first, second]
}
