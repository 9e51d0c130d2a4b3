//! The energies analysed again with the values at a particle kept as symbols
//! ([`PointValues`]): `at(p, x, u)` becomes the field's value, slope and rates at `u` over the
//! shape functions at `u`, so that equations derived from these energies read them once. The
//! analysis waits until a kernel reads them, and reads only the energies.

use std::sync::Arc;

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

/// What the particle's analysis needs, kept by a model whose energies may read a point: the
/// analysis runs only when a kernel reads the energies over the values
/// ([`PointSource::energy`]), since printing or evaluating the equations never does.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PointSource {
    file: Arc<ModelFile>,
    limits: Limits,
}

impl PointSource {
    /// The source of the particle's analysis of a model without a mesh and without
    /// truncation whose energies may read an expression at a coordinate; `None` otherwise.
    pub(super) fn of(file: &ModelFile, model: &Model, limits: Limits) -> Option<PointSource> {
        if model.regions.is_some() || model.truncation.is_some() || !reads_a_point(file, model) {
            return None;
        }
        Some(PointSource {
            file: Arc::new(file.clone()),
            limits,
        })
    }

    /// The energies read through the values at the particle, analysed now; `None` when there
    /// is no particle (or several), or when they do not expand to `kinetic` and `potential`,
    /// the model's.
    pub(crate) fn energy(&self, kinetic: &Expr, potential: &Expr) -> Option<PointEnergy> {
        let mut cx = Context {
            point: Some(PointValues::default()),
            energies_only: true,
            ..Context::default()
        };
        cx.budget.limits = self.limits;
        let local = cx.build(&self.file);
        let values = cx.point.take()?;
        if !cx.errors.is_empty() || values.is_unused() {
            return None;
        }
        let same = |structured: &Expr, expanded: &Expr| {
            values.expand(structured).is_ok_and(|e| e == *expanded)
        };
        if !same(&local.kinetic, kinetic) || !same(&local.potential, potential) {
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
