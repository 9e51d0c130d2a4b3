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

use crate::emit::body::{Body, Parts};
use crate::emit::functions::{dag_body, Emitted, Names, Reads};
use crate::emit::tokens::{argument, doc, literal};
use crate::lower::accelerations::{Accelerations, SolveForm};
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
    let (pivots, accelerations) = pivots_and_accelerations(acc, &b, names);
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
    let doc = doc(&format!(
        "The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line \
         {} solve for this model's size, skipping the {} identically zero entries of \
         M's upper triangle ({ops}, {} entries of L). Returns the first pivot that is not \
         positive, leaving `qdd` untouched, when M is not positive definite.",
        solve_name(acc.form),
        acc.zero_entries,
        acc.factor_entries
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
    // What a time step calls may be inlined into a caller in another crate, as into its own.
    Emitted {
        item: quote! {
            #doc
            #lints
            #[inline]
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
/// its coordinate's index constant and its operand in `b`.
fn pivots_and_accelerations(
    acc: &Accelerations,
    b: &Body,
    names: &Names,
) -> (Vec<Check>, Vec<Write>) {
    let (mut pivots, mut accelerations) = (Vec::new(), Vec::new());
    let kernel = &acc.kernel;
    for (slot, &node) in kernel.slots.iter().zip(kernel.dag.outputs()) {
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

/// `pub fn accelerations_batch<const L: usize>(p, q, qd, inputs, qdd)`: the program of
/// [`accelerations_function`] over `L` states at once, every state-dependent value a
/// `Lanes<L>` (`flexlink_kernel_api`), so each operation is a loop over the lanes the compiler
/// vectorises; lane `k` is the scalar kernel on state `k`, bit for bit. Every lane's pivots
/// are checked before `qdd` is written: the first state that fails is the failure value.
/// `None` when the program is split into parts (a shared array of `f64` between them).
pub(crate) fn accelerations_batch_function(
    acc: &Accelerations,
    names: &Names,
    limit: usize,
) -> Option<Emitted> {
    let kernel = &acc.kernel;
    let parts = Parts {
        name: BATCH.into(),
        params: Reads::State.params([true; 5]),
        args: quote!(p, q, qd, inputs),
    };
    let b = dag_body(kernel, &kernel.dag, limit, &parts);
    if !b.helpers.is_empty() {
        return None;
    }
    let api = quote!(::flexlink_kernel_api);
    let lanes = quote!(#api::Lanes::<L>);
    let (pivots, accelerations) = pivots_and_accelerations(acc, &b, names);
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
    let mut statements = Vec::new();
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
    let doc = doc(&format!(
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
    let arg = |i: usize, name: &str| argument(reads[i], name);
    let (p, q, qd, inputs) = (arg(0, "p"), arg(1, "q"), arg(2, "qd"), arg(3, "inputs"));
    let qdd = argument(succeeds, "qdd");
    let name = quote::format_ident!("{BATCH}");
    Some(Emitted {
        item: quote! {
            #doc
            #lints
            pub fn #name<const L: usize>(
                #p: &Params,
                #q: &[[f64; L]; N],
                #qd: &[[f64; L]; N],
                #inputs: &[[f64; L]; NU],
                #qdd: &mut [[f64; L]; N],
            ) -> ::core::result::Result<(), #api::LaneNotPositiveDefinite> {
                #(#statements)*
            }
        },
        helpers: Vec::new(),
        uses_sin: b.uses_sin,
        uses_cos: b.uses_cos,
    })
}
