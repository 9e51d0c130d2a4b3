//! From a [`Model`] and an input law to the second-order system `q'' = M^-1 (r - K q)` the
//! integrators advance.
//!
//! `M` is factored by the square-root-free Cholesky factorisation `L D L^T` at every evaluation
//! (never inverted): it is what tells a physically broken state (a mass matrix that lost
//! definiteness) from a merely stiff one. The factors live in a workspace sized once, so an
//! evaluation allocates nothing at any dimension.

use std::fmt::Write as _;

mod exact_jacobian;
mod input_law;

pub use input_law::{InputLaw, ZeroInputs};

use crate::integrate::newton_matrix::newton_matrix;
use crate::linalg::{
    copy_matrix, ArrowLu, ArrowShape, Factorization, MassSolver, NotPositiveDefinite,
};
use crate::model::Jacobians;
use crate::model::{
    Allocator, Const, DefaultAllocator, Dim, EvalError, Evaluation, Matrix, Model, Vector,
};
use exact_jacobian::{ExactJacobian, InputBlock};

/// Why the right-hand side could not be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Cholesky of `M` failed; usually a truncated model driven far outside its validity, or a
    /// parameter such as a mass set to zero.
    #[error("mass matrix is not positive definite at t = {t}: pivot {pivot} is {value}; {state}")]
    NotPositiveDefinite {
        /// Time of the failure.
        t: f64,
        /// The coordinate index of the first pivot of `M = L D L^T` that is not positive.
        pivot: usize,
        /// That pivot: zero, negative or NaN.
        value: f64,
        /// The state, as `name = value` pairs.
        state: String,
    },
    /// A coordinate, velocity or acceleration became NaN or infinite; usually an unstable run or
    /// an input expression that divides by zero.
    #[error("non-finite {what} at t = {t}: {state}")]
    NonFinite {
        /// What was not finite (`state`, `acceleration`, `input `f``).
        what: String,
        /// Time of the failure.
        t: f64,
        /// The state, as `name = value` pairs.
        state: String,
    },
    /// The model refused the evaluation (buffers of the wrong length).
    #[error("cannot evaluate the model at t = {t}: {source}")]
    Eval {
        /// Time of the failure.
        t: f64,
        /// The model's reason.
        source: EvalError,
    },
}

/// A second-order system `M(t, q, q') q'' = F(t, q, q')` as the integrators see it.
pub trait SecondOrderSystem<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Evaluates the mass matrix and the force `F` (for models: `r - K q`) into `mass` and
    /// `force`.
    fn mass_and_force(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        mass: &mut Matrix<D>,
        force: &mut Vector<D>,
    ) -> Result<(), DynamicsError>;

    /// Formats a state for error messages (only called on failure, so it may allocate).
    fn describe_state(&self, q: &Vector<D>, qd: &Vector<D>) -> String {
        let n = q.len();
        let mut s = String::new();
        for i in 0..n {
            let _ = write!(s, "q[{i}] = {:e}, ", q[i]);
        }
        for i in 0..n {
            let sep = if i + 1 < n { ", " } else { "" };
            let _ = write!(s, "qd[{i}] = {:e}{sep}", qd[i]);
        }
        s
    }

    /// Newton's matrix of an implicit step, `d/dx [M(q) x - F(t, q, q')]` where `q` and `q'`
    /// move with the trial acceleration `x` as `dq/dx = c_q I`, `dq'/dx = c_v I`, from exact
    /// derivatives, into `out`; `Ok(false)` when the system has none (the default), and the
    /// caller takes finite differences instead. See [`crate::integrate::newton_matrix()`].
    #[allow(clippy::too_many_arguments)]
    fn newton_matrix(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut Matrix<D>,
    ) -> Result<bool, DynamicsError> {
        let _ = (t, q, qd, x, c_q, c_v, out);
        Ok(false)
    }

    /// The residual `M(q) x - F(t, q, q')` of an implicit step at the trial acceleration `x`
    /// into `out` without forming `M` (a mesh model: O(N)); `Ok(false)` when the system has
    /// no such path (the default), and the caller forms `M` by
    /// [`SecondOrderSystem::mass_and_force`].
    fn residual(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        let _ = (t, q, qd, x, out);
        Ok(false)
    }

    /// The scale of the rounding errors of [`SecondOrderSystem::residual`] at the same point
    /// (the terms' magnitudes summed row by row) into `out`, for Newton's convergence test:
    /// an increment within the rounding errors of the residual is as converged as the
    /// arithmetic allows. `Ok(false)` when the system has none (the default).
    fn residual_scale(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        let _ = (t, q, qd, x, out);
        Ok(false)
    }

    /// Newton's matrix of [`SecondOrderSystem::newton_matrix`] built straight into arrow
    /// storage (a mesh model: O(N)); `Ok(false)` when the system has no such path (the
    /// default) or its matrix leaves the pattern.
    #[allow(clippy::too_many_arguments)]
    fn newton_matrix_arrow(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut ArrowLu,
    ) -> Result<bool, DynamicsError> {
        let _ = (t, q, qd, x, c_q, c_v, out);
        Ok(false)
    }

    /// The mesh element whose terms apply at `q` ([`Model::element`]); `None` by default.
    fn element(&self, q: &Vector<D>) -> Option<usize> {
        let _ = q;
        None
    }

    /// The acceleration `q'' = M^-1 F` into `out`, solved by `L D L^T` in a workspace the
    /// system owns (no allocation); fails on a non-finite state or acceleration and on a mass
    /// matrix that is not positive definite.
    fn acceleration(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<(), DynamicsError>;
}

/// A model driven by an input law, as a [`SecondOrderSystem`].
pub struct Dynamics<'m, M: ?Sized, L, D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    model: &'m M,
    law: L,
    /// The dense evaluation, made on first use (a mesh model's time steps never need it).
    eval: Option<Evaluation<D>>,
    inputs: Vec<f64>,
    forces: Vector<D>,
    force: Vector<D>,
    solver: MassSolver<D>,
    evaluations: u64,
    exact: ExactJacobian<D>,
}

impl<'m, M: Model<D> + ?Sized, L: InputLaw<D>, D: Dim> Dynamics<'m, M, L, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Wraps a configured model and its input law; every buffer (evaluation, inputs, the
    /// factorisation workspace) is sized here, once, from the model.
    pub fn new(model: &'m M, law: L) -> Self {
        let dim = model.dimension();
        Dynamics {
            model,
            law,
            eval: None,
            inputs: vec![0.0; model.inputs().len()],
            forces: Vector::zeros_generic(dim, Const::<1>),
            force: Vector::zeros_generic(dim, Const::<1>),
            solver: MassSolver::new(dim, model.mass_structure().as_ref()),
            evaluations: 0,
            exact: ExactJacobian::new(dim, model.inputs().len()),
        }
    }

    /// Whether [`SecondOrderSystem::newton_matrix`] may use the model's exact Jacobians
    /// (`true` by default); `false` makes implicit methods take finite differences, to compare.
    pub fn with_exact_jacobians(mut self, on: bool) -> Self {
        self.exact.enabled = on;
        self
    }

    /// Factors `M` with the arrow structure `shape` instead of the model's own
    /// [`Model::mass_structure`] (which [`Dynamics::new`] takes); `None` factors it densely, to
    /// compare.
    pub fn with_mass_structure(mut self, shape: Option<ArrowShape>) -> Self {
        self.solver = MassSolver::new(self.model.dimension(), shape.as_ref());
        self
    }

    /// The model.
    pub fn model(&self) -> &'m M {
        self.model
    }

    /// How many times the model's `eval` ran (right-hand-side evaluations).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Evaluates the model at a state with the input law applied; returns the evaluation and
    /// the input values used.
    pub fn evaluate(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<(&Evaluation<D>, &[f64]), DynamicsError> {
        self.law.inputs(t, q, qd, &mut self.inputs);
        let dim = self.model.dimension();
        let eval = self
            .eval
            .get_or_insert_with(|| Evaluation::with_dimension(dim));
        self.model
            .eval(q, qd, &self.inputs, eval)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        self.evaluations += 1;
        Ok((eval, &self.inputs))
    }

    /// The kinetic and potential energy at a state and the inputs there: in O(N) where the
    /// model can ([`Model::energies`]), else from the dense evaluation.
    pub fn energies(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<((f64, f64), &[f64]), DynamicsError> {
        let energies = self
            .model
            .energies(q, qd)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        if let Some(e) = energies {
            self.law.inputs(t, q, qd, &mut self.inputs);
            return Ok((e, &self.inputs));
        }
        let (ev, _) = self.evaluate(t, q, qd)?;
        let e = (ev.kinetic, ev.potential);
        Ok((e, &self.inputs))
    }

    /// Input power `Q . q'` at a state, from the model's generalized input forces.
    pub fn input_power(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<f64, DynamicsError> {
        self.law.inputs(t, q, qd, &mut self.inputs);
        self.model
            .generalized_forces(q, qd, &self.inputs, &mut self.forces)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        Ok(self.forces.dot(qd))
    }

    /// The power the model's dissipation takes out at a state.
    pub fn dissipated_power(
        &self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<f64, DynamicsError> {
        self.model
            .dissipated_power(q, qd)
            .map_err(|source| DynamicsError::Eval { t, source })
    }

    /// The current input values for a state (into the internal buffer).
    pub fn inputs_at(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>) -> &[f64] {
        self.law.inputs(t, q, qd, &mut self.inputs);
        &self.inputs
    }

    /// The input law at a state into the internal buffer; a non-finite input is an error.
    fn apply_law(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>) -> Result<(), DynamicsError> {
        self.law.inputs(t, q, qd, &mut self.inputs);
        if let Some(i) = self.inputs.iter().position(|x| !x.is_finite()) {
            let name = self.model.inputs().get(i).map_or("?", |s| s.as_str());
            return Err(DynamicsError::NonFinite {
                what: format!("input `{name}`"),
                t,
                state: self.describe_state(q, qd),
            });
        }
        Ok(())
    }

    /// Inputs, model evaluation and `F = r - K q` into the internal buffers.
    fn evaluate_force(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<(), DynamicsError> {
        self.apply_law(t, q, qd)?;
        self.model_force(t, q, qd)
    }

    /// Model evaluation and `F = r - K q` at the inputs already in the buffer.
    fn model_force(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>) -> Result<(), DynamicsError> {
        let dim = self.model.dimension();
        let eval = self
            .eval
            .get_or_insert_with(|| Evaluation::with_dimension(dim));
        self.model
            .eval_dynamics(q, qd, &self.inputs, eval)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        self.evaluations += 1;
        // F = r - K q, with K q summed first as `K * q` would.
        self.force.gemv(1.0, &eval.stiffness, q, 0.0);
        self.force.zip_apply(&eval.rhs, |f, r| *f = r - *f);
        Ok(())
    }

    /// The dense evaluation buffer (made on first use; [`Dynamics::model_force`] fills it).
    fn eval_buffer(&mut self) -> &mut Evaluation<D> {
        let dim = self.model.dimension();
        self.eval
            .get_or_insert_with(|| Evaluation::with_dimension(dim))
    }

    /// `M` and `F` from the model (inputs already applied), `L D L^T` of `M`, `x = M^-1 F`
    /// into `out`: the path of models without a fused kernel.
    fn factor_and_solve(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<(), DynamicsError> {
        self.model_force(t, q, qd)?;
        let dim = self.model.dimension();
        let eval = self
            .eval
            .get_or_insert_with(|| Evaluation::with_dimension(dim));
        out.copy_from(&self.force);
        let names = self.model.coordinates();
        solve_mass(&mut self.solver, &eval.mass, out, t, || {
            describe_named(names, q, qd)
        })
    }
}

impl<M: Model<D> + ?Sized, L: InputLaw<D>, D: Dim> SecondOrderSystem<D> for Dynamics<'_, M, L, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn mass_and_force(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        mass: &mut Matrix<D>,
        force: &mut Vector<D>,
    ) -> Result<(), DynamicsError> {
        self.evaluate_force(t, q, qd)?;
        copy_matrix(mass, &self.eval_buffer().mass);
        force.copy_from(&self.force);
        Ok(())
    }

    fn residual(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        self.apply_law(t, q, qd)?;
        let done = self
            .model
            .mesh_residual((q, qd, &self.inputs), x, out)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        self.evaluations += u64::from(done);
        Ok(done)
    }

    fn residual_scale(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        self.apply_law(t, q, qd)?;
        let done = self
            .model
            .mesh_residual_scale((q, qd, &self.inputs), x, out)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        Ok(done)
    }

    fn newton_matrix_arrow(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut ArrowLu,
    ) -> Result<bool, DynamicsError> {
        if !self.exact.enabled {
            return Ok(false);
        }
        self.apply_law(t, q, qd)?;
        let done = self
            .model
            .mesh_newton_matrix(
                (q, qd, &self.inputs),
                x,
                (c_q, c_v),
                out,
                &mut self.exact.rhs_input,
            )
            .map_err(|source| DynamicsError::Eval { t, source })?;
        if !done {
            return Ok(false);
        }
        self.evaluations += 1;
        self.exact.add_input_law(
            &mut self.law,
            (t, q, qd),
            &self.inputs,
            (c_q, c_v),
            InputBlock::Arrow,
            &mut |i, j, v| out.add(i, j, v),
        );
        Ok(true)
    }

    fn describe_state(&self, q: &Vector<D>, qd: &Vector<D>) -> String {
        describe_named(self.model.coordinates(), q, qd)
    }

    fn element(&self, q: &Vector<D>) -> Option<usize> {
        self.model.element(q)
    }

    fn newton_matrix(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut Matrix<D>,
    ) -> Result<bool, DynamicsError> {
        if !self.exact.enabled {
            return Ok(false);
        }
        self.evaluate_force(t, q, qd)?;
        let dim = self.model.dimension();
        let inputs = self.inputs.len();
        let jacobians = self
            .exact
            .jacobians
            .get_or_insert_with(|| Jacobians::with_dimension(dim, inputs));
        let filled = self
            .model
            .eval_jacobians(q, qd, &self.inputs, x, jacobians)
            .map_err(|source| DynamicsError::Eval { t, source })?;
        if !filled {
            self.exact.enabled = false;
            return Ok(false);
        }
        let eval = self
            .eval
            .get_or_insert_with(|| Evaluation::with_dimension(dim));
        newton_matrix(&eval.mass, &eval.stiffness, jacobians, c_q, c_v, out);
        self.exact.add_input_law(
            &mut self.law,
            (t, q, qd),
            &self.inputs,
            (c_q, c_v),
            InputBlock::Dense,
            &mut |i, j, v| out[(i, j)] += v,
        );
        Ok(true)
    }

    fn acceleration(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<(), DynamicsError> {
        if !(q.iter().all(|x| x.is_finite()) && qd.iter().all(|x| x.is_finite())) {
            return Err(DynamicsError::NonFinite {
                what: "state".into(),
                t,
                state: self.describe_state(q, qd),
            });
        }
        self.apply_law(t, q, qd)?;
        // The model's fused kernel writes straight into `out`; without one, M is factored here.
        match self.model.accelerations(q, qd, &self.inputs, out) {
            Ok(true) => self.evaluations += 1,
            Ok(false) => self.factor_and_solve(t, q, qd, out)?,
            Err(EvalError::NotPositiveDefinite { pivot, value }) => {
                return Err(DynamicsError::NotPositiveDefinite {
                    t,
                    pivot,
                    value,
                    state: self.describe_state(q, qd),
                })
            }
            Err(source) => return Err(DynamicsError::Eval { t, source }),
        }
        if !out.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "acceleration".into(),
                t,
                state: self.describe_state(q, qd),
            });
        }
        Ok(())
    }
}

/// Factors `mass` and solves `mass x = b` in place (`b` becomes `x`): the mass solve of the
/// dynamics and of prescribed motion. A pivot that is not positive is
/// [`DynamicsError::NotPositiveDefinite`] at `t`, with the state `describe` formats (called
/// only then).
pub(crate) fn solve_mass<D: Dim>(
    solver: &mut MassSolver<D>,
    mass: &Matrix<D>,
    b: &mut Vector<D>,
    t: f64,
    describe: impl FnOnce() -> String,
) -> Result<(), DynamicsError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    if let Err(NotPositiveDefinite { pivot, value }) = solver.factor(mass) {
        return Err(DynamicsError::NotPositiveDefinite {
            t,
            pivot,
            value,
            state: describe(),
        });
    }
    solver.solve_in_place(b);
    Ok(())
}

/// Formats `q1 = .., u = .., q1_dot = ..` from coordinate names (for error messages).
pub fn describe_named<D: Dim>(names: &[String], q: &Vector<D>, qd: &Vector<D>) -> String
where
    DefaultAllocator: Allocator<D>,
{
    let n = q.len();
    let name = |i: usize| names.get(i).cloned().unwrap_or_else(|| format!("q[{i}]"));
    let mut parts = Vec::with_capacity(2 * n);
    for i in 0..n {
        parts.push(format!("{} = {}", name(i), q[i]));
    }
    for i in 0..n {
        parts.push(format!("{}_dot = {}", name(i), qd[i]));
    }
    parts.join(", ")
}
