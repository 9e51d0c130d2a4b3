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

use factor::Factored;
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
    forms: Forms,
}

/// Which forms are split along their gradients before Horner sees them
/// (`factor::Builder::build_form`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Forms {
    /// None: Horner throughout.
    Horner,
    /// Quadratic forms in the coordinates.
    Quadratic,
    /// Those and bilinear forms in velocities and coordinates.
    QuadraticAndBilinear,
}

/// Every Horner candidate in the order tried; on ties the first wins.
fn choices() -> impl Iterator<Item = Choice> {
    Strategy::CANDIDATES.into_iter().flat_map(|strategy| {
        [true, false].into_iter().flat_map(move |roots| {
            [Norm::Lead, Norm::Content, Norm::Mode].map(|norm| Choice {
                strategy,
                roots,
                norm,
                forms: Forms::Horner,
            })
        })
    })
}

/// How many of the best Horner choices the gradient split of forms is tried on.
const SPLIT_TRIES: usize = 3;

/// Operations within which a candidate is still worth finishing: a few above the least.
fn close_to(least: usize) -> usize {
    least + (least / 20).max(4)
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
    let mut candidates = factor_all(inputs, &definitions, exprs, choices().collect())?;
    // The gradient split of forms is tried on the few Horner choices that came out best and
    // met a form, each after them, so it is kept only where it saves an operation.
    let mut ranked: Vec<&Candidate> = candidates.iter().filter(|c| c.factored.forms > 0).collect();
    ranked.sort_by_key(|c| c.ops);
    let split: Vec<Choice> = ranked
        .iter()
        .take(SPLIT_TRIES)
        .flat_map(|c| {
            [Forms::Quadratic, Forms::QuadraticAndBilinear]
                .map(|forms| Choice { forms, ..c.choice })
        })
        .collect();
    candidates.extend(factor_all(inputs, &definitions, exprs, split)?);
    let least = candidates.iter().map(|c| c.ops).min().unwrap_or(0);
    let close = close_to(least);
    let mut best: Option<(Dag, Choice)> = None;
    for c in candidates {
        if c.ops > close {
            continue;
        }
        let dag = finish(c.factored.graph, &c.factored.outputs, inputs.len());
        if best
            .as_ref()
            .is_none_or(|(b, _)| dag.op_count().total() < b.op_count().total())
        {
            best = Some((dag, c.choice));
        }
    }
    // There are candidates, so `best` is set; an empty DAG is the harmless fallback.
    Ok(best.unwrap_or_else(|| {
        let fallback = Choice {
            strategy: Strategy::CANDIDATES[0],
            roots: true,
            norm: Norm::Lead,
            forms: Forms::Horner,
        };
        (Dag::compact(Vec::new(), Vec::new(), inputs.len()), fallback)
    }))
}

/// One choice factored, with the operations of its DAG before the finishing passes.
struct Candidate {
    ops: usize,
    factored: Factored,
    choice: Choice,
}

/// Every choice factored, in their order; the choices are independent, so they are shared
/// out among the machine's threads.
fn factor_all(
    inputs: &[(String, InputClass)],
    definitions: &[(String, Expr)],
    exprs: &[Expr],
    all: Vec<Choice>,
) -> Result<Vec<Candidate>, CseError> {
    let one = |choice: Choice| {
        factor::Builder::run(inputs, definitions, exprs, choice).map(|factored| {
            let graph = &factored.graph;
            let ops = Dag::compact(
                graph.nodes.nodes().to_vec(),
                factored.outputs.clone(),
                inputs.len(),
            )
            .op_count()
            .total();
            Candidate {
                ops,
                factored,
                choice,
            }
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
    let factored = factor::Builder::run(inputs, definitions, exprs, choice)?;
    Ok(finish(factored.graph, &factored.outputs, inputs.len()))
}

/// The factored nodes with the constant factors pushed down, as a DAG of what the outputs
/// read, its chains reassociated.
fn finish(mut graph: Graph, outputs: &[usize], inputs: usize) -> Dag {
    let outputs = scale::push_constants(&mut graph, outputs);
    reassociate::reassociate(Dag::compact(graph.nodes.into_nodes(), outputs, inputs))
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

#[cfg(test)]
mod tests {
    use super::*;

    fn constant(n: i64, d: i64) -> Expr {
        Expr::from(Rational::new(n, d).expect("non-zero denominator"))
    }

    /// A beam's `q^T E q` (in the mass matrix) and `theta'^2 E q` (in the forces) over the
    /// element's consistent mass `E`, the shape Lagrange's equations give.
    fn beam_forms() -> (Vec<(String, InputClass)>, Vec<Expr>) {
        let inputs = vec![
            ("l".to_string(), InputClass::Parameter),
            ("x".to_string(), InputClass::Coordinate),
            ("y".to_string(), InputClass::Coordinate),
            ("w".to_string(), InputClass::Velocity),
        ];
        let [l, x, y, w] = ["l", "x", "y", "w"].map(Expr::symbol);
        let l2 = &l * &l;
        let e11 = &constant(13, 35) * &l;
        let e12 = &constant(-11, 210) * &l2;
        let e22 = &constant(1, 105) * &(&l2 * &l);
        let eq1 = &(&e11 * &x) + &(&e12 * &y);
        let eq2 = &(&e12 * &x) + &(&e22 * &y);
        let quadratic = &(&x * &eq1) + &(&y * &eq2);
        let w2 = &w * &w;
        let exprs = vec![&quadratic + &(&l2 * &l), &w2 * &eq1, &w2 * &eq2];
        (inputs, exprs)
    }

    #[test]
    fn a_quadratic_form_reuses_the_linear_forms_of_its_gradient() {
        let (inputs, exprs) = beam_forms();
        let dag = optimise(&inputs, &exprs).expect("dag builds");
        let horner = choices()
            .map(|c| {
                build_with(&inputs, &[], &exprs, c)
                    .expect("dag builds")
                    .op_count()
                    .total()
            })
            .min()
            .expect("there are choices");
        assert!(
            dag.op_count().total() < horner,
            "{} operations with the gradient split, {horner} by Horner alone",
            dag.op_count().total()
        );
        let mut scratch = vec![0.0; dag.scratch_len()];
        let mut out = vec![0.0; exprs.len()];
        for x in [[1.3, 0.2, -0.7, 2.1], [0.9, -1.5, 0.4, -0.3]] {
            dag.eval(&x, &mut scratch, &mut out).expect("lengths match");
            let names = ["l", "x", "y", "w"];
            let env = |n: &str| names.iter().position(|m| *m == n).map(|i| x[i]);
            for (e, got) in exprs.iter().zip(&out) {
                let want = e.eval(&env).expect("every symbol bound");
                assert!(
                    (got - want).abs() <= 1e-14 * want.abs().max(1.0),
                    "{got} vs {want}"
                );
            }
        }
    }
}
