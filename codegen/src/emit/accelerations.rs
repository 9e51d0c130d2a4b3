//! The fused `accelerations` function of a model: the lowered program of M, `r - K q` and the
//! straight-line `L D L^T` solve ([`crate::lower::accelerations`]), then one sign check per
//! pivot in factorization order and the writes of `q''`. The check is the only branch; a
//! pivot that is not positive (or NaN) returns
//! `Err(::flexlink_kernel_api::NotPositiveDefinite { pivot, value })` and leaves `qdd`
//! untouched, so the function never panics.

use quote::quote;

use crate::emit::body::Parts;
use crate::emit::functions::{dag_body, Emitted, Names, Reads};
use crate::emit::tokens::{argument, doc, literal};
use crate::lower::accelerations::Accelerations;
use crate::lower::kernel::Slot;

/// The name of the emitted function, also the prefix of its parts.
const NAME: &str = "accelerations";

/// `pub fn accelerations(p, q, qd, inputs, qdd) -> Result<(), NotPositiveDefinite>`.
pub(crate) fn accelerations_function(acc: &Accelerations, names: &Names, limit: usize) -> Emitted {
    let kernel = &acc.kernel;
    let reads = Reads::State;
    let parts = Parts {
        name: NAME.into(),
        params: reads.params([true; 5]),
        args: quote!(p, q, qd, inputs),
    };
    let mut b = dag_body(kernel, &kernel.dag, limit, &parts);
    let error = quote!(::flexlink_kernel_api::NotPositiveDefinite);
    let mut checks = Vec::new();
    let mut writes = Vec::new();
    for (slot, &node) in kernel.slots.iter().zip(kernel.dag.outputs()) {
        let value = &b.operands[node];
        match *slot {
            Slot::Pivot(k) => {
                let c = &names.coordinates[k];
                checks.push(quote! {
                    if !(#value > 0.0) {
                        return ::core::result::Result::Err(#error { pivot: #c, value: #value });
                    }
                });
            }
            Slot::Acceleration(i) => {
                let c = &names.coordinates[i];
                writes.push(quote!(qdd[#c] = #value;));
            }
            _ => {}
        }
    }
    let mut uses_qdd = !writes.is_empty();
    if let Some((k, value)) = acc.singular {
        let c = &names.coordinates[k];
        let value = literal(value);
        checks.push(quote! {
            return ::core::result::Result::Err(#error { pivot: #c, value: #value });
        });
        uses_qdd = false;
    }
    b.statements.extend(checks);
    let succeeds = acc.singular.is_none();
    b.statements.extend(writes);
    if succeeds {
        b.statements.push(quote!(::core::result::Result::Ok(())));
    }
    let ops = kernel.dag.op_count();
    let doc = doc(&format!(
        "The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line \
         `L D L^T` solve for this model's size, skipping the {} identically zero entries of \
         M's upper triangle ({ops}, {} entries of L). Returns the first pivot that is not \
         positive, leaving `qdd` untouched, when M is not positive definite.",
        acc.zero_entries, acc.factor_entries
    ));
    // `!(d > 0.0)` on purpose: it is also true for NaN.
    let lints = quote!(
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::too_many_lines,
            clippy::neg_cmp_op_on_partial_ord
        )]
    );
    let name = quote::format_ident!("{NAME}");
    let params = reads.params(if succeeds { b.reads } else { [false; 5] });
    let qdd = argument(uses_qdd, "qdd");
    let stmts = &b.statements;
    Emitted {
        item: quote! {
            #doc
            #lints
            pub fn #name(
                #params,
                #qdd: &mut [f64; N],
            ) -> ::core::result::Result<(), #error> {
                #(#stmts)*
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}
