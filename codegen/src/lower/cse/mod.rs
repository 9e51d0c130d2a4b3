//! Common-subexpression elimination: every output of a model into one hash-consed DAG.
//!
//! Polynomials are first rewritten in shared variables: negative powers of a parameter become
//! powers of its inverse, and the most frequent pairing `u^j l^-k` becomes powers of the ratio
//! `u/l`. Each polynomial is then factored recursively (multivariate Horner, `p = x^d p1 + p0`,
//! the variable chosen by class and frequency), univariate remainders are split into their
//! rational linear factors, sums keep their scaled terms until a product needs one node, and
//! integer powers are built as multiplication chains shared by every output. Several factoring
//! orders are tried and the cheapest DAG is kept. Maps are only looked up, never iterated, so the
//! result is deterministic.

mod factor;
mod graph;
mod rewrite;
mod scale;

use std::collections::{BTreeMap, BTreeSet};

use crate::algebra::poly::Expr;
use crate::algebra::rational::Rational;
use crate::lower::dag::{CseError, Dag, InputClass};
use crate::lower::reassociate;

use graph::Graph;

/// A monomial over the shared variables: `(variable, exponent)`, sorted, exponents positive.
type Mono = Vec<(usize, u32)>;
/// A polynomial over the shared variables: `(monomial, coefficient)`, sorted.
type Poly = Vec<(Mono, Rational)>;

/// Builds one DAG for all `exprs` at once over the named inputs; output `k` is `exprs[k]`.
/// Several factoring orders are tried and the one with the fewest operations is kept.
pub(crate) fn optimise(inputs: &[(String, InputClass)], exprs: &[Expr]) -> Result<Dag, CseError> {
    Ok(optimise_choice(inputs, &[], exprs)?.0)
}

/// [`optimise`] with `definitions`: named expressions over the inputs and earlier
/// definitions that `exprs` read as symbols (the values at a particle), each built once
/// before the outputs; those no output reads are left out.
pub(crate) fn optimise_defined(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
) -> Result<Dag, CseError> {
    Ok(optimise_choice(inputs, definitions, exprs)?.0)
}

/// The definitions `exprs` read, directly or through other definitions, in their order.
fn read_definitions(definitions: &[(String, Expr)], exprs: &[Expr]) -> Vec<(String, Expr)> {
    let mut read: std::collections::BTreeSet<crate::algebra::poly::Name> = BTreeSet::new();
    for e in exprs {
        read.extend(e.symbols());
    }
    let mut keep = vec![false; definitions.len()];
    for (k, (name, e)) in definitions.iter().enumerate().rev() {
        if read.contains(name.as_str()) {
            keep[k] = true;
            read.extend(e.symbols());
        }
    }
    definitions
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(d, _)| d.clone())
        .collect()
}

/// One way of factoring, as [`optimise`] tries them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Choice {
    strategy: Strategy,
    roots: bool,
    norm: Norm,
}

/// Every candidate in the order tried; on ties the first wins.
fn choices() -> impl Iterator<Item = Choice> {
    Strategy::CANDIDATES.into_iter().flat_map(|strategy| {
        [true, false].into_iter().flat_map(move |roots| {
            [Norm::Lead, Norm::Content, Norm::Mode].map(|norm| Choice {
                strategy,
                roots,
                norm,
            })
        })
    })
}

/// [`optimise`] and the choice that won, so that programs of the same shape (the elements of
/// one mesh) can be built with it directly instead of searching again. The choices are ranked
/// by their factored operations; the constant factors are pushed down ([`scale`]) only in those
/// within a few operations of the best, where the pass can change the order.
pub(crate) fn optimise_choice(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
) -> Result<(Dag, Choice), CseError> {
    let definitions = read_definitions(definitions, exprs);
    let candidates = factor_all(inputs, &definitions, exprs)?;
    let least = candidates.iter().map(|c| c.0).min().unwrap_or(0);
    let close = least + (least / 20).max(4);
    let mut best: Option<(Dag, Choice)> = None;
    for (ops, graph, outputs, choice) in candidates {
        if ops > close {
            continue;
        }
        let dag = finish(graph, &outputs, inputs.len());
        if best
            .as_ref()
            .is_none_or(|(b, _)| dag.op_count().total() < b.op_count().total())
        {
            best = Some((dag, choice));
        }
    }
    // There are candidates, so `best` is set; an empty DAG is the harmless fallback.
    Ok(best.unwrap_or_else(|| {
        let fallback = Choice {
            strategy: Strategy::CANDIDATES[0],
            roots: true,
            norm: Norm::Lead,
        };
        (Dag::compact(Vec::new(), Vec::new(), inputs.len()), fallback)
    }))
}

/// Every choice factored, in the order of [`choices`], with its operation count; the choices
/// are independent, so they are shared out among the machine's threads.
#[allow(clippy::type_complexity)]
fn factor_all(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
) -> Result<Vec<(usize, Graph, Vec<usize>, Choice)>, CseError> {
    let all: Vec<Choice> = choices().collect();
    let one = |choice: Choice| {
        factor(inputs, definitions, exprs, choice).map(|(graph, outputs)| {
            let ops = Dag::compact(graph.nodes.clone(), outputs.clone(), inputs.len())
                .op_count()
                .total();
            (ops, graph, outputs, choice)
        })
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get().min(4));
    if threads < 2 {
        return all.into_iter().map(one).collect();
    }
    // Thread `t` takes choices `t, t + threads, ...`; the results go back in order.
    let mut slots: Vec<Option<Result<_, CseError>>> = (0..all.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let all = &all;
                let one = &one;
                // The factoring recurses over the variables: the main thread's stack size,
                // not a spawned thread's default.
                std::thread::Builder::new()
                    .stack_size(FACTOR_STACK)
                    .spawn_scoped(scope, move || {
                        (t..all.len())
                            .step_by(threads)
                            .map(|k| (k, one(all[k])))
                            .collect::<Vec<_>>()
                    })
            })
            .collect();
        for h in handles {
            let Ok(h) = h else {
                // No thread to be had: factor this share here.
                continue;
            };
            match h.join() {
                Ok(done) => {
                    for (k, r) in done {
                        slots[k] = Some(r);
                    }
                }
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    });
    slots
        .into_iter()
        .zip(&all)
        .map(|(slot, &choice)| slot.unwrap_or_else(|| one(choice)))
        .collect()
}

/// The stack of a thread that factors (bytes): that of a main thread.
const FACTOR_STACK: usize = 8 << 20;

/// The DAG of one factoring choice.
pub(crate) fn build_with(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
    choice: Choice,
) -> Result<Dag, CseError> {
    let (graph, outputs) = factor(inputs, definitions, exprs, choice)?;
    Ok(finish(graph, &outputs, inputs.len()))
}

fn factor(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
    choice: Choice,
) -> Result<(Graph, Vec<usize>), CseError> {
    factor::Builder::run(
        inputs,
        definitions,
        exprs,
        choice.strategy,
        choice.roots,
        choice.norm,
    )
}

/// The factored nodes with the constant factors pushed down, as a DAG of what the outputs
/// read, its chains reassociated.
fn finish(mut graph: Graph, outputs: &[usize], inputs: usize) -> Dag {
    let outputs = scale::push_constants(&mut graph, outputs);
    reassociate::reassociate(Dag::compact(graph.nodes, outputs, inputs))
}

/// How the factoring variable is chosen: by class rank first (`tiered`) or by how many terms
/// hold it first, with the rank of each class of variable breaking ties.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Strategy {
    tiered: bool,
    /// Rank (lower first) of: velocities and inputs, coordinates, parameters, sin/cos,
    /// inverses, ratios.
    order: [u32; 6],
}

impl Strategy {
    /// The orders tried; the cheapest result wins. Ratios and sin/cos late keeps the
    /// remaining coefficient polynomials univariate, which the root factoring shares.
    const CANDIDATES: [Strategy; 4] = [
        Strategy {
            tiered: true,
            order: [1, 2, 3, 4, 5, 6],
        },
        Strategy {
            tiered: true,
            order: [1, 3, 2, 4, 5, 6],
        },
        Strategy {
            tiered: true,
            order: [2, 3, 1, 4, 5, 6],
        },
        Strategy {
            tiered: false,
            order: [1, 2, 3, 4, 5, 6],
        },
    ];
}

/// Which constant a polynomial is divided by before it is built (and shared): the choice decides
/// how many coefficients become one and cost no multiplication.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Norm {
    /// The first coefficient in canonical order.
    Lead,
    /// The rational content (gcd of the coefficients), with the first one's sign.
    Content,
    /// The most frequent coefficient magnitude, with the first one's sign.
    Mode,
}

impl Norm {
    /// The divisor of `p`, or `None` to use the first coefficient.
    fn factor(&self, p: &Poly) -> Option<Rational> {
        let first = &p.first()?.1;
        let signed = |c: Rational| if first.is_negative() { -&c } else { c };
        match self {
            Norm::Lead => None,
            Norm::Content => {
                let (mut num, mut den) = (0i64, 1i64);
                for (_, c) in p {
                    let Rational::Small(n, d) = c else {
                        return None;
                    };
                    num = gcd(num, *n);
                    den = den.checked_mul(*d / gcd(den, *d))?;
                }
                Rational::new(num, den).map(signed)
            }
            Norm::Mode => {
                let mut counts: BTreeMap<Rational, usize> = BTreeMap::new();
                for (_, c) in p {
                    *counts.entry(c.abs()).or_insert(0) += 1;
                }
                let best = counts
                    .iter()
                    .max_by_key(|(_, n)| **n)
                    .map(|(c, _)| c.clone())?;
                Some(signed(best))
            }
        }
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a.abs()
    } else {
        gcd(b, a % b)
    }
}
