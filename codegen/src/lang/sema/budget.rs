//! Bounded work: every value the analysis computes stays under the term limit of one
//! polynomial, the analysis as a whole under [`MAX_WORK`] term products, and the derivation
//! that follows under [`MAX_DERIVATION_WORK`], each refused with an error at the expression
//! that crossed it. No model file can make the generator run unbounded.

use crate::algebra::limits::{work_done, MAX_PRODUCTS, MAX_TERMS};
use crate::algebra::poly::Expr;
use crate::lang::ast::Span;

use super::value::Value;
use super::{Context, Model};

/// Most term products the analysis of one model may form. The 256-element mesh of
/// `model/beam_particle_8.flex` needs about 1.9 million, the other models in `model/` under
/// 0.1 million.
pub const MAX_WORK: u64 = 10_000_000;

/// Most term operations the Euler-Lagrange derivation of one model may need, estimated from
/// the energies before it starts (terms times the coordinates each is differentiated by, plus
/// the entries of every mass matrix). The 256-element mesh of `model/beam_particle_8.flex`
/// needs about 0.26 billion (a minute), the other models in `model/` under 0.3 million.
pub const MAX_DERIVATION_WORK: u64 = 2_000_000_000;

impl Value {
    /// The largest number of terms of any expression the value holds.
    pub(super) fn largest(&self) -> usize {
        match self {
            Value::Scalar(e) => e.len(),
            Value::Vector(v) => v.iter().map(Expr::len).max().unwrap_or(0),
            Value::Matrix(m) => m.iter().flatten().map(Expr::len).max().unwrap_or(0),
            Value::Piecewise(p) => p
                .pieces
                .iter()
                .map(Value::largest)
                .max()
                .unwrap_or(0)
                .max(p.base.largest()),
        }
    }
}

/// The work limits of one analysis; [`Limits::default`] holds [`MAX_WORK`] and
/// [`MAX_DERIVATION_WORK`]. Smaller limits make fuzzing and tests of the limits fast.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Most term products the analysis may form.
    pub work: u64,
    /// Most term operations the estimated derivation may need.
    pub derivation_work: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            work: MAX_WORK,
            derivation_work: MAX_DERIVATION_WORK,
        }
    }
}

/// Where the analysis of one model stands against its work limit; it starts counting when
/// it is made.
pub(super) struct Budget {
    pub(super) limits: Limits,
    /// [`work_done`] when the analysis started.
    start: u64,
    /// Set once the limit is crossed; later expressions are not evaluated (one error).
    spent: bool,
}

impl Default for Budget {
    fn default() -> Budget {
        Budget {
            limits: Limits::default(),
            start: work_done(),
            spent: false,
        }
    }
}

impl Context {
    /// True once the work limit was crossed and reported.
    pub(super) fn out_of_work(&self) -> bool {
        self.budget.spent
    }

    /// The value when it is within the term limit and the analysis within its work limit;
    /// otherwise `None` with the error at `span`.
    pub(super) fn within_limits(&mut self, value: Value, span: Span) -> Option<Value> {
        let terms = value.largest();
        if terms > MAX_TERMS {
            self.error(span, format!("expression too large: this expression has {terms} terms, above the limit of {MAX_TERMS} terms of one polynomial"));
            return None;
        }
        let work = work_done().saturating_sub(self.budget.start);
        let limit = self.budget.limits.work;
        if work > limit {
            self.budget.spent = true;
            self.error(span, format!("the model needs more than {limit} term products to analyse; this expression crossed the limit"));
            return None;
        }
        Some(value)
    }

    /// `dt(e)` differentiates every term by every coordinate: refused before it starts when
    /// that is more than one polynomial's worth of work.
    pub(super) fn check_time_derivative(&mut self, value: &Value, span: Span) -> bool {
        let work = value.largest().saturating_mul(2 * self.coordinates.len());
        if work > MAX_PRODUCTS {
            self.error(span, format!("expression too large: `dt` of a {}-term expression in {} coordinates is {work} term operations, above the limit of {}", value.largest(), self.coordinates.len(), MAX_PRODUCTS));
            return false;
        }
        true
    }

    /// Refuses a model whose derivation would exceed [`MAX_DERIVATION_WORK`], at the first
    /// energy item.
    pub(super) fn check_derivation_work(&mut self, model: &Model, span: Span) {
        let n = model.coordinates.len() as u64;
        let mut energies = vec![&model.kinetic, &model.potential, &model.dissipation];
        if let Some(r) = &model.regions {
            energies.extend(r.kinetic.iter().chain(&r.potential));
        }
        let terms: u64 = energies.iter().map(|e| state_terms(e, model)).sum();
        // Every piece of the derivation is an n-by-n matrix, whatever its terms.
        let pieces = 1 + model.regions.as_ref().map_or(0, |r| r.kinetic.len() as u64);
        let entries = n.saturating_mul(n).saturating_mul(pieces);
        let work = terms.saturating_mul(n).saturating_add(entries);
        let limit = self.budget.limits.derivation_work;
        if work > limit {
            self.error(span, format!("the energies are too large to derive: about {work} term operations over {n} coordinates, above the limit of {limit}"));
        }
    }
}

/// Each term counted once plus once per coordinate or velocity factor (each is a derivative
/// the derivation takes and differentiates again).
fn state_terms(e: &Expr, model: &Model) -> u64 {
    let names: std::collections::BTreeSet<&str> = model
        .coordinates
        .iter()
        .map(|c| c.name.name.as_str())
        .collect();
    let state = |name: &str| names.contains(name.strip_suffix("_dot").unwrap_or(name));
    e.terms()
        .map(|(m, _)| 1 + m.factors().iter().filter(|(a, _)| state(a.name())).count() as u64)
        .sum()
}
