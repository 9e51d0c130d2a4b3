//! The interface every dynamics model implements: generated kernels and the interpreter of
//! derived expressions alike, so the integrators and tools never care which one runs.
//!
//! The equations of motion are `M(q) q'' + K q = r(q, q', inputs)`, where `r` already contains
//! the generalized forces of the inputs.
//!
//! Everything is generic over the number of coordinates the nalgebra way: `D: Dim`, with
//! `Const<N>` (stack storage, loops the compiler unrolls) for kernels compiled into the binary
//! and `Dyn` (heap storage, sized once when a model is built) for models derived at start-up.

pub use crate::linalg::{Allocator, Const, DefaultAllocator, Dim, Dyn, Matrix, Vector};

/// Everything one evaluation of a model produces, filled in place so that no call allocates.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Mass matrix `M(q)`, symmetric and positive definite for a well-posed model.
    pub mass: Matrix<D>,
    /// Constant elastic stiffness `K`.
    pub stiffness: Matrix<D>,
    /// Right-hand side `r(q, q', inputs)`, including the generalized input forces.
    pub rhs: Vector<D>,
    /// Kinetic energy `T(q, q')`.
    pub kinetic: f64,
    /// Potential energy `V(q)` (elastic plus gravity).
    pub potential: f64,
}

impl<D: Dim> Evaluation<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// All zeros at dimension `dim` (allocates for `Dyn`), as a buffer to evaluate into.
    pub fn with_dimension(dim: D) -> Self {
        Evaluation {
            mass: Matrix::zeros_generic(dim, dim),
            stiffness: Matrix::zeros_generic(dim, dim),
            rhs: Vector::zeros_generic(dim, Const::<1>),
            kinetic: 0.0,
            potential: 0.0,
        }
    }

    /// Total mechanical energy `T + V`.
    pub fn energy(&self) -> f64 {
        self.kinetic + self.potential
    }
}

impl<const N: usize> Evaluation<Const<N>> {
    /// All zeros, as a buffer to evaluate into.
    pub fn zeros() -> Self {
        Self::with_dimension(Const::<N>)
    }
}

impl<const N: usize> Default for Evaluation<Const<N>> {
    fn default() -> Self {
        Self::zeros()
    }
}

/// The exact derivatives of a model at one state and acceleration, sized once.
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobians<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// `dr_i/dq_j`.
    pub rhs_position: Matrix<D>,
    /// `dr_i/dq'_j`.
    pub rhs_velocity: Matrix<D>,
    /// `sum_k dM_ik/dq_j qdd_k`.
    pub mass_position: Matrix<D>,
    /// `dr_i/du_k`, column-major: entry `k * n + i` for `n` coordinates.
    pub rhs_input: Vec<f64>,
}

impl<D: Dim> Jacobians<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// All zeros for `dim` coordinates and `inputs` inputs, as a buffer to evaluate into
    /// (allocates, once).
    pub fn with_dimension(dim: D, inputs: usize) -> Self {
        Jacobians {
            rhs_position: Matrix::zeros_generic(dim, dim),
            rhs_velocity: Matrix::zeros_generic(dim, dim),
            mass_position: Matrix::zeros_generic(dim, dim),
            rhs_input: vec![0.0; dim.value() * inputs],
        }
    }
}

impl<const N: usize> Jacobians<Const<N>> {
    /// Copies a kernel's row-major blocks into the runtime's matrices.
    pub fn copy_from_kernel(&mut self, j: &flexlink_kernel_api::Jacobians<N>) {
        for i in 0..N {
            for c in 0..N {
                self.rhs_position[(i, c)] = j.rhs_position[i][c];
                self.rhs_velocity[(i, c)] = j.rhs_velocity[i][c];
                self.mass_position[(i, c)] = j.mass_position[i][c];
            }
        }
    }
}

/// The units a model file declares for its coordinates, inputs and outputs (`""` where it
/// gives none), for labels and CSV headers.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Units {
    /// One per coordinate.
    pub coordinates: Vec<String>,
    /// One per input.
    pub inputs: Vec<String>,
    /// One per output.
    pub outputs: Vec<String>,
}

/// One `shape` item of a model: a curve (a beam from its hub end out) or a point (a payload),
/// whose positions [`Model::eval_shapes`] writes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShapeInfo {
    /// Its name in the model file.
    pub name: String,
    /// A curve along a space variable, or a point.
    pub curve: bool,
    /// Its number of positions (one for a point).
    pub points: usize,
    /// The components of each position: 2 in the plane (`x`, `y`), 3 in space (`x`, `y`, `z`).
    pub dimension: usize,
    /// The unit of its positions (`""` where the model gives none).
    pub unit: String,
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

/// Why a model could not be evaluated. A simulation sizes its buffers from the model when it is
/// set up, so these only reach callers that evaluate a model directly with slices of their own.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// The input slice does not hold one value per [`Model::inputs`] entry.
    #[error("the model takes {expected} input(s), got {got}")]
    InputCount {
        /// How many inputs the model declares.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The output slice does not have one entry per [`Model::outputs`] name.
    #[error("the model has {expected} output(s), got room for {got}")]
    OutputCount {
        /// How many outputs the model declares.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The interpreter's program refused its buffers; a bug in the model's construction, since
    /// they are sized from the program itself.
    #[error("the interpreter cannot evaluate the model: {0}")]
    Interpreter(#[from] flexlink_codegen::ir::CseError),
    /// A function compiled at run time refused its slices; a bug in the model's construction,
    /// since they are sized from the programs themselves.
    #[error("a compiled function cannot evaluate the model: {0}")]
    Jit(#[from] flexlink_jit::CallError),
    /// The fused solve of a kernel met a pivot of `M = L D L^T` that is not positive: the
    /// mass matrix is not positive definite at the state (a truncated model driven far outside
    /// its validity, a mass parameter at zero).
    #[error("the mass matrix is not positive definite: pivot {pivot} is {value}")]
    NotPositiveDefinite {
        /// The coordinate index of the first pivot that is not positive.
        pivot: usize,
        /// Its value.
        value: f64,
    },
    /// An expression of the reference evaluation has no value (a symbol without one, a
    /// division by zero).
    #[error("cannot evaluate the model's expressions: {0}")]
    Expression(#[from] flexlink_codegen::AlgebraError),
}

impl From<flexlink_kernel_api::KernelError> for EvalError {
    fn from(e: flexlink_kernel_api::KernelError) -> Self {
        use flexlink_kernel_api::KernelError;
        match e {
            KernelError::InputLength { expected, got } => EvalError::InputCount { expected, got },
            KernelError::OutputLength { expected, got } => EvalError::OutputCount { expected, got },
            KernelError::NotPositiveDefinite(e) => EvalError::NotPositiveDefinite {
                pivot: e.pivot,
                value: e.value,
            },
        }
    }
}

/// Why a state lies outside the model's domain.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// The coordinate that selects a mesh element (a particle's position along a beam of
    /// several elements) lies past the first or last node; usually the particle left the beam.
    #[error("coordinate `{coordinate}` = {value} lies outside the mesh [{lower}, {upper}]")]
    OutsideMesh {
        /// The selecting coordinate.
        coordinate: String,
        /// Its value.
        value: f64,
        /// The first mesh node.
        lower: f64,
        /// The last mesh node.
        upper: f64,
    },
    /// The element holding the state could not be determined (a non-finite coordinate, or a
    /// mesh whose nodes could not be evaluated).
    #[error("the mesh element of coordinate `{coordinate}` cannot be determined: {reason}")]
    Undetermined {
        /// The selecting coordinate.
        coordinate: String,
        /// Why.
        reason: String,
    },
}

/// A model of a mechanical system with `D` generalized coordinates.
///
/// Implementations must not allocate in [`Model::eval`], [`Model::eval_dynamics`],
/// [`Model::accelerations`], [`Model::generalized_forces`], [`Model::dissipated_power`] or [`Model::eval_outputs`]: the integrators call them inside
/// every step.
pub trait Model<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The model's name, for summaries and error messages.
    fn name(&self) -> &str;

    /// The coordinate names in state order, e.g. `q1 q2 u theta`.
    fn coordinates(&self) -> &[String];

    /// The number of coordinates as a dimension; by default the length of
    /// [`Model::coordinates`] (which for `Const<N>` must be `N`).
    fn dimension(&self) -> D {
        D::from_usize(self.coordinates().len())
    }

    /// The sparsity of the mass matrix, when it is an arrow matrix (a mesh model: the field's
    /// banded block and dense rows for the other coordinates); the runtime then factors it in
    /// O(N) ([`crate::linalg`]). `None` by default: a dense factorisation.
    fn mass_structure(&self) -> Option<crate::linalg::ArrowShape> {
        None
    }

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

    /// Evaluates `M`, `K`, `r` and the energies at one state and input (one value per
    /// [`Model::inputs`] entry).
    fn eval(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError>;

    /// `M`, `K` and `r` alone, what a time step needs; the energies in `out` may be left
    /// stale. Integrators call this in every stage, so a model whose kernel can skip the
    /// energies (or reuse a `K` cached by [`Model::set_parameters`]) should override it; the
    /// default is the full [`Model::eval`].
    fn eval_dynamics(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError> {
        self.eval(q, qd, inputs, out)
    }

    /// The accelerations `q'' = M^-1 (r - K q)` straight into `out` from a fused kernel (M, r
    /// and the `L D L^T` solve in one straight-line function), the fast path of every explicit
    /// step; `Ok(false)`, leaving `out` untouched, when the model has none (the default), and
    /// the caller evaluates [`Model::eval_dynamics`] and factors `M` itself. A mass matrix
    /// that is not positive definite is [`EvalError::NotPositiveDefinite`]. Must not allocate.
    fn accelerations(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let _ = (q, qd, inputs, out);
        Ok(false)
    }

    /// On a mesh, the residual `M(q) x - (r - K q)` of an implicit step at the trial
    /// acceleration `x` into `out`, in O(N) without forming M or K; `Ok(false)` (the default)
    /// when the model has no such path and the caller forms M densely.
    fn mesh_residual(
        &self,
        state: (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let _ = (state, x, out);
        Ok(false)
    }

    /// On a mesh, the scale of the rounding errors of [`Model::mesh_residual`] at the same
    /// point (`|M| |x| + |K q| + |r|` row by row, `|K| |q|` in place of `|K q|` where the
    /// product is not compensated) into `out`; `Ok(false)` (the default)
    /// without one.
    fn mesh_residual_scale(
        &self,
        state: (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let _ = (state, x, out);
        Ok(false)
    }

    /// On a mesh, the tolerances `atol + rtol |q_i|` that Newton's iterations of an implicit
    /// step judge displacements by: they decide where `K q` needs a compensated product
    /// ([`crate::assembly::AssembledMesh::set_newton_tolerance`]). Nothing (the default) on
    /// other models.
    fn mesh_newton_tolerance(&self, atol: f64, rtol: f64) {
        let _ = (atol, rtol);
    }

    /// On a mesh, Newton's matrix `M + c_q ((dM/dq) x - dr/dq + K) - c_v dr/dq'` (with
    /// `c = (c_q, c_v)`) from the exact element derivatives, built straight into arrow
    /// storage, and `dr/du` into `rhs_input` (column-major, `k * n + i`); `Ok(false)` (the
    /// default) when the model has no such path.
    fn mesh_newton_matrix(
        &self,
        state: (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        c: (f64, f64),
        out: &mut crate::linalg::ArrowLu,
        rhs_input: &mut [f64],
    ) -> Result<bool, EvalError> {
        let _ = (state, x, c, out, rhs_input);
        Ok(false)
    }

    /// The kinetic and potential energy at a state without the matrices, where the model can
    /// (a mesh: O(N)); `Ok(None)` (the default) and the caller takes them from
    /// [`Model::eval`].
    fn energies(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<Option<(f64, f64)>, EvalError> {
        let _ = (q, qd);
        Ok(None)
    }

    /// The generalized forces `Q` of the inputs alone (the part of `r` they contribute), so that
    /// the input power is `Q . q'` and the energy balance `E(t) - E(0) - int Q . q' dt` can be
    /// checked.
    fn generalized_forces(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<(), EvalError>;

    /// The power `P = q' . dD/dq'` the model's dissipation function `D` takes out at a state
    /// (zero for a model without dissipation, the default), so that the energy balance reads
    /// `E(t) - E(0) = int Q . q' dt - int P dt`.
    fn dissipated_power(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<f64, EvalError> {
        let _ = (q, qd);
        Ok(0.0)
    }

    /// Whether a state lies inside the model's domain; the default accepts every state. A
    /// multi-element beam reports a particle past its last element as
    /// [`StateError::OutsideMesh`]. Evaluation itself extrapolates there, so that trial stages
    /// of a step may overshoot; the simulation checks this on accepted steps and stops. Called
    /// rarely, so it may allocate.
    fn check_state(&self, q: &Vector<D>) -> Result<(), StateError> {
        let _ = q;
        Ok(())
    }

    /// The mesh element whose terms apply at `q` (`None` outside the mesh and, the default,
    /// for a model without one). `r` may jump where it changes (a node), so an implicit step
    /// that sees it change lands on the node instead of iterating across it. Must not
    /// allocate.
    fn element(&self, q: &Vector<D>) -> Option<usize> {
        let _ = q;
        None
    }

    /// The exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state, input
    /// and acceleration `qdd` into `out` (sized by [`Jacobians::with_dimension`] for this
    /// model); `Ok(false)` when the model has none (the default), and callers fall back to
    /// finite differences. Must not allocate.
    fn eval_jacobians(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        qdd: &Vector<D>,
        out: &mut Jacobians<D>,
    ) -> Result<bool, EvalError> {
        let _ = (q, qd, inputs, qdd, out);
        Ok(false)
    }

    /// The units of the coordinates, inputs and outputs; none by default.
    fn units(&self) -> Units {
        Units::default()
    }

    /// The model's `shape` items, in the order [`Model::eval_shapes`] writes them; none by
    /// default.
    fn shapes(&self) -> &[ShapeInfo] {
        &[]
    }

    /// The positions of every shape at configuration `q`: `x`, `y` (and `z` for a shape in
    /// space) of each point, shape after shape, into `out` (each shape's
    /// [`ShapeInfo::dimension`] times its points, summed). For pictures, not for time steps:
    /// it may allocate.
    fn eval_shapes(&self, q: &Vector<D>, out: &mut [f64]) -> Result<(), EvalError> {
        let _ = q;
        if out.is_empty() {
            Ok(())
        } else {
            Err(EvalError::OutputCount {
                expected: 0,
                got: out.len(),
            })
        }
    }

    /// Evaluates the named outputs into `out` (length [`Model::outputs`]`.len()`).
    fn eval_outputs(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        let _ = (q, qd);
        if out.is_empty() {
            Ok(())
        } else {
            Err(EvalError::OutputCount {
                expected: 0,
                got: out.len(),
            })
        }
    }
}
