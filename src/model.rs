//! The interface every dynamics model implements: generated kernels and the interpreter of
//! derived expressions alike, so the integrators and tools never care which one runs.
//!
//! The equations of motion are `M(q) q'' + K q = r(q, q', inputs)`, where `r` already contains
//! the generalized forces of the inputs.

use nalgebra::{SMatrix, SVector};

/// Everything one evaluation of a model produces, filled in place so that no call allocates.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation<const N: usize> {
    /// Mass matrix `M(q)`, symmetric and positive definite for a well-posed model.
    pub mass: SMatrix<f64, N, N>,
    /// Constant elastic stiffness `K`.
    pub stiffness: SMatrix<f64, N, N>,
    /// Right-hand side `r(q, q', inputs)`, including the generalized input forces.
    pub rhs: SVector<f64, N>,
    /// Kinetic energy `T(q, q')`.
    pub kinetic: f64,
    /// Potential energy `V(q)` (elastic plus gravity).
    pub potential: f64,
}

impl<const N: usize> Evaluation<N> {
    /// All zeros, as a buffer to evaluate into.
    pub fn zeros() -> Self {
        Evaluation {
            mass: SMatrix::zeros(),
            stiffness: SMatrix::zeros(),
            rhs: SVector::zeros(),
            kinetic: 0.0,
            potential: 0.0,
        }
    }

    /// Total mechanical energy `T + V`.
    pub fn energy(&self) -> f64 {
        self.kinetic + self.potential
    }
}

impl<const N: usize> Default for Evaluation<N> {
    fn default() -> Self {
        Self::zeros()
    }
}

/// Errors a model reports while being configured.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The caller passed a parameter slice of the wrong length; usually a missing parameter.
    #[error("model `{model}` takes {expected} parameter(s), got {got}")]
    ParameterCount {
        /// The model's name.
        model: String,
        /// How many it declares.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A parameter value the model cannot use (NaN, or outside its physical range).
    #[error("parameter `{name}` = {value} is invalid: {rule}")]
    InvalidParameter {
        /// The parameter.
        name: String,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        rule: String,
    },
}

/// A model of a mechanical system with `N` generalized coordinates.
///
/// Implementations must not allocate in [`Model::eval`], [`Model::eval_dynamics`],
/// [`Model::generalized_forces`], [`Model::dissipated_power`] or [`Model::eval_outputs`]: the integrators call them inside
/// every step.
pub trait Model<const N: usize> {
    /// The model's name, for summaries and error messages.
    fn name(&self) -> &str;

    /// The `N` coordinate names in state order, e.g. `q1 q2 u theta`.
    fn coordinates(&self) -> &[String];

    /// Parameter names, in the order [`Model::set_parameters`] expects them.
    fn parameters(&self) -> &[String];

    /// Input names, in the order [`Model::eval`] expects the input slice, e.g. `tau f`.
    fn inputs(&self) -> &[String];

    /// Names of extra outputs such as `tip_deflection`; none by default.
    fn outputs(&self) -> &[String] {
        &[]
    }

    /// Sets all parameter values, in [`Model::parameters`] order.
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError>;

    /// Evaluates `M`, `K`, `r` and the energies at one state and input.
    fn eval(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut Evaluation<N>,
    );

    /// `M`, `K` and `r` alone, what a time step needs; the energies in `out` may be left
    /// stale. Integrators call this in every stage, so a model whose kernel can skip the
    /// energies (or reuse a `K` cached by [`Model::set_parameters`]) should override it; the
    /// default is the full [`Model::eval`].
    fn eval_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut Evaluation<N>,
    ) {
        self.eval(q, qd, inputs, out)
    }

    /// The generalized forces `Q` of the inputs alone (the part of `r` they contribute), so that
    /// the input power is `Q . q'` and the energy balance `E(t) - E(0) - int Q . q' dt` can be
    /// checked.
    fn generalized_forces(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut SVector<f64, N>,
    );

    /// The power `P = q' . dD/dq'` the model's dissipation function `D` takes out at a state
    /// (zero for a model without dissipation, the default), so that the energy balance reads
    /// `E(t) - E(0) = int Q . q' dt - int P dt`.
    fn dissipated_power(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        let _ = (q, qd);
        0.0
    }

    /// Why a state lies outside the model's domain, e.g. "coordinate `u` = 1.2 lies outside
    /// the mesh [0, 1]" for a particle past the last element of a multi-element beam; `None`
    /// when the state is valid (the default). Evaluation itself extrapolates there, so that trial
    /// stages of a step may overshoot; the simulation checks this on accepted steps and stops.
    /// Called rarely, so it may allocate.
    fn state_error(&self, q: &SVector<f64, N>) -> Option<String> {
        let _ = q;
        None
    }

    /// Evaluates the named outputs into `out` (length [`Model::outputs`]`.len()`).
    fn eval_outputs(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]) {
        let _ = (q, qd, out);
    }
}
