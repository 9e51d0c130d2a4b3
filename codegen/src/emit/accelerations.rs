//! The fused `accelerations` function of a model: the lowered program of M, `r - K q` and the
//! straight-line `L D L^T` solve, plain or in 2x2 blocks ([`crate::lower::accelerations`]),
//! then one sign check per pivot in factorization order and the writes of `q''`. The check is the only branch; a
//! pivot that is not positive (or NaN) returns
//! `Err(::flexlink_kernel_api::NotPositiveDefinite { pivot, value })` and leaves `qdd`
//! untouched, so the function never panics. Beside it, `accelerations_batch` runs the same
//! program on `L` states at once (Monte Carlo runs, parameter sweeps), lane `k` bit for bit the
//! scalar function on state `k`.

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use crate::emit::body::Body;
use crate::emit::functions::Emitted;
use crate::emit::prepared::Split;
use crate::emit::tokens::{argument, doc, literal};
use crate::lower::accelerations::{Accelerations, SolveForm};
use crate::lower::kernel::Slot;
use crate::plan::functions::Names;

/// The name of the emitted function.
const NAME: &str = "accelerations";

/// The name of the emitted function on prepared parameters, also the prefix of its parts.
const PREPARED: &str = "accelerations_prepared";

/// `pub fn accelerations_prepared(prepared, q, qd, inputs, qdd)`, the state program of the
/// split, and `pub fn accelerations(p, q, qd, inputs, qdd)`, the same with the parameters
/// prepared first; both `-> Result<(), NotPositiveDefinite>`.
pub(crate) fn accelerations_function(
    acc: &Accelerations,
    split: &Split,
    names: &Names,
    limit: usize,
) -> Emitted {
    let kernel = &acc.kernel;
    let mut b = split.state_body(kernel, limit, PREPARED);
    let error = quote!(::flexlink_kernel_api::NotPositiveDefinite);
    let (pivots, accelerations) = pivots_and_accelerations(acc, split, &b, names);
    let mut checks: Vec<TokenStream> = pivots
        .iter()
        .map(|Check { c, value, scale }| {
            let pivot = match scale {
                Some(scale) => quote!(#value / #scale),
                None => quote!(#value),
            };
            quote! {
                if !(#value > 0.0) {
                    return ::core::result::Result::Err(#error { pivot: #c, value: #pivot });
                }
            }
        })
        .collect();
    let writes: Vec<TokenStream> = accelerations
        .iter()
        .map(|(c, value)| quote!(qdd[#c] = #value;))
        .collect();
    let mut uses_qdd = !writes.is_empty();
    if let Some((k, value)) = acc.singular {
        let c = names.coordinate(k);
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
    let whole_doc = doc(&format!(
        "The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line \
         {} solve for this model's size, skipping the {} identically zero entries of \
         M's upper triangle ({ops}, {} entries of L). Returns the first pivot that is not \
         positive, leaving `qdd` untouched, when M is not positive definite. The same as \
         [`accelerations_prepared`] of [`Prepared::new`]`(p)`, bit for bit; a caller that \
         keeps the parameters fixed prepares them once.",
        solve_name(acc.form),
        acc.zero_entries,
        acc.factor_entries
    ));
    let prepared_doc = doc(&format!(
        "[`accelerations`] with the values of the parameters alone read from `prepared` \
         ({}; the other {} run in [`Prepared::new`]).",
        split.prepared.state.op_count(),
        split.prepared.prepare.op_count().total()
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
    let prepared_name = quote::format_ident!("{PREPARED}");
    let reads = if succeeds { b.reads } else { [false; 5] };
    let bindings = if succeeds {
        split.bindings(&b)
    } else {
        Vec::new()
    };
    let prepared = argument(!bindings.is_empty(), "prepared");
    let arg = |i: usize, name: &str| argument(reads[i], name);
    let (q, qd, inputs) = (arg(1, "q"), arg(2, "qd"), arg(3, "inputs"));
    let qdd = argument(uses_qdd, "qdd");
    let stmts = &b.statements;
    // What a time step calls may be inlined into a caller in another crate, as into its own.
    Emitted {
        item: quote! {
            #prepared_doc
            #lints
            #[inline]
            pub fn #prepared_name(
                #prepared: &Prepared,
                #q: &[f64; N],
                #qd: &[f64; N],
                #inputs: &[f64; NU],
                #qdd: &mut [f64; N],
            ) -> ::core::result::Result<(), #error> {
                #(#bindings)*
                #(#stmts)*
            }

            #whole_doc
            #[inline]
            pub fn #name(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64; NU],
                qdd: &mut [f64; N],
            ) -> ::core::result::Result<(), #error> {
                #prepared_name(&Prepared::new(p), q, qd, inputs, qdd)
            }
        },
        helpers: b.helpers,
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    }
}

/// How the doc comments name a form of the solve.
pub(crate) fn solve_name(form: SolveForm) -> &'static str {
    match form {
        SolveForm::Blocks => "block `L D L^T` (2x2 pivot blocks, adjugate form)",
        SolveForm::LatencyFirst | SolveForm::Fewest => "`L D L^T`",
    }
}

/// A coordinate's index constant and a value of it.
type Write = (Ident, TokenStream);

/// A pivot's check: its coordinate's index constant, the value whose sign is checked and the
/// positive scale that value carries (the pivot is `value / scale`).
struct Check {
    c: Ident,
    value: TokenStream,
    scale: Option<TokenStream>,
}

/// The pivots to check and the accelerations to write, in the kernel's slot order, each as
/// its coordinate's index constant and its operand in `b`, the body of the split's state
/// program.
fn pivots_and_accelerations(
    acc: &Accelerations,
    split: &Split,
    b: &Body,
    names: &Names,
) -> (Vec<Check>, Vec<Write>) {
    let (mut pivots, mut accelerations) = (Vec::new(), Vec::new());
    let outputs = split.prepared.state.outputs();
    for (slot, &node) in acc.kernel.slots.iter().zip(outputs) {
        let value = b.operands[node].clone();
        match *slot {
            Slot::Pivot(k) => pivots.push(Check {
                c: names.coordinate(k),
                value,
                scale: None,
            }),
            Slot::PivotScale(_) => {
                if let Some(check) = pivots.last_mut() {
                    check.scale = Some(value);
                }
            }
            Slot::Acceleration(i) => accelerations.push((names.coordinate(i), value)),
            _ => {}
        }
    }
    (pivots, accelerations)
}

/// The name of the emitted batch function.
const BATCH: &str = "accelerations_batch";

/// The name of the emitted batch function on prepared parameters.
const BATCH_PREPARED: &str = "accelerations_batch_prepared";

/// `pub fn accelerations_batch<const L: usize>(p, q, qd, inputs, qdd)`: the program of
/// [`accelerations_function`] over `L` states at once, every state-dependent value a
/// `Lanes<L>` (`flexlink_kernel_api`), so each operation is a loop over the lanes the compiler
/// vectorises; lane `k` is the scalar kernel on state `k`, bit for bit. Every lane's pivots
/// are checked before `qdd` is written: the first state that fails is the failure value.
/// `None` when the program is split into parts (a shared array of `f64` between them).
pub(crate) fn accelerations_batch_function(
    acc: &Accelerations,
    split: &Split,
    names: &Names,
    limit: usize,
) -> Option<Emitted> {
    let kernel = &acc.kernel;
    let b = split.state_body(kernel, limit, BATCH_PREPARED);
    if !b.helpers.is_empty() {
        return None;
    }
    let api = quote!(::flexlink_kernel_api);
    let lanes = quote!(#api::Lanes::<L>);
    let (pivots, accelerations) = pivots_and_accelerations(acc, split, &b, names);
    let checks = pivots.iter().map(|Check { c, value, scale }| {
        let pivot = match scale {
            Some(scale) => quote!(d / #lanes::from(#scale).0[lane]),
            None => quote!(d),
        };
        quote! {
            let d = #lanes::from(#value).0[lane];
            if !(d > 0.0) {
                return ::core::result::Result::Err(#api::LaneNotPositiveDefinite {
                    lane,
                    error: #api::NotPositiveDefinite { pivot: #c, value: #pivot },
                });
            }
        }
    });
    let writes = accelerations
        .iter()
        .map(|(c, value)| quote!(qdd[#c] = #lanes::from(#value).0;));
    let succeeds = acc.singular.is_none();
    let reads = if succeeds { b.reads } else { [false; 5] };
    let mut statements = if succeeds {
        split.bindings(&b)
    } else {
        Vec::new()
    };
    let prepared = argument(!statements.is_empty(), "prepared");
    if b.uses_sin {
        statements.push(quote!(
            #[inline(always)]
            fn sin<X: #api::Lane>(x: X) -> X {
                x.each(self::sin)
            }
        ));
    }
    if b.uses_cos {
        statements.push(quote!(
            #[inline(always)]
            fn cos<X: #api::Lane>(x: X) -> X {
                x.each(self::cos)
            }
        ));
    }
    for (used, name) in reads[1..4].iter().zip(["q", "qd", "inputs"]) {
        if *used {
            let name = quote::format_ident!("{name}");
            statements.push(quote!(let #name = #name.map(#api::Lanes);));
        }
    }
    if let Some((k, value)) = acc.singular {
        let c = names.coordinate(k);
        let value = literal(value);
        statements.push(quote! {
            if L > 0 {
                return ::core::result::Result::Err(#api::LaneNotPositiveDefinite {
                    lane: 0,
                    error: #api::NotPositiveDefinite { pivot: #c, value: #value },
                });
            }
            ::core::result::Result::Ok(())
        });
    } else {
        statements.extend(b.statements);
        if !pivots.is_empty() {
            statements.push(quote!(for lane in 0..L { #(#checks)* }));
        }
        statements.extend(writes);
        statements.push(quote!(::core::result::Result::Ok(())));
    }
    let whole_doc = doc(&format!(
        "[`accelerations`] of `L` states at once, state `k` in lane `k` of every argument: the \
         same program ({}) on arrays of `L` values the compiler vectorises, with the values \
         that read no state computed once. Lane `k` of `qdd` is [`accelerations`] of state \
         `k`, bit for bit. Every state's pivots are checked before `qdd` is written; the first \
         state whose mass matrix is not positive definite is the failure value, `qdd` untouched.",
        kernel.dag.op_count()
    ));
    // `Lanes::from` also of a value that is a batch already: a value may or may not read the
    // state, and the printer does not know which.
    let lints = quote!(
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::too_many_lines,
            clippy::neg_cmp_op_on_partial_ord,
            clippy::useless_conversion
        )]
    );
    let prepared_doc = doc(
        "[`accelerations_batch`] with the values of the parameters alone read from `prepared`.",
    );
    let arg = |i: usize, name: &str| argument(reads[i], name);
    let (q, qd, inputs) = (arg(1, "q"), arg(2, "qd"), arg(3, "inputs"));
    let qdd = argument(succeeds, "qdd");
    let name = quote::format_ident!("{BATCH}");
    let prepared_name = quote::format_ident!("{BATCH_PREPARED}");
    Some(Emitted {
        item: quote! {
            #prepared_doc
            #lints
            pub fn #prepared_name<const L: usize>(
                #prepared: &Prepared,
                #q: &[[f64; L]; N],
                #qd: &[[f64; L]; N],
                #inputs: &[[f64; L]; NU],
                #qdd: &mut [[f64; L]; N],
            ) -> ::core::result::Result<(), #api::LaneNotPositiveDefinite> {
                #(#statements)*
            }

            #whole_doc
            pub fn #name<const L: usize>(
                p: &Params,
                q: &[[f64; L]; N],
                qd: &[[f64; L]; N],
                inputs: &[[f64; L]; NU],
                qdd: &mut [[f64; L]; N],
            ) -> ::core::result::Result<(), #api::LaneNotPositiveDefinite> {
                #prepared_name(&Prepared::new(p), q, qd, inputs, qdd)
            }
        },
        helpers: Vec::new(),
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    })
}
