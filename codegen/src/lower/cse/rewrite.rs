//! Polynomials rewritten in shared variables: inputs, sin/cos of inputs, inverses of inputs
//! with negative powers, and the ratio `u/l` that pairs most often.

use std::collections::BTreeMap;

use crate::algebra::poly::{Atom, Expr};
use crate::lower::dag::{CseError, InputClass};

use super::graph::{Graph, Var};
use super::{Mono, Poly, Strategy};

/// Rewrites an expression as a polynomial in shared variables with non-negative exponents.
pub(super) fn rewrite(
    graph: &mut Graph,
    e: &Expr,
    ratios: &BTreeMap<usize, usize>,
    lookup: &dyn Fn(&str) -> Result<usize, CseError>,
) -> Result<Poly, CseError> {
    let mut poly = Vec::with_capacity(e.len());
    for (mono, coef) in e.terms() {
        let mut powers: BTreeMap<Var, i64> = BTreeMap::new();
        for (atom, exp) in mono.factors() {
            let exp = i64::from(*exp);
            let var = match atom {
                Atom::Symbol(n) => Var::Input(lookup(n)?),
                Atom::Sin(n) | Atom::Cos(n) if exp < 0 => {
                    return Err(CseError::NegativeTrigPower {
                        atom: atom.to_string(),
                    })
                }
                Atom::Sin(n) => Var::Sin(lookup(n)?),
                Atom::Cos(n) => Var::Cos(lookup(n)?),
            };
            *powers.entry(var).or_insert(0) += exp;
        }
        for (&den, &num) in ratios {
            let d = powers.get(&Var::Input(den)).copied().unwrap_or(0);
            let n = powers.get(&Var::Input(num)).copied().unwrap_or(0);
            let k = n.min(-d);
            if k > 0 {
                powers.insert(Var::Input(den), d + k);
                powers.insert(Var::Input(num), n - k);
                powers.insert(Var::Ratio(num, den), k);
            }
        }
        let mut m: Mono = Vec::new();
        for (var, exp) in powers {
            let (var, exp) = match var {
                Var::Input(i) if exp < 0 => {
                    graph.inverse_used[i] = true;
                    (Var::Inv(i), -exp)
                }
                v => (v, exp),
            };
            if exp != 0 {
                m.push((graph.var(var), exp as u32));
            }
        }
        m.sort_unstable();
        poly.push((m, coef.clone()));
    }
    poly.sort();
    Ok(poly)
}

/// For each symbol with negative powers, the symbol it most often divides (`u` for `l` in
/// `u^4 l^-4`), weighted by the power they share; only pairs that occur at least twice.
pub(super) fn choose_ratios(
    exprs: &[Expr],
    lookup: &dyn Fn(&str) -> Result<usize, CseError>,
) -> Result<BTreeMap<usize, usize>, CseError> {
    let mut weight: BTreeMap<(usize, usize), i64> = BTreeMap::new();
    for e in exprs {
        for (mono, _) in e.terms() {
            let mut symbols = Vec::new();
            for (atom, exp) in mono.factors() {
                if let Atom::Symbol(n) = atom {
                    symbols.push((lookup(n)?, i64::from(*exp)));
                }
            }
            for &(den, d) in symbols.iter().filter(|(_, d)| *d < 0) {
                for &(num, n) in symbols.iter().filter(|(_, n)| *n > 0) {
                    *weight.entry((den, num)).or_insert(0) += n.min(-d);
                }
            }
        }
    }
    let mut best: BTreeMap<usize, (i64, usize)> = BTreeMap::new();
    for (&(den, num), &w) in &weight {
        if w >= 2 && best.get(&den).is_none_or(|&(bw, _)| w > bw) {
            best.insert(den, (w, num));
        }
    }
    Ok(best.into_iter().map(|(den, (_, num))| (den, num)).collect())
}

/// Rank of a variable (lower first) under a strategy's class order.
pub(super) fn rank(v: Var, inputs: &[(String, InputClass)], strategy: Strategy) -> u32 {
    // Past the inputs are the definitions: values that depend on the state.
    let class = |i: usize| inputs.get(i).map_or(InputClass::Coordinate, |(_, c)| *c);
    let o = strategy.order;
    match v {
        Var::Input(i) => match class(i) {
            InputClass::Velocity | InputClass::Input | InputClass::Acceleration => o[0],
            InputClass::Coordinate => o[1],
            InputClass::Parameter => o[2],
        },
        Var::Sin(_) | Var::Cos(_) => o[3],
        Var::Inv(_) => o[4],
        Var::Ratio(..) => o[5],
    }
}
