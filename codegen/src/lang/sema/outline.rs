//! The declarations of a model that does not check: what stub items are made of, so that code
//! using a broken model's kernels still type-checks and the model's error is the only one.

use std::collections::BTreeSet;

use crate::algebra::poly::Expr;
use crate::lang::parse::{Declaration, Item, ModelFile};

use super::{Context, ElementModel, Model, ParticleTerms, Regions};

impl Model {
    /// The declarations of a model's text as far as they can be read, with every energy,
    /// force and output zero; `None` when the text is not even a sequence of tokens.
    ///
    /// Items with syntax errors are left out and the rest kept; a second declaration of a
    /// name is dropped. The errors are not reported here: [`Model::from_source`] reports them.
    pub(crate) fn outline_of_source(text: &str) -> Option<Model> {
        let (file, _) = ModelFile::parse_recovering(text);
        file.map(|file| Model::outline(&file))
    }

    /// [`Model::outline_of_source`] of a parsed file.
    pub(crate) fn outline(file: &ModelFile) -> Model {
        let mut cx = Context::default();
        let checked = cx.build(file);
        let coordinates = first_of_each(&checked.coordinates);
        // Indices into the checked coordinates, which may hold a name twice, moved to the
        // coordinates kept.
        let index = |i: usize| {
            let name = &checked.coordinates.get(i)?.name.name;
            coordinates.iter().position(|c| c.name.name == *name)
        };
        let mut inputs = Vec::new();
        let mut seen = BTreeSet::new();
        for (d, on) in &checked.inputs {
            if let Some(on) = index(*on) {
                if seen.insert(d.name.name.clone()) {
                    inputs.push((d.clone(), on));
                }
            }
        }
        // Outputs whose expressions fail are still declared, so their constants exist.
        let declared: Vec<Declaration> = file
            .items
            .iter()
            .filter_map(|item| match item {
                Item::Output(d, _) => Some(d.clone()),
                _ => None,
            })
            .collect();
        let outputs = first_of_each(&declared)
            .into_iter()
            .map(|d| (d, Expr::zero()))
            .collect();
        // The mesh, when an energy term was found to depend on the element holding a
        // coordinate, so that the element functions exist too.
        let regions = checked.regions.as_ref().and_then(|r| {
            let zero = vec![Expr::zero(); r.kinetic.len()];
            Some(Regions {
                coordinate: index(r.coordinate)?,
                breaks: r.breaks.clone(),
                kinetic: zero.clone(),
                potential: zero,
            })
        });
        // The generic element, when the file's mesh has one, so that the element kernels and the
        // assembly exist too; every energy zero.
        let element = ElementModel::of(file, &checked).map(|e| ElementModel {
            kinetic: Expr::zero(),
            potential: Expr::zero(),
            particle: e.particle.map(|p| ParticleTerms {
                kinetic: Expr::zero(),
                potential: Expr::zero(),
                ..p
            }),
            rest_kinetic: Expr::zero(),
            rest_potential: Expr::zero(),
            ..e
        });
        Model {
            parameters: first_of_each(&checked.parameters),
            forces: vec![Expr::zero(); coordinates.len()],
            coordinates,
            inputs,
            kinetic: Expr::zero(),
            potential: Expr::zero(),
            outputs,
            shapes: checked.shapes.iter().map(|s| s.zeroed()).collect(),
            truncation: None,
            regions,
            element,
            ..checked
        }
    }
}

/// The declarations with the first of each name only.
fn first_of_each(declarations: &[Declaration]) -> Vec<Declaration> {
    let mut seen = BTreeSet::new();
    declarations
        .iter()
        .filter(|d| seen.insert(d.name.name.clone()))
        .cloned()
        .collect()
}
