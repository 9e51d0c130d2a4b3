//! The energies analysed again with the values at a particle kept as symbols
//! ([`PointValues`]): `at(p, x, u)` becomes the field's value, slope and rates at `u` over the
//! shape functions at `u`, so that equations derived from these energies read them once.

use crate::algebra::point::PointValues;
use crate::algebra::poly::Expr;
use crate::lang::ast::{Ast, AstKind};
use crate::lang::parse::{Item, ModelFile};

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
        if model.regions.is_some() || model.truncation.is_some() || !reads_a_point(file, model) {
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

/// Whether the energies may read an expression at a coordinate: an `at(_, _, c)` naming a
/// declared coordinate in a `let`, `kinetic` or `potential` item. Only then is the second
/// analysis worth its time.
fn reads_a_point(file: &ModelFile, model: &Model) -> bool {
    let coordinates: Vec<&str> = model
        .coordinates
        .iter()
        .map(|d| d.name.name.as_str())
        .collect();
    file.items.iter().any(|item| match item {
        Item::Let(_, e) | Item::Kinetic(e) | Item::Potential(e) => at_coordinate(e, &coordinates),
        _ => false,
    })
}

/// Whether `ast` holds `at(_, _, c)` with `c` among `coordinates`.
fn at_coordinate(ast: &Ast, coordinates: &[&str]) -> bool {
    match &ast.kind {
        AstKind::Call(name, args) => {
            let at = name == "at"
                && matches!(args.get(2).map(|a| &a.kind), Some(AstKind::Name(n)) if coordinates.contains(&n.as_str()));
            at || args.iter().any(|a| at_coordinate(a, coordinates))
        }
        AstKind::Neg(a) => at_coordinate(a, coordinates),
        AstKind::Binary(_, a, b) | AstKind::Index(a, b) => {
            at_coordinate(a, coordinates) || at_coordinate(b, coordinates)
        }
        AstKind::Vector(items) => items.iter().any(|a| at_coordinate(a, coordinates)),
        AstKind::Number(_) | AstKind::Name(_) => false,
    }
}
