//! The energies analysed again with the values at a particle kept as symbols
//! ([`PointValues`]): `at(p, x, u)` becomes the field's value, slope and rates at `u` over the
//! shape functions at `u`, so that equations derived from these energies read them once.

use crate::algebra::point::PointValues;
use crate::algebra::poly::Expr;
use crate::lang::parse::ModelFile;

use super::{Context, Limits, Model};

/// A model's kinetic and potential energy over its symbols and the values at its particle.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PointEnergy {
    /// Kinetic energy; expanding the values gives the model's.
    pub(crate) kinetic: Expr,
    /// Potential energy; expanding the values gives the model's.
    pub(crate) potential: Expr,
    /// The values at the particle the energies read.
    pub(crate) values: PointValues,
}

impl PointEnergy {
    /// The energies of a model without a mesh and without truncation, read through the values
    /// at its particle; `None` when it has no particle (or several), or when the second
    /// analysis does not give back the same energies.
    pub(super) fn of(file: &ModelFile, model: &Model, limits: Limits) -> Option<PointEnergy> {
        if model.regions.is_some() || model.truncation.is_some() {
            return None;
        }
        let mut cx = Context {
            point: Some(PointValues::default()),
            ..Context::default()
        };
        cx.budget.limits = limits;
        let local = cx.build(file);
        let values = cx.point.take()?;
        if !cx.errors.is_empty() || values.is_unused() {
            return None;
        }
        let same = |structured: &Expr, expanded: &Expr| {
            values.expand(structured).is_ok_and(|e| e == *expanded)
        };
        if !same(&local.kinetic, &model.kinetic) || !same(&local.potential, &model.potential) {
            return None;
        }
        Some(PointEnergy {
            kinetic: local.kinetic,
            potential: local.potential,
            values,
        })
    }
}
