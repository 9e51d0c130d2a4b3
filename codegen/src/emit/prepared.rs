//! The `Prepared` struct of a model with a fused kernel: the parameters and the values of the
//! parameters alone that `accelerations_prepared` reads ([`crate::lower::prepared`]), computed
//! once by `Prepared::new`. The runtime keeps one per parameter set, so a time step repeats
//! none of those operations.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::emit::body::{body, Body, Parts};
use crate::emit::functions::Emitted;
use crate::emit::tokens::doc;
use crate::lower::dag::{InputClass, Node};
use crate::lower::kernel::Kernel;
use crate::lower::prepared::{split_at_parameters, Prepared};
use crate::plan::functions::{dag_program, input_refs};
use crate::plan::program::{lower, Index, Operand, Place, Program};

/// The fused kernel split at its values of the parameters alone, with what the state program
/// reads of `Prepared`.
pub(crate) struct Split {
    pub(crate) prepared: Prepared,
    /// Whether the state program reads a parameter itself (`p.m`).
    pub(crate) reads_params: bool,
    /// Whether it reads a prepared value (`c[3]`).
    pub(crate) reads_values: bool,
}

impl Split {
    /// `kernel`'s program split at its parameters.
    pub(crate) fn of(kernel: &Kernel) -> Split {
        let parameter: Vec<bool> = kernel
            .inputs
            .iter()
            .map(|(_, class)| *class == InputClass::Parameter)
            .collect();
        let prepared = split_at_parameters(&kernel.dag, &parameter);
        let inputs = parameter.len();
        let read = |f: &dyn Fn(usize) -> bool| {
            prepared
                .state
                .nodes()
                .iter()
                .any(|n| matches!(*n, Node::Input(k) if f(k)))
        };
        Split {
            reads_params: read(&|k| k < inputs && parameter[k]),
            reads_values: read(&|k| k >= inputs),
            prepared,
        }
    }

    /// The Rust statements of the state program: the kernel's own inputs as every kernel names
    /// them, the prepared values as `c[k]`; the parts of a split program take `p` and `c`.
    pub(crate) fn state_body(&self, kernel: &Kernel, limit: usize, name: &str) -> Body {
        let program = self.program(kernel, limit, Place::at("c", Vec::new()));
        let width = Literal::usize_unsuffixed(self.prepared.values());
        let parts = Parts {
            name: name.into(),
            params: quote!(
                p: &Params,
                c: &[f64; #width],
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64; NU]
            ),
            args: quote!(p, c, q, qd, inputs),
        };
        body(&program, &parts)
    }

    /// The state program with the prepared values as `c->values[k]`, as C names them.
    pub(crate) fn state_program(&self, kernel: &Kernel, limit: usize) -> Program {
        self.program(kernel, limit, Place::field("c", "values", Vec::new()))
    }

    /// The state program over the kernel's inputs as every kernel names them and the prepared
    /// values as entries of `values`.
    fn program(&self, kernel: &Kernel, limit: usize, values: Place) -> Program {
        let mut refs = input_refs(kernel);
        let mut classes: Vec<InputClass> = kernel.inputs.iter().map(|(_, c)| *c).collect();
        for k in 0..self.prepared.values() {
            let mut value = values.clone();
            value.index.push(Index::Literal(k));
            refs.push(Operand::Place(value));
            classes.push(InputClass::Parameter);
        }
        lower(&self.prepared.state, &refs, &classes, limit)
    }

    /// `let p = &prepared.params; let c = &prepared.values;`, each where the body reads it.
    pub(crate) fn bindings(&self, b: &Body) -> Vec<TokenStream> {
        let split = !b.helpers.is_empty();
        let mut bindings = Vec::new();
        if self.reads_params || split {
            bindings.push(quote!(let p = &prepared.params;));
        }
        if self.reads_values || split {
            bindings.push(quote!(let c = &prepared.values;));
        }
        bindings
    }
}

/// `pub struct Prepared` and `Prepared::new`, the program of the prepared values.
pub(crate) fn prepared_items(kernel: &Kernel, split: &Split, limit: usize) -> Emitted {
    let prepare = &split.prepared.prepare;
    let parts = Parts {
        name: "prepare".into(),
        params: quote!(p: &Params),
        args: quote!(p),
    };
    let b = body(&dag_program(kernel, prepare, limit), &parts);
    let values = prepare.outputs().iter().map(|&o| &b.operands[o]);
    let width = Literal::usize_unsuffixed(split.prepared.values());
    let stmts = &b.statements;
    let struct_doc = doc(&format!(
        "The parameters with the {} values of the parameters alone that \
         [`accelerations_prepared`] reads ({}), computed once per parameter set by \
         [`Prepared::new`] so that a time step repeats none of them.",
        split.prepared.values(),
        prepare.op_count()
    ));
    let lints = quote!(
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::too_many_lines
        )]
    );
    Emitted {
        item: quote! {
            #struct_doc
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct Prepared {
                params: Params,
                values: [f64; #width],
            }

            impl Prepared {
                /// The prepared values of the parameters `p`.
                #lints
                #[inline]
                pub fn new(p: &Params) -> Prepared {
                    #(#stmts)*
                    Prepared { params: *p, values: [#(#values),*] }
                }

                /// The parameters the values were computed from.
                pub fn params(&self) -> &Params {
                    &self.params
                }
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lower::accelerations::Accelerations;
    use crate::lower::dag::Dag;
    use crate::mechanics::EquationsOfMotion;

    /// Whether each node reads a coordinate, velocity or input, through any of its operands.
    fn reads_state(dag: &Dag, kernel: &Kernel) -> Vec<bool> {
        let mut state = Vec::with_capacity(dag.nodes().len());
        for node in dag.nodes() {
            let reads = match *node {
                Node::Input(k) => kernel
                    .inputs
                    .get(k)
                    .is_some_and(|(_, class)| *class != InputClass::Parameter),
                Node::Const(_) => false,
                _ => node.children().any(|c| state[c]),
            };
            state.push(reads);
        }
        state
    }

    #[test]
    fn the_fused_kernel_of_beam_particle_repeats_no_operation_on_the_parameters_alone() {
        let text = include_str!("../../../model/beam_particle.flex");
        let eom = EquationsOfMotion::from_source(text).expect("model derives");
        let acc = Accelerations::new(&eom).expect("lowers");
        let split = Split::of(&acc.kernel);
        let (whole, state) = (acc.kernel.dag.op_count(), split.prepared.state.op_count());
        let prepare = split.prepared.prepare.op_count();
        // Every operation is in one program or the other, none twice.
        assert_eq!(state.total() + prepare.total(), whole.total());
        // `1 / l` moves out; the divisions of the solve stay.
        assert_eq!(state.divs + 1, whole.divs);
        assert!(prepare.total() >= 10, "{prepare}");
        assert!(split.reads_params && split.reads_values);
        // Every operation left reads the state.
        let reads = reads_state(&split.prepared.state, &acc.kernel);
        for (i, node) in split.prepared.state.nodes().iter().enumerate() {
            assert!(!node.is_operation() || reads[i], "node {i}: {node:?}");
        }
    }
}
