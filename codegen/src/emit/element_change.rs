//! `element_shared` and `rhs_and_changing_mass_element`: what changes in a beam element from one
//! state to the next (see `lower::element_change`), for an assembly that keeps the fixed part
//! of the mass matrix and its factors. The kernel writes its outputs, so its buffer needs no
//! clearing between elements.

use proc_macro2::Literal;
use quote::quote;

use crate::emit::body::{body, Parts};
use crate::emit::element::element_ref;
use crate::emit::functions::{lints, Emitted};
use crate::emit::program::{lower, Index, Operand, Place, Program};
use crate::emit::tokens::{argument, doc};
use crate::lang::sema::{ELEMENT_LENGTH, ELEMENT_START};
use crate::lower::dag::{InputClass, Node};
use crate::lower::element_change::{ChangeKernels, SHARED_PREFIX};
use crate::lower::kernel::{Kernel, Slot};

/// Which arguments a kernel's DAG reads: `p`, `x_e`, `h_e`, `qe`, `qde`, `shared`.
fn reads(kernel: &Kernel) -> [bool; 6] {
    let mut used = [false; 6];
    for node in kernel.dag.nodes() {
        let Node::Input(k) = node else { continue };
        let (name, class) = &kernel.inputs[*k];
        let at = match (name.as_str(), class) {
            (n, _) if n.starts_with(SHARED_PREFIX) => 5,
            (ELEMENT_START, _) => 1,
            (ELEMENT_LENGTH, _) => 2,
            (_, InputClass::Coordinate) => 3,
            (_, InputClass::Velocity) => 4,
            _ => 0,
        };
        used[at] = true;
    }
    used
}

/// The program of `kernel` writing (not adding) each output to `targets` of its slot.
fn program(kernel: &Kernel, limit: usize, targets: &dyn Fn(usize) -> Place) -> Program {
    let refs: Vec<Operand> = kernel
        .inputs
        .iter()
        .map(|(n, class)| match n.strip_prefix(SHARED_PREFIX) {
            Some(k) => Operand::Place(Place::at(
                "shared",
                vec![Index::Literal(k.parse().unwrap_or(0))],
            )),
            None => element_ref(n, *class, kernel),
        })
        .collect();
    let classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
    let mut program = lower(&kernel.dag, &refs, &classes, limit);
    program.write_outputs(&kernel.dag, &mut |k| vec![targets(k)], false);
    program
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
    let used = reads(&change.shared);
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
    let used = reads(kernel);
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
