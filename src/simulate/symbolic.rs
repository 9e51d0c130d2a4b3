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
//! the state through [`Model::state_error`].

use flexlink_codegen::{AlgebraError, EquationsOfMotion, Expr};
use nalgebra::SVector;

use crate::model::{Evaluation, Model, ModelError};

use super::{AnyModel, LoadedModel, SUPPORTED_DIMENSIONS};

/// A derived model evaluated term by term.
pub struct DerivedModel<const N: usize> {
    eom: EquationsOfMotion,
    coordinates: Vec<String>,
    velocities: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    values: Vec<f64>,
}

impl<const N: usize> DerivedModel<N> {
    /// Wraps derived equations with `N` coordinates; `None` when the count differs.
    pub fn new(eom: EquationsOfMotion) -> Option<Self> {
        let coordinates: Vec<String> = eom
            .coordinate_names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        if coordinates.len() != N {
            return None;
        }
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
        Some(DerivedModel {
            eom,
            coordinates,
            velocities,
            parameters,
            inputs,
            outputs,
            values,
        })
    }

    fn lookup<'a>(
        &'a self,
        q: &'a SVector<f64, N>,
        qd: &'a SVector<f64, N>,
        inputs: &'a [f64],
    ) -> impl Fn(&str) -> Option<f64> + 'a {
        move |name: &str| {
            let find = |list: &[String]| list.iter().position(|n| n == name);
            if let Some(i) = find(&self.coordinates) {
                return Some(q[i]);
            }
            if let Some(i) = find(&self.velocities) {
                return Some(qd[i]);
            }
            if let Some(i) = find(&self.parameters) {
                return Some(self.values[i]);
            }
            find(&self.inputs).and_then(|i| inputs.get(i).copied())
        }
    }

    fn value(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> f64 {
        e.eval(env).unwrap_or(f64::NAN)
    }

    /// The mesh element whose terms apply (none without a mesh) and, outside the mesh, why the
    /// state is invalid; the end element nearest the coordinate is used there.
    fn element(&self, env: &dyn Fn(&str) -> Option<f64>) -> (Option<usize>, Option<String>) {
        let Some(regions) = &self.eom.regions else {
            return (None, None);
        };
        let last = regions.pieces.len().saturating_sub(1);
        match self.eom.element(regions, env) {
            Ok(e) => (Some(e.min(last)), None),
            Err(err @ AlgebraError::OutsideMesh { value, lower, .. }) => {
                let e = if value < lower { 0 } else { last };
                (Some(e), Some(err.to_string()))
            }
            Err(err) => (Some(0), Some(err.to_string())),
        }
    }
}

impl<const N: usize> Model<N> for DerivedModel<N> {
    fn name(&self) -> &str {
        &self.eom.name
    }

    fn coordinates(&self) -> &[String] {
        &self.coordinates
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
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut Evaluation<N>,
    ) {
        let env = self.lookup(q, qd, inputs);
        for i in 0..N {
            for j in 0..N {
                out.mass[(i, j)] = Self::value(&self.eom.mass[i][j], &env);
                out.stiffness[(i, j)] = Self::value(&self.eom.stiffness[i][j], &env);
            }
            out.rhs[i] = Self::value(&self.eom.rhs[i], &env);
        }
        out.kinetic = Self::value(&self.eom.kinetic, &env);
        out.potential = Self::value(&self.eom.potential, &env);
        let (Some(e), Some(regions)) = (self.element(&env).0, &self.eom.regions) else {
            return;
        };
        let Some(piece) = regions.pieces.get(e) else {
            return;
        };
        for i in 0..N {
            for j in 0..N {
                out.mass[(i, j)] += Self::value(&piece.mass[i][j], &env);
                out.stiffness[(i, j)] += Self::value(&piece.stiffness[i][j], &env);
            }
            out.rhs[i] += Self::value(&piece.rhs[i], &env);
        }
        out.kinetic += Self::value(&piece.kinetic, &env);
        out.potential += Self::value(&piece.potential, &env);
    }

    fn state_error(&self, q: &SVector<f64, N>) -> Option<String> {
        self.eom.regions.as_ref()?;
        let zeros = SVector::<f64, N>::zeros();
        let inputs = vec![0.0; self.inputs.len()];
        let env = self.lookup(q, &zeros, &inputs);
        self.element(&env).1
    }

    fn generalized_forces(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut SVector<f64, N>,
    ) {
        let env = self.lookup(q, qd, inputs);
        for i in 0..N {
            out[i] = self.eom.forces.get(i).map_or(0.0, |f| Self::value(f, &env));
        }
    }

    fn dissipated_power(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        let inputs = vec![0.0; self.inputs.len()];
        let env = self.lookup(q, qd, &inputs);
        Self::value(&self.eom.dissipated_power, &env)
    }

    fn eval_outputs(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]) {
        let zeros = vec![0.0; self.inputs.len()];
        let env = self.lookup(q, qd, &zeros);
        for (o, (_, e)) in out.iter_mut().zip(&self.eom.outputs) {
            *o = Self::value(e, &env);
        }
    }
}

macro_rules! boxed {
    ($eom:expr, $($variant:ident = $n:literal),*) => {
        match $eom.coordinate_names().len() {
            $($n => DerivedModel::<$n>::new($eom).map(|m| AnyModel::$variant(Box::new(m))),)*
            _ => None,
        }
    };
}

/// Wraps derived equations for the reference evaluation at their dimension.
fn derived_model(eom: EquationsOfMotion) -> Result<AnyModel, String> {
    let n = eom.coordinate_names().len();
    with_dimensions!(boxed, eom).ok_or_else(|| {
        format!("the model has {n} coordinates; simulate supports {SUPPORTED_DIMENSIONS}")
    })
}

/// Derives a model file and wraps it for the reference evaluation.
pub fn load_derived(path: &std::path::Path, text: &str) -> Result<LoadedModel, String> {
    let eom = EquationsOfMotion::from_source(text)
        .map_err(|d| d.render(&path.display().to_string(), text))?;
    Ok(LoadedModel {
        evaluator: "derived at start-up, reference term-by-term evaluation".into(),
        model: derived_model(eom)?,
    })
}
