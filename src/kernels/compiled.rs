//! [`Compiled`]: any generated kernel as a [`Model`] at its static dimension.

use flexlink_kernel_api::Kernel;
use nalgebra::SMatrix;

use super::{check_parameters, Names};
use crate::linalg::ArrowShape;
use crate::model::{
    Const, EvalError, Evaluation, Jacobians, Model, ModelError, ShapeInfo, StateError, Units,
    Vector,
};

/// Any generated kernel as a runtime [`Model`] at its static dimension `N`: the one adapter
/// for the kernels of this workspace, those a user's crate expands with `model!`, and those
/// `flexlink generate` writes.
///
/// A generated module `arm` (from `model!` or `flexlink generate`) exports the unit struct
/// `arm::Kernel`; the runtime model is then one line,
/// `let model = flexlink::Compiled::from_kernel(arm::Kernel, params);`, or with the types
/// spelled out, `flexlink::Compiled::<arm::Kernel, { arm::N }>::new(params)`.
///
/// ```
/// use flexlink::model::Model;
/// let model = flexlink::kernels::BeamParticle::new(Default::default());
/// assert_eq!(model.coordinates(), ["q1", "q2", "u", "theta"]);
/// ```
///
/// A time step runs the kernel's fused `accelerations` (M, r and the solve in one function)
/// where the module has one, straight on the integrator's vectors; otherwise (mesh models)
/// `mass_and_rhs` alone, the constant stiffness `K` being evaluated once per parameter set.
#[derive(Clone, Debug)]
pub struct Compiled<K: Kernel<N>, const N: usize> {
    params: K::Params,
    /// What the fused kernel reads of the parameters alone, made with every parameter set.
    prepared: K::Prepared,
    stiffness: SMatrix<f64, N, N>,
    names: Names,
}

impl<K: Kernel<N>, const N: usize> Compiled<K, N> {
    /// The model with the given parameters.
    pub fn new(params: K::Params) -> Self {
        let mut model = Compiled {
            prepared: K::prepare(&params),
            params,
            stiffness: SMatrix::zeros(),
            names: Names::of_kernel::<K, N>(),
        };
        model.cache_parameter_values();
        model
    }

    /// The model of the kernel `kernel` (the unit struct a generated module exports) with the
    /// given parameters; the same as [`Compiled::new`], with the kernel named by a value so
    /// that neither it nor `N` needs spelling out.
    pub fn from_kernel(kernel: K, params: K::Params) -> Self {
        let _ = kernel;
        Self::new(params)
    }

    /// The current parameters.
    pub fn params(&self) -> &K::Params {
        &self.params
    }

    /// `K` and the prepared values at the current parameters (they depend on neither state
    /// nor inputs).
    fn cache_parameter_values(&mut self) {
        self.prepared = K::prepare(&self.params);
        let zero = [0.0; N];
        let inputs = vec![0.0; K::INPUTS.len()];
        let mut e = flexlink_kernel_api::Evaluation::<N>::ZERO;
        // The input slice has the kernel's own length, so this cannot fail.
        if K::eval(&self.params, &zero, &zero, &inputs, &mut e).is_ok() {
            self.stiffness = SMatrix::from_fn(|i, j| e.stiffness[i][j]);
        }
    }
}

/// The coordinates of a static vector as the array a kernel takes.
fn array<const N: usize>(v: &Vector<Const<N>>) -> &[f64; N] {
    &v.data.0[0]
}

impl<K: Kernel<N>, const N: usize> Model<Const<N>> for Compiled<K, N> {
    fn name(&self) -> &str {
        K::NAME
    }

    fn coordinates(&self) -> &[String] {
        &self.names.coordinates
    }

    fn dimension(&self) -> Const<N> {
        Const::<N>
    }

    /// The kernel's [`Kernel::MASS_STRUCTURE`] (a mesh model's arrow pattern), when it fits
    /// the kernel's `N` coordinates; `None` for a model without a mesh.
    fn mass_structure(&self) -> Option<ArrowShape> {
        ArrowShape::from_kernel(&K::MASS_STRUCTURE?, N)
    }

    fn parameters(&self) -> &[String] {
        &self.names.parameters
    }

    fn inputs(&self) -> &[String] {
        &self.names.inputs
    }

    fn outputs(&self) -> &[String] {
        &self.names.outputs
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        check_parameters(K::NAME, &self.names.parameters, values)?;
        self.params = K::params_from_slice(values).ok_or_else(|| ModelError::ParameterCount {
            model: K::NAME.into(),
            expected: K::PARAMETERS.len(),
            got: values.len(),
        })?;
        self.cache_parameter_values();
        Ok(())
    }

    fn eval(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        inputs: &[f64],
        out: &mut Evaluation<Const<N>>,
    ) -> Result<(), EvalError> {
        let mut e = flexlink_kernel_api::Evaluation::<N>::ZERO;
        K::eval(&self.params, array(q), array(qd), inputs, &mut e)?;
        for i in 0..N {
            for j in 0..N {
                out.mass[(i, j)] = e.mass[i][j];
                out.stiffness[(i, j)] = e.stiffness[i][j];
            }
        }
        out.rhs = Vector::from(e.rhs);
        out.kinetic = e.kinetic;
        out.potential = e.potential;
        Ok(())
    }

    fn eval_dynamics(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        inputs: &[f64],
        out: &mut Evaluation<Const<N>>,
    ) -> Result<(), EvalError> {
        // The kernel writes row-major arrays straight into nalgebra's column-major storage:
        // the transpose, which for the symmetric `M` is `M` itself.
        K::mass_and_rhs(
            &self.params,
            array(q),
            array(qd),
            inputs,
            &mut out.mass.data.0,
            &mut out.rhs.data.0[0],
        )?;
        out.stiffness = self.stiffness;
        Ok(())
    }

    fn accelerations(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        inputs: &[f64],
        out: &mut Vector<Const<N>>,
    ) -> Result<bool, EvalError> {
        // Straight into the caller's storage: the kernel's `qdd` array is the vector's column.
        Ok(K::accelerations_prepared(
            &self.prepared,
            array(q),
            array(qd),
            inputs,
            &mut out.data.0[0],
        )?)
    }

    fn generalized_forces(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        inputs: &[f64],
        out: &mut Vector<Const<N>>,
    ) -> Result<(), EvalError> {
        K::generalized_forces(
            &self.params,
            array(q),
            array(qd),
            inputs,
            &mut out.data.0[0],
        )?;
        Ok(())
    }

    fn dissipated_power(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
    ) -> Result<f64, EvalError> {
        Ok(K::dissipated_power(&self.params, array(q), array(qd)))
    }

    fn element(&self, q: &Vector<Const<N>>) -> Option<usize> {
        K::ELEMENT_COORDINATE?;
        K::element_of(&self.params, array(q))
    }

    fn check_state(&self, q: &Vector<Const<N>>) -> Result<(), StateError> {
        let Some(c) = K::ELEMENT_COORDINATE else {
            return Ok(());
        };
        if K::element_of(&self.params, array(q)).is_some() {
            return Ok(());
        }
        let (lower, upper) = K::mesh_bounds(&self.params);
        Err(StateError::OutsideMesh {
            coordinate: K::COORDINATES.get(c).copied().unwrap_or("?").to_string(),
            value: q.get(c).copied().unwrap_or(f64::NAN),
            lower,
            upper,
        })
    }

    fn eval_outputs(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        K::outputs(&self.params, array(q), array(qd), out)?;
        Ok(())
    }

    fn units(&self) -> Units {
        self.names.units.clone()
    }

    fn shapes(&self) -> &[ShapeInfo] {
        &self.names.shapes
    }

    fn eval_shapes(&self, q: &Vector<Const<N>>, out: &mut [f64]) -> Result<(), EvalError> {
        K::shapes(&self.params, array(q), out)?;
        Ok(())
    }

    fn eval_jacobians(
        &self,
        q: &Vector<Const<N>>,
        qd: &Vector<Const<N>>,
        inputs: &[f64],
        qdd: &Vector<Const<N>>,
        out: &mut Jacobians<Const<N>>,
    ) -> Result<bool, EvalError> {
        let mut j = flexlink_kernel_api::Jacobians::<N>::ZERO;
        let filled = K::jacobians(
            &self.params,
            array(q),
            array(qd),
            inputs,
            array(qdd),
            &mut j,
            &mut out.rhs_input,
        )?;
        if filled {
            out.copy_from_kernel(&j);
        }
        Ok(filled)
    }
}
