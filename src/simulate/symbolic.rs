//! The reference evaluation of a model derived at start-up: every entry of `M`, `K`, `r`, the
//! energies, forces and outputs evaluated term by term from the exact derivation.
//!
//! It is the slow path (it looks names up and converts exact coefficients on every call, so it
//! allocates): `simulate` runs generated kernels or the interpreter instead. It stays as the
//! plainest route from the derivation to numbers, the one the faster evaluations are checked
//! against and timed against (`tests/simulate_loader.rs`, `benches/throughput.rs`).
//!
//! On a mesh (a particle on a multi-element beam) it adds the terms of the element that holds
//! the selecting coordinate, chosen as `EquationsOfMotion::evaluate` chooses it; outside the
//! mesh it extrapolates with the end element (trial stages of a step may overshoot) and reports
//! the state through [`Model::check_state`].

use flexlink_codegen::{AlgebraError, EquationsOfMotion, Expr};

use crate::kernels::{dimension_for, InterpretError};
use crate::model::{
    Allocator, DefaultAllocator, Dim, Dyn, EvalError, Evaluation, Model, ModelError, StateError,
    Vector,
};

use super::{AnyModel, LoadError, LoadedModel};

/// A derived model evaluated term by term, at any dimension (`Dyn` for a model read at
/// start-up).
pub struct DerivedModel<D: Dim = Dyn> {
    eom: EquationsOfMotion,
    dim: D,
    coordinates: Vec<String>,
    velocities: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    values: Vec<f64>,
}

impl<D: Dim> DerivedModel<D> {
    /// Wraps derived equations; fails when `D` is a static size other than the model's
    /// number of coordinates (never for `Dyn`).
    pub fn new(eom: EquationsOfMotion) -> Result<Self, InterpretError> {
        let coordinates: Vec<String> = eom
            .coordinate_names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        let dim =
            dimension_for::<D>(coordinates.len()).ok_or_else(|| InterpretError::Dimension {
                model: eom.name.clone(),
                expected: D::try_to_usize().unwrap_or(coordinates.len()),
                got: coordinates.len(),
            })?;
        let velocities = coordinates.iter().map(|c| format!("{c}_dot")).collect();
        let parameters: Vec<String> = eom
            .parameter_names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        let inputs = eom.input_names().iter().map(|s| s.to_string()).collect();
        let outputs = eom
            .outputs
            .iter()
            .map(|(d, _)| d.name.name.clone())
            .collect();
        let values = vec![0.0; parameters.len()];
        Ok(DerivedModel {
            eom,
            dim,
            coordinates,
            velocities,
            parameters,
            inputs,
            outputs,
            values,
        })
    }

    /// The selecting coordinate of the mesh, by name.
    fn mesh_coordinate(&self) -> String {
        self.eom
            .regions()
            .and_then(|r| self.coordinates.get(r.coordinate))
            .cloned()
            .unwrap_or_else(|| "?".into())
    }

    /// The mesh element whose terms apply (none without a mesh) and, outside the mesh, why the
    /// state is invalid; the end element nearest the coordinate is used there.
    fn element(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> (Option<usize>, Result<(), StateError>) {
        let Some(regions) = self.eom.regions() else {
            return (None, Ok(()));
        };
        let last = regions.pieces.len().saturating_sub(1);
        match self.eom.element(regions, env) {
            Ok(e) => (Some(e.min(last)), Ok(())),
            Err(AlgebraError::OutsideMesh {
                coordinate,
                value,
                lower,
                upper,
            }) => {
                let e = if value < lower { 0 } else { last };
                (
                    Some(e),
                    Err(StateError::OutsideMesh {
                        coordinate,
                        value,
                        lower,
                        upper,
                    }),
                )
            }
            Err(err) => (
                Some(0),
                Err(StateError::Undetermined {
                    coordinate: self.mesh_coordinate(),
                    reason: err.to_string(),
                }),
            ),
        }
    }
}

impl<D: Dim> DerivedModel<D>
where
    DefaultAllocator: Allocator<D>,
{
    fn lookup<'a>(
        &'a self,
        q: &'a Vector<D>,
        qd: Option<&'a Vector<D>>,
        inputs: Option<&'a [f64]>,
    ) -> impl Fn(&str) -> Option<f64> + 'a {
        move |name: &str| {
            let find = |list: &[String]| list.iter().position(|n| n == name);
            if let Some(i) = find(&self.coordinates) {
                return Some(q[i]);
            }
            if let Some(i) = find(&self.velocities) {
                return Some(qd.map_or(0.0, |v| v[i]));
            }
            if let Some(i) = find(&self.parameters) {
                return Some(self.values[i]);
            }
            find(&self.inputs).map(|i| inputs.and_then(|u| u.get(i).copied()).unwrap_or(0.0))
        }
    }

    fn check_inputs(&self, inputs: &[f64]) -> Result<(), EvalError> {
        if inputs.len() == self.inputs.len() {
            Ok(())
        } else {
            Err(EvalError::InputCount {
                expected: self.inputs.len(),
                got: inputs.len(),
            })
        }
    }
}

impl<D: Dim> Model<D> for DerivedModel<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn name(&self) -> &str {
        &self.eom.name
    }

    fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    fn dimension(&self) -> D {
        self.dim
    }

    fn parameters(&self) -> &[String] {
        &self.parameters
    }

    fn inputs(&self) -> &[String] {
        &self.inputs
    }

    fn outputs(&self) -> &[String] {
        &self.outputs
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        if values.len() != self.values.len() {
            return Err(ModelError::ParameterCount {
                model: self.eom.name.clone(),
                expected: self.values.len(),
                got: values.len(),
            });
        }
        self.values.copy_from_slice(values);
        Ok(())
    }

    fn eval(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        let env = self.lookup(q, Some(qd), Some(inputs));
        let value = |e: &Expr| e.eval(&env);
        let n = self.coordinates.len();
        for i in 0..n {
            for j in 0..n {
                out.mass[(i, j)] = value(&self.eom.mass[i][j])?;
                out.stiffness[(i, j)] = value(&self.eom.stiffness[i][j])?;
            }
            out.rhs[i] = value(&self.eom.rhs[i])?;
        }
        out.kinetic = value(&self.eom.kinetic)?;
        out.potential = value(&self.eom.potential)?;
        // Outside the mesh the end element extrapolates; `check_state` reports the state.
        let (Some(e), Some(regions)) = (self.element(&env).0, self.eom.regions()) else {
            return Ok(());
        };
        let Some(piece) = regions.pieces.get(e) else {
            return Ok(());
        };
        for i in 0..n {
            for j in 0..n {
                out.mass[(i, j)] += value(&piece.mass[i][j])?;
                out.stiffness[(i, j)] += value(&piece.stiffness[i][j])?;
            }
            out.rhs[i] += value(&piece.rhs[i])?;
        }
        out.kinetic += value(&piece.kinetic)?;
        out.potential += value(&piece.potential)?;
        Ok(())
    }

    fn element(&self, q: &Vector<D>) -> Option<usize> {
        self.eom.regions()?;
        let env = self.lookup(q, None, None);
        match self.element(&env) {
            (Some(e), Ok(())) => Some(e),
            _ => None,
        }
    }

    fn check_state(&self, q: &Vector<D>) -> Result<(), StateError> {
        if self.eom.regions().is_none() {
            return Ok(());
        }
        let env = self.lookup(q, None, None);
        self.element(&env).1
    }

    fn generalized_forces(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        let env = self.lookup(q, Some(qd), Some(inputs));
        for i in 0..self.coordinates.len() {
            out[i] = match self.eom.forces.get(i) {
                Some(f) => f.eval(&env)?,
                None => 0.0,
            };
        }
        Ok(())
    }

    fn dissipated_power(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<f64, EvalError> {
        let env = self.lookup(q, Some(qd), None);
        Ok(self.eom.dissipated_power.eval(&env)?)
    }

    fn eval_outputs(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        if out.len() != self.outputs.len() {
            return Err(EvalError::OutputCount {
                expected: self.outputs.len(),
                got: out.len(),
            });
        }
        let env = self.lookup(q, Some(qd), None);
        for (o, (_, e)) in out.iter_mut().zip(&self.eom.outputs) {
            *o = e.eval(&env)?;
        }
        Ok(())
    }
}

/// Derives a model file and wraps it for the reference evaluation, at run-time dimension.
pub fn load_derived(path: &std::path::Path, text: &str) -> Result<LoadedModel, LoadError> {
    let eom = EquationsOfMotion::from_source(text).map_err(|d| LoadError::derive(path, text, d))?;
    super::refuse_warnings(path, text, &eom)?;
    let model = DerivedModel::<Dyn>::new(eom)?;
    Ok(LoadedModel {
        evaluator: "derived at start-up, reference term-by-term evaluation".into(),
        model: AnyModel::new(model),
        kind: crate::Evaluator::Interpreter,
        fallback: None,
    })
}
