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
/// 0.1 million; a mesh of more than 256 elements may need more in proportion (see
/// `ELEMENTS_PER_LIMIT`).
pub const MAX_WORK: u64 = 10_000_000;

/// Most term operations the Euler-Lagrange derivation of one model may need, estimated from
/// the energies before it starts (terms times the coordinates each is differentiated by, plus
/// the entries of every matrix). A mesh is derived element by element for its kernels: one
/// element's work, whatever the number of elements, plus the terms outside the elements and a
/// copy of the energies (the 4096-element mesh of `model/beam_particle_8.flex` about 0.5
/// million); the term-by-term derivation of its 256-element mesh about 0.26 billion (a
/// minute), the other models in `model/` under 0.3 million.
pub const MAX_DERIVATION_WORK: u64 = 2_000_000_000;

impl Value {
    /// The largest number of factors, summed over its terms, of any expression the value
    /// holds: the terms `dt` may form from it.
    fn largest_factor_count(&self) -> usize {
        let count = |e: &Expr| e.terms().map(|(m, _)| m.factors().len()).sum::<usize>();
        match self {
            Value::Scalar(e) => count(e),
            Value::Vector(v) => v.iter().map(count).max().unwrap_or(0),
            Value::Matrix(m) => m.iter().flatten().map(count).max().unwrap_or(0),
            Value::Piecewise(p) => p
                .pieces
                .iter()
                .map(Value::largest_factor_count)
                .max()
                .unwrap_or(0)
                .max(p.base.largest_factor_count()),
        }
    }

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

/// The number of mesh elements within the plain limits; a model's energies hold every
/// element's terms, so its value and work limits grow in proportion beyond it (16 times at
/// the language's 4096 elements): linear growth with the mesh, never more.
const ELEMENTS_PER_LIMIT: i64 = 256;

impl Context {
    /// How many times the plain limits a model's meshes allow: one per started
    /// [`ELEMENTS_PER_LIMIT`] elements of all its meshes, at least one.
    fn mesh_scale(&self) -> u64 {
        let elements: i64 = self.elements.values().sum();
        (elements + ELEMENTS_PER_LIMIT - 1)
            .div_euclid(ELEMENTS_PER_LIMIT)
            .max(1) as u64
    }

    /// True once the work limit was crossed and reported.
    pub(super) fn out_of_work(&self) -> bool {
        self.budget.spent
    }

    /// The value when it is within the term limit and the analysis within its work limit;
    /// otherwise `None` with the error at `span`.
    pub(super) fn within_limits(&mut self, value: Value, span: Span) -> Option<Value> {
        let terms = value.largest();
        let scale = self.mesh_scale();
        let max_terms = MAX_TERMS.saturating_mul(scale as usize);
        if terms > max_terms {
            self.error(span, format!("expression too large: this expression has {terms} terms, above the limit of {max_terms} terms of one polynomial"));
            return None;
        }
        let work = work_done().saturating_sub(self.budget.start);
        let limit = self.budget.limits.work.saturating_mul(scale);
        if work > limit {
            self.budget.spent = true;
            self.error(span, format!("the model needs more than {limit} term products to analyse; this expression crossed the limit"));
            return None;
        }
        Some(value)
    }

    /// `dt(e)` differentiates every factor of every term (one derivative term per position
    /// or velocity factor) after a table of every coordinate's rates (through the values at a
    /// particle, by every coordinate in turn): refused before it starts when that is more than
    /// one polynomial's worth of work.
    pub(super) fn check_time_derivative(&mut self, value: &Value, span: Span) -> bool {
        let n = self.coordinates.len();
        // Through the values at a particle, every coordinate's derivative is taken in turn.
        let work = match self.point.is_some() {
            true => value.largest().saturating_mul(2 * n),
            false => value.largest_factor_count().saturating_add(2 * n),
        };
        if work > MAX_PRODUCTS {
            self.error(span, format!("expression too large: `dt` of a {}-term expression in {n} coordinates is {work} term operations, above the limit of {}", value.largest(), MAX_PRODUCTS));
            return false;
        }
        true
    }

    /// Refuses a model whose derivation for its kernels (what `simulate` and `generate` do)
    /// would exceed [`MAX_DERIVATION_WORK`], at the first energy item.
    pub(super) fn check_derivation_work(&mut self, model: &Model, span: Span) {
        let (work, n) = kernel_derivation_work(model);
        let limit = self.budget.limits.derivation_work;
        if work > limit {
            self.error(span, derivation_message(work, n, limit, ""));
        }
    }
}

/// The error of a derivation estimated at `work` term operations over `n` coordinates.
fn derivation_message(work: u64, n: u64, limit: u64, how: &str) -> String {
    format!("the energies are too large to derive{how}: about {work} term operations over {n} coordinates, above the limit of {limit}")
}

impl Model {
    /// Refuses the term-by-term derivation of the whole model (`EquationsOfMotion::derive`,
    /// every mesh element's piece over every coordinate) when it would exceed the derivation
    /// limit: the error at the first energy item, naming the element-by-element derivation
    /// that remains possible.
    pub(crate) fn check_whole_derivation(
        &self,
        limits: Limits,
    ) -> Result<(), crate::lang::diagnostic::Diagnostics> {
        let (work, n) = whole_derivation_work(self);
        match self.energy_span {
            Some(span) if work > limits.derivation_work => {
                let how = match self.element.is_some() {
                    true => " term by term (a mesh is derived element by element for simulation and emission)",
                    false => "",
                };
                let message = derivation_message(work, n, limits.derivation_work, how);
                Err(crate::lang::diagnostic::Diagnostics {
                    items: vec![crate::lang::diagnostic::Diagnostic::new(span, message)],
                })
            }
            _ => Ok(()),
        }
    }
}

/// The estimated term operations of the derivation of the whole model, every mesh piece over
/// every coordinate (terms times the coordinates each is differentiated by, plus the entries
/// of every matrix), and the number of coordinates.
fn whole_derivation_work(model: &Model) -> (u64, u64) {
    let n = model.coordinates.len() as u64;
    let state = coordinate_names(model);
    let mut energies = vec![&model.kinetic, &model.potential, &model.dissipation];
    if let Some(r) = &model.regions {
        energies.extend(r.kinetic.iter().chain(&r.potential));
    }
    let terms: u64 = energies.iter().map(|e| state_terms(e, &state)).sum();
    // Every piece of the derivation is an n-by-n matrix, whatever its terms.
    let pieces = 1 + model.regions.as_ref().map_or(0, |r| r.kinetic.len() as u64);
    let entries = n.saturating_mul(n).saturating_mul(pieces);
    (terms.saturating_mul(n).saturating_add(entries), n)
}

/// [`whole_derivation_work`] for the derivation the kernels need: on a mesh whose kernels are
/// all element kernels, one generic element (and the particle on it) over its own
/// coordinates and the terms outside the elements over the coordinates they involve, plus a
/// copy of the whole energies; the whole model otherwise.
fn kernel_derivation_work(model: &Model) -> (u64, u64) {
    let Some(form) = model
        .element
        .as_ref()
        .filter(|f| f.shapes.is_some() || model.shapes.is_empty())
    else {
        return whole_derivation_work(model);
    };
    let n = model.coordinates.len() as u64;
    let local: std::collections::BTreeSet<&str> =
        form.coordinates.iter().map(String::as_str).collect();
    let ne = local.len() as u64;
    let mut pieces = vec![(&form.kinetic, &form.potential)];
    pieces.extend(form.particle.as_ref().map(|p| (&p.kinetic, &p.potential)));
    let element: u64 = pieces
        .iter()
        .map(|(t, v)| {
            let terms = state_terms(t, &local) + state_terms(v, &local);
            terms.saturating_mul(ne).saturating_add(ne * ne)
        })
        .sum();
    let state = coordinate_names(model);
    let rest = [&form.rest_kinetic, &form.rest_potential, &model.dissipation];
    let mut read = crate::algebra::poly::NameSet::default();
    for e in rest.iter().copied().chain(&model.forces) {
        read.extend(e.names());
    }
    let k = model
        .coordinates
        .iter()
        .enumerate()
        .filter(|(i, c)| {
            let name = c.name.name.as_str();
            !model.forces[*i].is_zero()
                || read.contains(name)
                || read.contains(format!("{name}_dot").as_str())
        })
        .count() as u64;
    let rest_terms: u64 = rest.iter().map(|e| state_terms(e, &state)).sum();
    let rest = rest_terms.saturating_mul(k).saturating_add(k * k);
    let copy = state_terms(&model.kinetic, &state) + state_terms(&model.potential, &state);
    (element.saturating_add(rest).saturating_add(copy), n)
}

/// The names of the model's coordinates.
fn coordinate_names(model: &Model) -> std::collections::BTreeSet<&str> {
    model
        .coordinates
        .iter()
        .map(|c| c.name.name.as_str())
        .collect()
}

/// Each term counted once plus once per factor of `state` or of its velocities (each is a
/// derivative the derivation takes and differentiates again).
fn state_terms(e: &Expr, state: &std::collections::BTreeSet<&str>) -> u64 {
    let is_state = |name: &str| state.contains(name.strip_suffix("_dot").unwrap_or(name));
    e.terms()
        .map(|(m, _)| {
            1 + m
                .factors()
                .iter()
                .filter(|(a, _)| is_state(a.name()))
                .count() as u64
        })
        .sum()
}
