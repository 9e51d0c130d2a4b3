//! The names, units and shapes a model reports, owned once so that the [`crate::model::Model`]
//! accessors can lend them: read from a generated kernel's constants or from derived
//! equations.

use flexlink_codegen::{language::Declaration, EquationsOfMotion};
use flexlink_kernel_api::Kernel;

use crate::model::{ShapeInfo, Units};

/// Owned copies of a list of names.
pub(super) fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// What a model reports besides its numbers.
#[derive(Clone, Debug)]
pub(super) struct Names {
    pub(super) coordinates: Vec<String>,
    pub(super) parameters: Vec<String>,
    pub(super) inputs: Vec<String>,
    pub(super) outputs: Vec<String>,
    pub(super) units: Units,
    pub(super) shapes: Vec<ShapeInfo>,
}

impl Names {
    /// The names of a generated kernel, from its constants.
    pub(super) fn of_kernel<K: Kernel<N>, const N: usize>() -> Names {
        Names {
            coordinates: names(&K::COORDINATES),
            parameters: names(K::PARAMETERS),
            inputs: names(K::INPUTS),
            outputs: names(K::OUTPUTS),
            units: Units {
                coordinates: names(&K::COORDINATE_UNITS),
                inputs: names(K::INPUT_UNITS),
                outputs: names(K::OUTPUT_UNITS),
            },
            shapes: K::SHAPES
                .iter()
                .map(|s| ShapeInfo {
                    name: s.name.to_string(),
                    curve: s.curve,
                    points: s.points,
                    dimension: s.dimension,
                    unit: s.unit.to_string(),
                })
                .collect(),
        }
    }

    /// The names of derived equations, with the units their file declares.
    pub(super) fn of_equations(eom: &EquationsOfMotion) -> Names {
        let unit = |d: &Declaration| d.unit.clone().unwrap_or_default();
        Names {
            coordinates: names(&eom.coordinate_names()),
            parameters: names(&eom.parameter_names()),
            inputs: names(&eom.input_names()),
            outputs: eom
                .outputs
                .iter()
                .map(|(d, _)| d.name.name.clone())
                .collect(),
            units: Units {
                coordinates: eom.coordinates.iter().map(unit).collect(),
                inputs: eom.inputs.iter().map(|(d, _)| unit(d)).collect(),
                outputs: eom.outputs.iter().map(|(d, _)| unit(d)).collect(),
            },
            shapes: eom
                .shapes
                .iter()
                .map(|s| ShapeInfo {
                    name: s.declaration.name.name.clone(),
                    curve: s.over.is_some(),
                    points: s.points.len(),
                    dimension: s.dimension,
                    unit: s.declaration.unit.clone().unwrap_or_default(),
                })
                .collect(),
        }
    }
}
